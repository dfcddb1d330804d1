// Parsing and building are separate steps (pbrt-v4's parser/target split): a front end turns a
// file into a SceneDescription (directives, each with its source location) and one builder turns
// directives into a Scene. The JSON front end is scene_file.cpp; glTF and a POV-Ray subset can
// feed the same builder.
#pragma once

#include "glint/document.h"
#include "glint/film.h"
#include "glint/scene.h"
#include "glint/texture.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glint {

class Registry;

struct SceneDescription {
  std::shared_ptr<const Document> document;  // the scene file itself
  std::vector<std::shared_ptr<const Document>> included;  // keep every Node alive
  Node film, camera, integrator, background, ambient_light;
  std::vector<std::pair<std::string, Node>> materials;  // named, in file order
  std::vector<Node> shapes, lights;
};

// Command-line settings that win over the scene's.
struct BuildOverrides {
  std::optional<int> spp;
  std::optional<int> width, height;
  std::optional<uint64_t> seed;
};

class BuildContext {
 public:
  BuildContext(const Registry& registry, const FilmSettings& film) : registry_(registry), film_(film) {}

  // A number or [r, g, b] becomes a constant texture; an object is built by its texture plugin.
  std::shared_ptr<const Texture> texture(const Node& value);
  // A name of the scene's "materials", or an inline material object.
  std::shared_ptr<const Material> material(const Node& value);
  // A shape object with its "material" and "name" applied (top-level shapes and CSG operands).
  std::shared_ptr<Shape> shape(const Node& value);

  // The scene's camera, once built: shapes that tessellate read pixel footprints from it.
  const Camera* camera() const { return camera_; }
  void set_camera(const Camera* camera) { camera_ = camera; }

  const FilmSettings& film() const { return film_; }
  const Registry& registry() const { return registry_; }
  // Every file a plugin reads (meshes, images): what a render's output depends on.
  void note_input(const std::filesystem::path& p) { inputs.push_back(p); }
  std::vector<std::filesystem::path> inputs;
  void warn(const SourceLocation& where, const std::string& message) {
    warnings_.push_back(where.str() + ": warning: " + message);
  }
  // A line to report that is not a warning, e.g. the method the auto integrator chose and why.
  void note(const SourceLocation& where, const std::string& message) {
    warnings_.push_back(where.str() + ": " + message);
  }
  const std::vector<std::string>& warnings() const { return warnings_; }
  std::map<std::string, std::shared_ptr<const Material>> materials;

 private:
  const Registry& registry_;
  FilmSettings film_;
  const Camera* camera_ = nullptr;
  std::vector<std::string> warnings_;
};

// The JSON front end: checks the top level and splits it into directives. "include" lists scene
// files (relative to the including one) whose directives come first: the including file's own
// film, camera, integrator, settings and same-named materials win.
SceneDescription describe_json_scene(std::shared_ptr<const Document> document);
// Reads film settings (validated, with the overrides applied).
FilmSettings read_film(const SceneDescription& d, const BuildOverrides& overrides, uint64_t* seed);
// The builder. Throws SceneError on the first problem; warnings go to *warnings.
std::unique_ptr<Scene> build_scene(const SceneDescription& d, const Registry& registry,
                                   const BuildOverrides& overrides, std::vector<std::string>* warnings);
// Parse (a .gltf/.glb file through the glTF front end, anything else as JSON), apply --set
// assignments, build.
std::unique_ptr<Scene> load_scene(const std::filesystem::path& file, const Registry& registry,
                                  const std::vector<std::string>& assignments,
                                  const BuildOverrides& overrides, std::vector<std::string>* warnings);

}  // namespace glint
