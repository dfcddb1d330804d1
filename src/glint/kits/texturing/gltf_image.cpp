#include "glint/kits/texturing/gltf_image.h"

#include "glint/contract/files.h"
#include "glint/kits/geometry/gltf_file.h"
#include "glint/kits/texturing/file_cache.h"

#include <tiny_gltf.h>

#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string_view>

namespace glint {
namespace {

// The file extension OpenImageIO picks its reader by, from the bytes themselves (a MIME type may
// be wrong); "" for anything else.
const char* extension_of(std::string_view bytes) {
  if (bytes.substr(0, 8) == "\x89PNG\r\n\x1a\n") return ".png";
  if (bytes.substr(0, 3) == "\xff\xd8\xff") return ".jpg";
  if (bytes.size() >= 12 && bytes.substr(0, 4) == "RIFF" && bytes.substr(8, 4) == "WEBP") return ".webp";
  return "";
}

}  // namespace

std::filesystem::path gltf_image_file(const std::filesystem::path& gltf, int index) {
  const auto model = load_gltf_model(gltf);
  const std::string what = gltf.string() + ": image " + std::to_string(index);
  if (index < 0 || size_t(index) >= model->images.size()) throw std::runtime_error(what + " does not exist");
  const tinygltf::Image& image = model->images[size_t(index)];
  const std::string_view bytes(reinterpret_cast<const char*>(image.image.data()), image.image.size());
  if (bytes.empty()) throw std::runtime_error(what + " holds no data");
  const char* extension = extension_of(bytes);
  if (!*extension) throw std::runtime_error(what + " is neither a PNG, a JPEG nor a WebP image");
  // Named by its content, so two files sharing an image share the entry and an edited one misses.
  const std::string key = std::string(bytes) + '|' + std::to_string(bytes.size()) + "|1";
  char name[24];
  std::snprintf(name, sizeof name, "%016zx", std::hash<std::string>()(key));
  const auto entry = file_cache_folder("GLINT_GLTF_IMAGE_CACHE", "gltf-images") / (std::string(name) + extension);
  const std::string seal = "gltf image " + std::to_string(bytes.size()) + ' ' + name;
  if (!cache_entry_sealed(entry, seal)) {
    write_file_atomically(entry, bytes);
    seal_cache_entry(entry, seal);
  }
  return entry;
}

}  // namespace glint
