// The plugin registry and the one C entry point every plugin exports.
//
// A plugin file ends with
//   GLINT_PLUGIN(registry) { registry.add<Camera>(kSchema, [](const Params& p) { ... }); }
// which defines glint_plugin_abi_version(), read before any other plugin code runs, and
// glint_register_plugin(), which registers the factories.
#pragma once

#include "glint/contract/build_context.h"
#include "glint/contract/camera.h"
#include "glint/contract/integrator.h"
#include "glint/contract/light.h"
#include "glint/contract/material.h"
#include "glint/contract/params.h"
#include "glint/contract/shape.h"
#include "glint/contract/texture.h"

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace glint {

// Raised whenever an interface in src/glint (contract, maths, rendering, kits) changes in a way a compiled plugin would notice.
inline constexpr int kPluginAbiVersion = 18;

class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Object>(const Params&)>;
  struct Entry {
    PluginKind kind;
    Schema schema;
    Factory create;
    std::string library;  // the file it came from, or "built-in"
  };

  // Registers a factory for plugins of interface T; T's base parameters join the schema, and T
  // applies them once the factory has made the object.
  template <class T, class F>
  void add(Schema schema, F factory) {
    for (ParamSpec& spec : T::base_params()) schema.params.push_back(std::move(spec));
    add_entry(T::kKind, std::move(schema), [factory](const Params& p) -> std::unique_ptr<Object> {
      auto object = factory(p);
      static_cast<T&>(*object).apply_base_params(p);
      return object;
    });
  }

  const Entry* find(PluginKind kind, const std::string& name) const;
  std::vector<const Entry*> entries() const;  // sorted by kind, then name

  // Builds a plugin object from a node {"type": NAME, ...}; errors name the file and line.
  template <class T>
  std::shared_ptr<T> create(const Node& node, BuildContext* context) const {
    std::unique_ptr<Object> object = create_object(T::kKind, node, context);
    return std::shared_ptr<T>(static_cast<T*>(object.release()));
  }

  // Loads one plugin library; returns "" or what was wrong with it.
  std::string load_library(const std::filesystem::path& path);
  // Loads every plugin library in the folders, earlier folders first; a name already registered
  // is kept (so --plugin-path and GLINT_PLUGIN_PATH shadow the built-in plugins).
  void load_directories(const std::vector<std::filesystem::path>& dirs);
  const std::vector<std::string>& load_errors() const { return load_errors_; }
  const std::vector<std::filesystem::path>& searched() const { return searched_; }

 private:
  void add_entry(PluginKind kind, Schema schema, Factory factory);
  std::unique_ptr<Object> create_object(PluginKind kind, const Node& node, BuildContext* context) const;

  std::map<std::pair<PluginKind, std::string>, Entry> entries_;
  std::string loading_ = "built-in";
  std::vector<std::string> load_errors_;
  std::vector<std::filesystem::path> searched_;
};

// The folders plugins are loaded from: --plugin-path folders, then GLINT_PLUGIN_PATH (':'
// separated), then the plugin folder beside libglint (lib/glint/plugins).
std::vector<std::filesystem::path> plugin_search_path(const std::vector<std::string>& extra);
// glint's own folder beside libglint (lib/glint): the plugins folder and the OpenImageIO module.
std::filesystem::path module_directory();
// Data shipped with glint (share/glint beside lib/), e.g. the OpenColorIO config.
std::filesystem::path data_directory();

}  // namespace glint

#define GLINT_PLUGIN(registry)                                                                      \
  static void glint_register_plugin_impl(glint::Registry&);                                         \
  extern "C" __attribute__((visibility("default"))) int glint_plugin_abi_version() {               \
    return glint::kPluginAbiVersion;                                                                \
  }                                                                                                 \
  extern "C" __attribute__((visibility("default"))) void glint_register_plugin(glint::Registry& r) { \
    glint_register_plugin_impl(r);                                                                  \
  }                                                                                                 \
  static void glint_register_plugin_impl(glint::Registry& registry)
