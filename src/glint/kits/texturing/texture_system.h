// The one OpenImageIO TextureSystem every image lookup goes through (image textures, environment
// maps): MIP-mapped, anisotropically filtered lookups from a shared tile cache with a memory
// limit. Plugins reach OpenImageIO only through this header; OpenImageIO itself is loaded with
// the first file opened (render/image_library.h).
//
// Colour: lookups return glint's scene-linear colour (lin_srgb). A file whose pixels are in
// another space (by default: 8- and 16-bit integer images, read as sRGB) is converted once
// through OpenColorIO with glint's config into a linear tiled, MIP-mapped OpenEXR in the texture
// cache folder, and that file is looked up; float images (EXR, HDR) are used as they are, with
// the MIP levels built on the fly when the file has none.
#pragma once

#include "glint/math/math.h"
#include "glint/render/image_library.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace glint {

// An opened image; owned by the TextureSystem and valid for the program's life.
struct TextureFile {
  std::filesystem::path source;   // the file the scene named
  std::filesystem::path resolved; // the file looked up (the converted one, or source)
  std::string colorspace;         // what the source was read as: "sRGB", "linear", "raw" or an OCIO name
  int width = 0, height = 0, channels = 0;
  void* handle = nullptr;  // the TextureBackend's
};

// One lookup: texture coordinates (s right, t down the image, both in [0, 1] over it) and their
// changes one pixel over in x and y, the footprint the filter covers.
struct TextureLookup {
  double s = 0, t = 0;
  double dsdx = 0, dtdx = 0, dsdy = 0, dtdy = 0;
  TextureWrap wrap = TextureWrap::Periodic;
  bool filter = true;  // false: the nearest texel of the full-resolution image (no MIP levels)
};


class TextureSystem {
 public:
  static TextureSystem& shared();
  ~TextureSystem();

  // Opens an image once per (path, colorspace); colorspace is "auto", "sRGB", "linear", "raw"
  // (values as stored: data such as heights or normals) or a colour space of glint's OpenColorIO
  // config. Throws std::runtime_error naming the file when it cannot be read or converted.
  const TextureFile& open(const std::filesystem::path& path, const std::string& colorspace = "auto");

  // Filtered colour (channel 0 repeated for one-channel images).
  Color texture(const TextureFile& file, const TextureLookup& lookup) const;
  Color texture(const TextureFile& file, double s, double t, double dsdx, double dtdx, double dsdy, double dtdy,
                TextureWrap wrap, bool filter = true) const {
    return texture(file, TextureLookup{s, t, dsdx, dtdx, dsdy, dtdy, wrap, filter});
  }
  // A lat-long environment map seen along dir, filtered over the direction's changes ddx, ddy one
  // pixel over, in OpenImageIO's lat-long convention (TextureSystem::environment: +y up).
  Color environment(const TextureFile& file, const Vec3& dir, const Vec3& ddx, const Vec3& ddy) const;

  void set_max_memory_mb(double mb);
  TextureStats stats() const;
  std::string report() const;  // OpenImageIO's statistics text

 private:
  TextureSystem();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Writes `out` as a tiled, MIP-mapped, half-float linear OpenEXR texture of `in` (OpenImageIO's
// maketx), converted from `colorspace` (as for TextureSystem::open) to glint's linear space; a
// lat-long environment when `environment`. Throws std::runtime_error naming the files.
void make_texture_file(const std::filesystem::path& in, const std::filesystem::path& out,
                       const std::string& colorspace = "auto", bool environment = false);

// The colour space TextureSystem::open reads a file as: an OCIO colour space name of glint's
// config, or "" for values used as stored. Throws for an unknown name.
std::string resolve_texture_colorspace(const std::filesystem::path& path, const std::string& colorspace);

}  // namespace glint
