// Images in and out through OpenImageIO. Every write is atomic: the file appears complete under
// its name or not at all.
#pragma once

#include "glint/render/film.h"

#include <filesystem>
#include <string>
#include <vector>

namespace glint {

class ColorManager;

struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<std::string> channel_names;
  std::vector<float> pixels;  // interleaved, top row first
  float at(int x, int y, int c) const { return pixels[(size_t(y) * width + x) * channels + c]; }
};

// Linear formats (exr, hdr, pfm, float tiff) get the scene-linear film with its AOVs as extra
// channels; display formats (png, jpg, ...) get the film through the OCIO display/view.
bool is_linear_format(const std::filesystem::path& path);
using Metadata = std::vector<std::pair<std::string, std::string>>;
void write_film(const Film& film, const std::filesystem::path& path, const ColorManager& colors,
                const std::string& display = "", const std::string& view = "", const Metadata& metadata = {});
void write_image(const Image& image, const std::filesystem::path& path);
// Throws std::runtime_error when no image writer takes files ending in `.extension`.
void check_output_format(const std::string& extension);
// Images glint reads: at most this many pixels and this long a side (a header is checked before
// any pixel is allocated; an absurd one is an error naming the file, not an allocation failure).
inline constexpr int64_t kMaxImagePixels = int64_t(1) << 28;
inline constexpr int64_t kMaxImageSide = int64_t(1) << 17;
void check_image_size(const std::filesystem::path& path, int64_t width, int64_t height, int64_t channels);
// Throws std::runtime_error with OIIO's message.
Image read_image(const std::filesystem::path& path);
// A string attribute of an image's header ("" when absent or unreadable).
std::string read_image_attribute(const std::filesystem::path& path, const std::string& name);

}  // namespace glint
