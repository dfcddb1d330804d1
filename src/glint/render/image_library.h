// What glint asks of OpenImageIO, which lives in a module of its own (lib/glint/glint_oiio.so)
// loaded on first use: loading OpenImageIO binds some 260 shared libraries, about 0.35 s and
// 130 MiB, more than a small render costs. A render that reads no image and writes EXR or PNG
// (exr_file.h, png_file.h) never loads it.
#pragma once

#include "glint/render/image_io.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace glint {

struct ImageInfo {
  int width = 0, height = 0, channels = 0;
  bool floating_point = false;  // half or float pixels
};

enum class PixelType { UInt8, Float };

enum class TextureWrap { Periodic, Clamp, Black, Mirror };

struct TextureStats {
  double memory_mb = 0;      // tile cache memory in use
  double max_memory_mb = 0;  // its limit
  int64_t bytes_read = 0;    // uncompressed pixel bytes read from files
  int files = 0;             // distinct files opened
  int tiles = 0;             // tiles read into the cache
};

// The filtered lookups of TextureSystem (kits/texturing/texture_system.h), on the module's side.
class TextureBackend {
 public:
  virtual ~TextureBackend() = default;
  // The handle of a file for lookups; throws std::runtime_error naming it.
  virtual void* handle(const std::filesystem::path& file) = 0;
  virtual bool texture(void* handle, TextureWrap wrap, bool filter, float s, float t, float dsdx, float dtdx,
                       float dsdy, float dtdy, int channels, float* out) const = 0;
  virtual bool environment(void* handle, const float dir[3], const float ddx[3], const float ddy[3], int channels,
                           float* out) const = 0;
  virtual void set_max_memory_mb(double mb) = 0;
  virtual TextureStats stats() const = 0;
  virtual std::string report() const = 0;
};

// Every call may be made from any thread. Errors are std::runtime_error naming the file.
class ImageLibrary {
 public:
  virtual ~ImageLibrary() = default;
  // Pixels as stored, alpha unassociated (straight, as PNG stores it).
  virtual Image read(const std::filesystem::path& path) const = 0;
  // The header only, checked against glint's size limits; errors begin "cannot read image".
  virtual ImageInfo info(const std::filesystem::path& path) const = 0;
  virtual std::string attribute(const std::filesystem::path& path, const std::string& name) const = 0;
  virtual bool writes(const std::string& extension) const = 0;
  // `pixels`: width x height x names.size() values of `type`, interleaved, rows top first.
  // Written atomically; `scene_linear` tags glint's linear Rec.709.
  virtual void write(const std::filesystem::path& path, int width, int height, const std::vector<std::string>& names,
                     PixelType type, const void* pixels, const Metadata& metadata, bool scene_linear) const = 0;
  // A tiled, MIP-mapped half-float EXR of `in` (maketx) at `out`; converted from the OCIO
  // colour space `from` to `to` of `ocio_config` unless `from` is empty.
  virtual void make_texture(const std::filesystem::path& in, const std::filesystem::path& out, const std::string& from,
                            const std::string& to, const std::filesystem::path& ocio_config, bool environment) const = 0;
  virtual std::unique_ptr<TextureBackend> texture_backend() const = 0;
};

// Loads the module the first time; throws std::runtime_error when it cannot.
const ImageLibrary& image_library();

}  // namespace glint

// The one symbol the module exports.
extern "C" const glint::ImageLibrary* glint_image_library();
