// Fuzzes the glTF reader (JSON .gltf and binary .glb) and the glTF scene front end (nodes,
// cameras, lights, materials and their textures): any input gives a mesh and a scene document, or
// a clear std::runtime_error.
#include "glint/frontend/gltf_scene.h"
#include "glint/kits/geometry/gltf_file.h"

#include <tiny_gltf.h>

#include <cstdint>
#include <stdexcept>

// The scene document of a node graph is one shape per placement: glint takes up to 2^20, which
// is seconds and gigabytes of JSON for one input. The front end is fuzzed below that size, as the
// scene fuzzer caps what sizes a render.
constexpr uint64_t kMaxFuzzedPlacements = 4096;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    glint::parse_gltf_meshes(data, size, "fuzz.glb");
  } catch (const std::runtime_error&) {
  }
  try {
    const auto model = glint::parse_gltf_model(data, size, "fuzz.glb", ".");
    uint64_t placements = 0;
    for (const auto& scene : model->scenes)
      placements += glint::gltf_node_placements(*model, scene.nodes, kMaxFuzzedPlacements);
    if (placements > kMaxFuzzedPlacements) return 0;
    glint::translate_gltf_bytes(data, size, "fuzz.glb");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
