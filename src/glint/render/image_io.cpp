#include "glint/render/image_io.h"

#include "glint/contract/files.h"
#include "glint/render/color.h"
#include "glint/render/exr_file.h"
#include "glint/render/image_library.h"
#include "glint/render/png_file.h"
#include "glint/render/rgb_image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace glint {
namespace {

std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  for (auto& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// EXR and PNG are written here; other formats through OpenImageIO.
void write_pixels(const std::filesystem::path& path, int width, int height, const std::vector<std::string>& names,
                  PixelType type, const void* pixels, const Metadata& metadata, bool scene_linear) {
  Metadata tagged{{"Software", "glint"}};
  tagged.insert(tagged.end(), metadata.begin(), metadata.end());
  const std::string extension = lower_extension(path);
  if (extension == ".exr" && type == PixelType::Float) {
    ExrLayout layout{width, height, 0, 0, 0, 0, {}};
    for (const auto& name : names) layout.channels.push_back({name, false});
    if (scene_linear) tagged.emplace_back("glint:colorspace", "lin_srgb");
    write_file_atomically(path, encode_exr(layout, pixels, tagged, scene_linear));
  } else if (extension == ".png" && type == PixelType::UInt8 && names.size() <= 4) {
    write_file_atomically(path, encode_png(width, height, int(names.size()), static_cast<const uint8_t*>(pixels), tagged));
  } else {
    image_library().write(path, width, height, names, type, pixels, metadata, scene_linear);
  }
}

std::vector<uint8_t> quantize(const std::vector<float>& values) {
  std::vector<uint8_t> bytes(values.size());
  for (size_t i = 0; i < values.size(); ++i)
    bytes[i] = uint8_t(std::lround(std::clamp(std::isfinite(values[i]) ? values[i] : 0.f, 0.f, 1.f) * 255.f));
  return bytes;
}

}  // namespace

bool is_linear_format(const std::filesystem::path& path) {
  const std::string e = lower_extension(path);
  return e == ".exr" || e == ".hdr" || e == ".pfm" || e == ".tif" || e == ".tiff";
}

void write_film(const Film& film, const std::filesystem::path& path, const ColorManager& colors,
                const std::string& display, const std::string& view, const Metadata& metadata) {
  const int w = film.width(), h = film.height();
  const FilmSettings& fs = film.settings();
  const bool linear = is_linear_format(path);
  std::vector<std::string> names{"R", "G", "B"};
  if (linear && fs.aov_depth) names.push_back("Z");
  if (linear && fs.aov_normal) names.insert(names.end(), {"N.X", "N.Y", "N.Z"});
  if (linear && fs.aov_albedo) names.insert(names.end(), {"albedo.R", "albedo.G", "albedo.B"});
  const size_t nc = names.size();
  std::vector<float> data(size_t(w) * h * nc);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const PixelValue& p = film.at(x, y);
      float* d = &data[(size_t(y) * w + x) * nc];
      size_t c = 0;
      for (int k = 0; k < 3; ++k) d[c++] = float(p.rgb[k]);
      if (!linear) continue;
      if (fs.aov_depth) d[c++] = float(p.depth);
      if (fs.aov_normal)
        for (int k = 0; k < 3; ++k) d[c++] = float(p.normal[k]);
      if (fs.aov_albedo)
        for (int k = 0; k < 3; ++k) d[c++] = float(p.albedo[k]);
    }
  if (linear) {
    write_pixels(path, w, h, names, PixelType::Float, data.data(), metadata, true);
    return;
  }
  colors.to_display(data, display, view);
  write_pixels(path, w, h, names, PixelType::UInt8, quantize(data).data(), metadata, false);
}

void write_image(const Image& image, const std::filesystem::path& path) {
  if (is_linear_format(path))
    write_pixels(path, image.width, image.height, image.channel_names, PixelType::Float, image.pixels.data(), {}, false);
  else
    write_pixels(path, image.width, image.height, image.channel_names, PixelType::UInt8, quantize(image.pixels).data(),
                 {}, false);
}

void check_output_format(const std::string& extension) {
  if (extension.empty() || extension.find_first_of("/.") != std::string::npos)
    throw std::runtime_error("cannot write images of format \"" + extension +
                             "\" (an extension such as exr, png, jpg, tif, hdr)");
  std::string lower = extension;
  for (auto& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "exr" || lower == "png" || image_library().writes(extension)) return;
  throw std::runtime_error("cannot write images of format \"" + extension +
                           "\" (an extension such as exr, png, jpg, tif, hdr)");
}

void check_image_size(const std::filesystem::path& path, int64_t width, int64_t height, int64_t channels) {
  if (width <= 0 || height <= 0 || channels <= 0)
    throw std::runtime_error("cannot read " + path.string() + ": its header gives a size of " + std::to_string(width) +
                             "x" + std::to_string(height) + " with " + std::to_string(channels) + " channels");
  if (width > kMaxImageSide || height > kMaxImageSide || width * height > kMaxImagePixels || channels > 64)
    throw std::runtime_error("cannot read " + path.string() + ": its header gives " + std::to_string(width) + "x" +
                             std::to_string(height) + " pixels of " + std::to_string(channels) +
                             " channels, more than glint reads (" + std::to_string(kMaxImagePixels >> 20) +
                             " Mpixels, " + std::to_string(kMaxImageSide) + " a side, 64 channels)");
}

Image read_image(const std::filesystem::path& path) { return image_library().read(path); }

std::string read_image_attribute(const std::filesystem::path& path, const std::string& name) {
  const std::string extension = lower_extension(path);
  if (extension == ".png") return read_png_text(path, name);
  if (extension != ".exr") return image_library().attribute(path, name);
  try {
    const ExrHeader header = read_exr_header(path);
    const auto it = header.strings.find(name);
    return it == header.strings.end() ? "" : it->second;
  } catch (const std::runtime_error&) {
    return "";  // unreadable: as if the attribute were absent
  }
}

RgbImage rgb_image(const Image& image) {
  if (image.width <= 0 || image.height <= 0 || image.channels <= 0) throw std::runtime_error("the image is empty");
  RgbImage out{image.width, image.height, std::vector<float>(size_t(image.width) * image.height * 3)};
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 3; ++c) out.pixel(x, y)[c] = image.at(x, y, image.channels >= 3 ? c : 0);
  return out;
}

Image to_image(const RgbImage& image) {
  return Image{image.width, image.height, 3, {"R", "G", "B"}, image.rgb};
}

}  // namespace glint
