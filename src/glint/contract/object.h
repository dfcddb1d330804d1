// The base of every object a plugin creates, so the registry can check what kind it made.
#pragma once

#include "glint/contract/params.h"

#include <string>
#include <string_view>
#include <vector>

namespace glint {

enum class PluginKind { Camera, Shape, Material, Texture, Light, Integrator };

std::string_view to_string(PluginKind kind);

class Object {
 public:
  virtual ~Object() = default;
  // Parameters every plugin of a kind has, owned by the kind's interface (Shape, Material and
  // Integrator hide these): the registry appends base_params() to each schema and calls
  // apply_base_params once the plugin's factory has made the object.
  static std::vector<ParamSpec> base_params() { return {}; }
  void apply_base_params(const Params&) {}
  // The plugin that made it ("pinhole") and the file it came from; set by the registry.
  const std::string& plugin_name() const { return plugin_name_; }
  const std::string& plugin_library() const { return plugin_library_; }
  void set_plugin(std::string name, std::string library) {
    plugin_name_ = std::move(name);
    plugin_library_ = std::move(library);
  }

 private:
  std::string plugin_name_, plugin_library_;
};

}  // namespace glint
