#include "glint/kits/texturing/synthesis_cache.h"

#include "glint/contract/files.h"
#include "glint/kits/texturing/file_cache.h"
#include "glint/render/image_io.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace glint {
namespace {

// FNV-1a, 64 bits: the same key on every platform and compiler (std::hash is not).
uint64_t fnv1a(const std::string& bytes, uint64_t h = 0xcbf29ce484222325ULL) {
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

// An entry is usable when it reads as an image of the requested size with finite RGB.
bool usable(const std::filesystem::path& file, const SynthesisOptions& o) {
  try {
    const Image image = read_image(file);
    if (image.width != o.width || image.height != o.height || image.channels < 3) return false;
    for (float v : image.pixels)
      if (!std::isfinite(v)) return false;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::filesystem::path synthesis_cache_folder() { return file_cache_folder("GLINT_CACHE_DIR", "synth"); }

std::string synthesis_cache_key(const std::string& example_bytes, const SynthesisOptions& o) {
  std::ostringstream options;
  options << "glint-synth|" << kSynthesisVersion << '|' << o.width << 'x' << o.height << '|' << o.seed << '|'
          << o.tileable << '|' << o.levels << '|' << o.iterations << '|' << o.blend_iterations << '|'
          << o.robust_exponent << '|';
  for (int s : o.patch_sizes) options << s << ',';
  char key[17];
  std::snprintf(key, sizeof key, "%016llx", static_cast<unsigned long long>(fnv1a(options.str(), fnv1a(example_bytes))));
  return key;
}

CachedSynthesis cached_synthesis(const std::filesystem::path& example, const SynthesisOptions& options,
                                 const SynthesisProgress& progress) {
  const std::string bytes = read_whole_file(example, kMaxDataFileBytes);
  const auto folder = synthesis_cache_folder();
  CachedSynthesis out;
  out.file = folder / (example.stem().string() + "-" + synthesis_cache_key(bytes, options) + ".exr");
  const std::string key = out.file.filename().string();
  if (cache_entry_sealed(out.file, key) && usable(out.file, options)) return out;
  const RgbImage input = rgb_image(read_image(example));
  const SynthesisResult result = synthesize_texture(input, options, progress);
  write_image(to_image(result.image), out.file);
  seal_cache_entry(out.file, key);
  out.generated = true;
  return out;
}

}  // namespace glint
