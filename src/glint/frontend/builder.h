// Parsing and building are separate steps (pbrt-v4's parser/target split): a front end turns a
// file into a SceneDescription (plugin nodes, each with its source location) and one builder turns
// them into a Scene. The JSON front end is describe_json_scene below; the glTF front end
// (gltf_scene.h) writes a JSON document and feeds the same builder.
#pragma once

#include "glint/contract/build_context.h"
#include "glint/contract/document.h"
#include "glint/contract/params.h"
#include "glint/contract/texture.h"
#include "glint/frontend/pov_scene.h"
#include "glint/render/film.h"
#include "glint/render/scene.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glint {

struct SceneDescription {
  std::shared_ptr<const Document> document;  // the scene file itself
  std::vector<std::shared_ptr<const Document>> included;  // keep every Node alive
  Node film, camera, integrator, background, ambient_light, fog;
  std::vector<std::pair<std::string, Node>> materials;  // named, in file order
  std::vector<Node> shapes, lights;
  std::vector<std::string> warnings;  // a camera, film or material defined again by an include
};

// Command-line settings that win over the scene's.
struct BuildOverrides {
  std::optional<int> spp;
  std::optional<int> width, height;
  std::optional<uint64_t> seed;
};

// The builder's BuildContext: builds what plugins' parameters name and collects the scene's named
// materials, warnings and input files.
class SceneBuildContext final : public BuildContext {
 public:
  SceneBuildContext(const Registry& registry, const FilmSettings& film) : registry_(registry), film_(film) {}

  std::shared_ptr<const Texture> texture(const Node& value) override;
  std::shared_ptr<const Material> material(const Node& value) override;
  std::shared_ptr<Shape> shape(const Node& value) override;
  const Camera* camera() const override { return camera_; }
  const FilmSettings& film() const override { return film_; }
  const Registry& registry() const override { return registry_; }
  void note_input(const std::filesystem::path& p) override { inputs_.push_back(p); }
  void warn(const SourceLocation& where, const std::string& message) override {
    warnings_.push_back(where.str() + ": warning: " + message);
  }
  void note(const SourceLocation& where, const std::string& message) override {
    warnings_.push_back(where.str() + ": " + message);
  }

  void set_camera(const Camera* camera) { camera_ = camera; }
  void add_material(const std::string& name, std::shared_ptr<const Material> m) { materials_[name] = std::move(m); }
  const std::vector<std::filesystem::path>& inputs() const { return inputs_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  const Registry& registry_;
  FilmSettings film_;
  const Camera* camera_ = nullptr;
  std::map<std::string, std::shared_ptr<const Material>> materials_;
  std::vector<std::filesystem::path> inputs_;
  std::vector<std::string> warnings_;
  int nesting_ = 0;  // plugins being built inside one another (CSG in CSG, texture in texture)
  friend struct NestingGuard;
};

// The JSON front end: checks the top level and splits it into directives. "include" lists scene
// files (relative to the including one) whose directives come first: the including file's own
// film, camera, integrator, settings and same-named materials win.
SceneDescription describe_json_scene(std::shared_ptr<const Document> document);
// Reads film settings (validated, with the overrides applied).
FilmSettings read_film(const SceneDescription& d, const BuildOverrides& overrides);
// The builder. Throws SceneError on the first problem; warnings go to *warnings.
std::unique_ptr<Scene> build_scene(const SceneDescription& d, const Registry& registry,
                                   const BuildOverrides& overrides, std::vector<std::string>* warnings);
// How scene files are read: --set assignments (KEY=VALUE into the scene document; for a .pov
// file, clock=VALUE sets POV-Ray's clock), and the POV-Ray front end's own options.
struct SceneReadOptions {
  std::vector<std::string> assignments;  // --set KEY=VALUE, in order
  std::string integrator;                // --integrator NAME (also the first assignment), or ""
  PovImportOptions pov;
  std::string camera;  // --camera: a glTF file's camera by index or name ("": its first)
  // Folders a scene may read besides its own folder tree (--allow-path DIR; GLINT_ALLOW_PATH adds
  // more, separated by ':').
  std::vector<std::filesystem::path> allow_paths;
  SceneReadOptions() = default;
  SceneReadOptions(std::vector<std::string> a) : assignments(std::move(a)) {}  // NOLINT: implicit on purpose
  SceneReadOptions(std::initializer_list<std::string> a) : assignments(a) {}
};
// A scene file through its front end (.gltf/.glb through glTF, .pov through POV-Ray's scene
// language, anything else as JSON), with --set assignments applied.
struct SceneFile {
  SceneDescription description;
  std::vector<std::string> warnings;    // the front end's own
  std::shared_ptr<const void> model;    // a parsed glTF file: hold it while its meshes build
  std::vector<std::filesystem::path> inputs;  // files the front end read besides the scene (.pov includes)
};
SceneFile read_scene_file(const std::filesystem::path& file, const SceneReadOptions& options);
// The scene file's "film" block, described like a plugin's parameters (for the reference and
// `glint plugins --describe film`).
const Schema& film_schema();
// One layer of the scene's "fog" (an object, or an array of them), described the same way.
const Schema& fog_schema();
// The scene's fog layers, validated (none when unwritten).
Fog read_fog(const SceneDescription& d);
// The scene's background and ambient light colours, validated (black and white when unwritten).
Color read_background(const SceneDescription& d);
Color read_ambient_light(const SceneDescription& d);
// The integrator a scene that names none gets: the cheapest the registry has; "" if none.
std::string default_integrator(const Registry& registry);
// Parse, apply --set assignments, build.
std::unique_ptr<Scene> load_scene(const std::filesystem::path& file, const Registry& registry,
                                  const SceneReadOptions& options,
                                  const BuildOverrides& overrides, std::vector<std::string>* warnings);

}  // namespace glint
