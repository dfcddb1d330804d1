// Fuzzes the JSON front end and the scene builder, and renders what builds at 4x3 pixels. Any
// input must give a scene or a SceneError: never a crash, a sanitizer report or a hang.
#include "glint/contract/plugin.h"
#include "glint/frontend/builder.h"
#include "glint/render/render.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static glint::Registry* registry = [] {
    auto* r = new glint::Registry;
    r->load_directories(glint::plugin_search_path({}));
    return r;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    auto doc = glint::Document::parse_string(text, "fuzz.json", "/nonexistent-fuzz-dir");
    glint::BuildOverrides small;
    small.width = 4;
    small.height = 3;
    small.spp = 1;
    auto scene = glint::build_scene(glint::describe_json_scene(std::move(doc)), *registry, small, nullptr);
    glint::render_image(*scene);
  } catch (const glint::SceneError&) {
  }
  return 0;
}
