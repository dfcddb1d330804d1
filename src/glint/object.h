// The base of every object a plugin creates, so the registry can check what kind it made.
#pragma once

#include <string_view>

namespace glint {

enum class PluginKind { Camera, Shape, Material, Texture, Light, Integrator };

std::string_view to_string(PluginKind kind);

class Object {
 public:
  virtual ~Object() = default;
};

}  // namespace glint
