// Images stored inside a glTF file (a .glb's binary chunk, or a data: URI) as files OpenImageIO
// can read: each is written once, as its encoded bytes, into glint's file cache.
#pragma once

#include <filesystem>

namespace glint {

// The cached file holding image `index` of the glTF file at `gltf`, written (atomically, sealed)
// when missing. Throws std::runtime_error naming the file and the image.
std::filesystem::path gltf_image_file(const std::filesystem::path& gltf, int index);

}  // namespace glint
