// What a plugin's factory may ask of the scene being built, through Params::context(): the
// textures, materials and shapes its parameters name, the camera and film it will render with, and
// a place for warnings and for the files it reads. The front ends' builder implements it; plugins
// and Params see only this interface, so nothing below the front ends includes the builder.
#pragma once

#include "glint/contract/document.h"

#include <filesystem>
#include <memory>
#include <string>

namespace glint {

class Camera;
class Material;
class Registry;
class Shape;
class Texture;
struct FilmSettings;

class BuildContext {
 public:
  virtual ~BuildContext() = default;

  // A number or [r, g, b] becomes a constant texture; an object is built by its texture plugin.
  virtual std::shared_ptr<const Texture> texture(const Node& value) = 0;
  // A name of the scene's "materials", or an inline material object.
  virtual std::shared_ptr<const Material> material(const Node& value) = 0;
  // A shape object, e.g. a CSG operand or what an instance places.
  virtual std::shared_ptr<Shape> shape(const Node& value) = 0;

  // The scene's camera once built (shapes that tessellate read pixel footprints from it), else null.
  virtual const Camera* camera() const = 0;
  virtual const FilmSettings& film() const = 0;
  // Every plugin the scene may use: an integrator that picks its method (auto) builds through it.
  virtual const Registry& registry() const = 0;

  // A file a plugin reads (a mesh, an image, a cache entry): what a render's output depends on.
  virtual void note_input(const std::filesystem::path& file) = 0;
  virtual void warn(const SourceLocation& where, const std::string& message) = 0;
  // A line to report that is not a warning, e.g. the method the auto integrator chose and why.
  virtual void note(const SourceLocation& where, const std::string& message) = 0;
};

}  // namespace glint
