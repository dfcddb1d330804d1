#include "glint/kits/texturing/synthesis_cache.h"

#include "glint/render/image_io.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace glint {
namespace {

// FNV-1a, 64 bits: the same key on every platform and compiler (std::hash is not).
uint64_t fnv1a(const std::string& bytes, uint64_t h = 0xcbf29ce484222325ULL) {
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

std::string read_bytes(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error("cannot read " + path.string() +
                             (std::filesystem::exists(path, ec) ? ": not a regular file" : ": no such file"));
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return s.str();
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

std::filesystem::path synthesis_cache_folder() {
  if (const char* dir = std::getenv("GLINT_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "glint" / "synth";
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "glint" / "synth";
  return std::filesystem::temp_directory_path() / "glint-synth";
}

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
  const std::string bytes = read_bytes(example);
  const auto folder = synthesis_cache_folder();
  CachedSynthesis out;
  out.file = folder / (example.stem().string() + "-" + synthesis_cache_key(bytes, options) + ".exr");
  if (usable(out.file, options)) return out;
  const RgbImage input = rgb_image(read_image(example));
  const SynthesisResult result = synthesize_texture(input, options, progress);
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw std::runtime_error("cannot create the synthesis cache " + folder.string() + ": " + ec.message());
  write_image(to_image(result.image), out.file);
  out.generated = true;
  return out;
}

}  // namespace glint
