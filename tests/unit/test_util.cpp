#include "test_util.h"

namespace glint::test {

Registry& plugins() {
  static Registry* r = [] {
    auto* reg = new Registry;
    reg->load_directories(plugin_search_path({}));
    return reg;
  }();
  return *r;
}

std::unique_ptr<Scene> scene_from_json(const std::string& json, std::vector<std::string>* warnings) {
  auto doc = Document::parse_string(json, "test.json");
  return build_scene(describe_json_scene(std::move(doc)), plugins(), {}, warnings);
}

std::shared_ptr<const Texture> make_texture(const std::string& json) {
  static std::vector<std::shared_ptr<Document>> documents;  // textures keep pointers into them
  documents.push_back(Document::parse_string(json, "texture.json"));
  SceneBuildContext context(plugins(), FilmSettings{});
  return context.texture(Node{&documents.back()->root(), documents.back().get()});
}

std::string scene_error(const std::string& json) {
  try {
    scene_from_json(json);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::unique_ptr<Scene> single_shape(const std::string& shape_json) {
  return scene_from_json(R"({"film": {"width": 8, "height": 8},
    "camera": {"type": "pinhole", "position": [0, 0, 10], "look_at": [0, 0, 0]},
    "materials": {"white": {"type": "phong", "color": 1}},
    "shapes": [)" + shape_json + "]}");
}

}  // namespace glint::test
