#include "glint/render/image_io.h"

#include "glint/contract/files.h"
#include "glint/render/color.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <stdexcept>

namespace glint {
namespace {

std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  for (auto& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// Encodes in memory where the format's writer can (PNG, EXR, TIFF, JPEG...), so that every byte
// reaches the disk through write_file_atomically's checked writes; other writers get an
// exclusive temporary by name.
void write_atomically(const std::filesystem::path& path, int width, int height,
                      const std::vector<std::string>& names, OIIO::TypeDesc format, const void* data,
                      OIIO::TypeDesc data_type, const Metadata& metadata = {}, bool scene_linear = false) {
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out) throw std::runtime_error("cannot write " + path.string() + ": no image format for \"" + path.extension().string() + "\"");
  OIIO::ImageSpec spec(width, height, int(names.size()), format);
  spec.channelnames = names;
  spec.attribute("Software", "glint");
  for (const auto& [key, value] : metadata) spec.attribute(key, value);
  if (format == OIIO::TypeDesc::FLOAT) spec.attribute("compression", "zip");
  if (scene_linear) {  // the film's working space: linear, Rec.709 primaries, D65 white
    const float rec709[8] = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
    spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), rec709);
    spec.attribute("glint:colorspace", "lin_srgb");
  }
  const auto fail = [&](const std::string& why) { throw std::runtime_error("cannot write " + path.string() + ": " + why); };
  if (out->supports("ioproxy")) {
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    if (!out->set_ioproxy(&memory) || !out->open(path.string(), spec) || !out->write_image(data_type, data) ||
        !out->close())
      fail(out->geterror());
    write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    return;
  }
  TemporaryFile tmp(path);
  if (!out->open(tmp.path().string(), spec) || !out->write_image(data_type, data) || !out->close())
    fail(out->geterror());
  tmp.commit();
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
    write_atomically(path, w, h, names, OIIO::TypeDesc::FLOAT, data.data(), OIIO::TypeDesc::FLOAT, metadata, true);
    return;
  }
  colors.to_display(data, display, view);
  std::vector<uint8_t> bytes(data.size());
  for (size_t i = 0; i < data.size(); ++i)
    bytes[i] = uint8_t(std::lround(std::clamp(std::isfinite(data[i]) ? data[i] : 0.f, 0.f, 1.f) * 255.f));
  write_atomically(path, w, h, names, OIIO::TypeDesc::UINT8, bytes.data(), OIIO::TypeDesc::UINT8, metadata);
}

void write_image(const Image& image, const std::filesystem::path& path) {
  write_atomically(path, image.width, image.height, image.channel_names,
                   is_linear_format(path) ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8,
                   image.pixels.data(), OIIO::TypeDesc::FLOAT);
}

void check_output_format(const std::string& extension) {
  if (extension.empty() || extension.find_first_of("/.") != std::string::npos ||
      !OIIO::ImageOutput::create("image." + extension)) {
    OIIO::geterror();  // clear it
    throw std::runtime_error("cannot write images of format \"" + extension +
                             "\" (an extension such as exr, png, jpg, tif, hdr)");
  }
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

Image read_image(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error("cannot read " + path.string() + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error("cannot read " + path.string() + ": not a regular file");
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw std::runtime_error("cannot read " + path.string() + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  check_image_size(path, spec.width, spec.height, spec.nchannels);
  Image image;
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.nchannels;
  image.channel_names = spec.channelnames;
  image.pixels.resize(size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
    throw std::runtime_error("cannot read " + path.string() + ": " + in->geterror());
  return image;
}

std::string read_image_attribute(const std::filesystem::path& path, const std::string& name) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) {
    OIIO::geterror();  // clear it
    return "";
  }
  return in->spec().get_string_attribute(name);
}

}  // namespace glint
