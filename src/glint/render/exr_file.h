// The OpenEXR files glint writes and reads itself, through OpenEXR alone: the linear film and the
// farm parts. OpenImageIO (render/image_library.h) costs a third of a second to load, more than a
// small render; the commonest output and the parts a farm merges do not need it.
#pragma once

#include "glint/render/image_io.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace glint {

struct ExrChannel {
  std::string name;
  bool uint = false;  // 32-bit unsigned integer, else 32-bit float
};

struct ExrLayout {
  int width = 0, height = 0;            // the data window
  int x = 0, y = 0;                     // its corner in the display window
  int full_width = 0, full_height = 0;  // the display window, from (0, 0); 0 means the data window
  std::vector<ExrChannel> channels;
};

struct ExrHeader {
  ExrLayout layout;  // every channel of the file; uint is false for half and float channels
  std::map<std::string, std::string> strings;  // its string attributes
};

// A ZIP-compressed scanline file of `pixels`: 4-byte words interleaved in the order of
// layout.channels, rows top first. `rec709` adds the chromaticities of glint's linear Rec.709.
std::string encode_exr(const ExrLayout& layout, const void* pixels, const Metadata& strings, bool rec709 = false);

// Throws std::runtime_error "cannot read PATH: why" when the file is no readable OpenEXR file or
// its windows are larger than glint reads (check_image_size).
ExrHeader read_exr_header(const std::filesystem::path& path);
// The channels of `layout` (names from the file, of the type asked for; its windows must be the
// file's), interleaved as encode_exr takes them. Throws as read_exr_header does.
std::vector<uint32_t> read_exr_pixels(const std::filesystem::path& path, const ExrLayout& layout);

}  // namespace glint
