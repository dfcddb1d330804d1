#include "glint/render/image_io.h"

#include "glint/render/color.h"

#include <OpenImageIO/imageio.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <atomic>
#include <stdexcept>

namespace glint {
namespace {

std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  for (auto& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace

void remove_stale_temporaries(const std::filesystem::path& dir, const std::filesystem::path& path) {
  const std::string prefix = "." + path.stem().string() + ".tmp-";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || entry.path().extension() != path.extension()) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && kill(pid_t(pid), 0) != 0 && errno == ESRCH) std::filesystem::remove(entry.path(), ec);
  }
}

namespace {

// Writes through a temporary file in the same folder, then renames it into place.
void write_atomically(const std::filesystem::path& path, int width, int height,
                      const std::vector<std::string>& names, OIIO::TypeDesc format, const void* data,
                      OIIO::TypeDesc data_type, const Metadata& metadata = {}, bool scene_linear = false) {
  static std::atomic<int> counter{0};
  const auto dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  if (!std::filesystem::is_directory(dir))
    throw std::runtime_error("cannot write " + path.string() + ": folder " + dir.string() + " does not exist");
  remove_stale_temporaries(dir, path);
  const auto tmp = dir / ("." + path.stem().string() + ".tmp-" + std::to_string(getpid()) + "-" +
                          std::to_string(counter++) + path.extension().string());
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
  bool ok = out->open(tmp.string(), spec) && out->write_image(data_type, data) && out->close();
  if (!ok) {
    const std::string err = out->geterror();
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path.string() + ": " + err);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path.string() + ": " + ec.message());
  }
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

Image read_image(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error("cannot read " + path.string() + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error("cannot read " + path.string() + ": not a regular file");
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw std::runtime_error("cannot read " + path.string() + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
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
