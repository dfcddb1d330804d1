// Fuzzes the JSON front end and the scene builder, and renders what builds at 4x3 pixels. Any
// input must give a scene or a SceneError: never a crash, a sanitizer report or a hang.
//
// A scene may legitimately ask for hours of work (three million photons, a ray tree 256 deep);
// that is not what this target looks for, so it caps the parameters that size the work before
// building. Every input then costs milliseconds, and a fixed number of runs is a fixed amount of
// work on any machine.
#include "glint/contract/plugin.h"
#include "glint/frontend/builder.h"
#include "glint/render/render.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>

namespace {

// The parameters whose value multiplies a render's cost, with the most a fuzz input may have.
const std::map<std::string, double>& work_caps() {
  static const std::map<std::string, double> caps = {
      {"photons", 2000}, {"passes", 2},  {"max_depth", 6},     {"photon_bounces", 6},
      {"max_rays", 64},  {"nearest", 16}, {"subdivisions", 8}, {"level", 2},
      {"levels", 2},     {"iterations", 2},
  };
  return caps;
}

void cap_work(glint::Json& node) {
  if (node.is_array()) {
    for (auto& item : node) cap_work(item);
  } else if (node.is_object()) {
    for (auto& [key, value] : node.items()) {
      const auto cap = work_caps().find(key);
      if (cap != work_caps().end() && value.is_number() && value.get<double>() > cap->second)
        value = value.is_number_integer() ? glint::Json(int64_t(cap->second)) : glint::Json(cap->second);
      cap_work(value);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static glint::Registry* registry = [] {
    auto* r = new glint::Registry;
    r->load_directories(glint::plugin_search_path({}));
    return r;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    auto parsed = glint::Document::parse_string(text, "fuzz.json", "/nonexistent-fuzz-dir");
    glint::Json root = parsed->root();
    cap_work(root);
    auto doc = glint::Document::from_json(std::move(root), "fuzz.json", "/nonexistent-fuzz-dir");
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
