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
// Throws std::runtime_error with OIIO's message.
Image read_image(const std::filesystem::path& path);
// Temporaries are ".<stem>.tmp-<pid>[-<n>]<ext>" beside their target. Removes those of `path`
// whose process no longer runs (killed mid-write), so an interrupted batch leaves nothing behind
// once it is run again.
void remove_stale_temporaries(const std::filesystem::path& dir, const std::filesystem::path& path);
// A string attribute of an image's header ("" when absent or unreadable).
std::string read_image_attribute(const std::filesystem::path& path, const std::string& name);

}  // namespace glint
