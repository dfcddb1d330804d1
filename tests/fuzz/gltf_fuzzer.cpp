// Fuzzes the glTF reader (JSON .gltf and binary .glb): any input gives a mesh or a clear
// std::runtime_error.
#include "glint/kits/geometry/mesh_data.h"

#include <cstdint>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    glint::parse_gltf_meshes(data, size, "fuzz.glb");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
