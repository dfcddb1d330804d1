// The PNG files glint writes itself, through libpng alone (OpenImageIO is loaded only for other
// formats: render/image_library.h): 8-bit, with the metadata as text chunks.
#pragma once

#include "glint/render/image_io.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace glint {

// `pixels`: width x height x channels bytes (1 to 4 channels: grey, grey-alpha, RGB, RGBA),
// interleaved, rows top first.
std::string encode_png(int width, int height, int channels, const uint8_t* pixels, const Metadata& text);
// The text chunk `key` of a PNG file; "" when it has none or the file is no readable PNG.
std::string read_png_text(const std::filesystem::path& path, const std::string& key);
// How a PNG file says its values are encoded: kPngSrgb for an sRGB chunk, the decoding exponent
// 1/g for a gAMA chunk of g, 0 when it says neither (or is no readable PNG).
inline constexpr double kPngSrgb = -1;
double read_png_gamma(const std::filesystem::path& path);

}  // namespace glint
