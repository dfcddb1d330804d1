#include "glint/kits/texturing/texture_system.h"

#include "glint/contract/files.h"
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/file_cache.h"
#include "glint/render/color.h"
#include "glint/render/exr_file.h"
#include "glint/render/image_io.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace glint {
namespace {

constexpr const char* kLinear = "lin_srgb";  // glint's scene-linear space in its OCIO config

std::filesystem::path ocio_config() { return data_directory() / "ocio" / "config.ocio"; }

// The config the output goes out through ($OCIO, or glint's own): a texture that names one of
// its colour spaces comes in through it.
const ColorManager& active_colors() {
  static const ColorManager colors;
  return colors;
}
bool is_glint_space(const std::string& space) { return space.empty() || space == kLinear || space == "srgb_display"; }

// A texture of an image in a colour space of the active config: its pixels converted into
// glint's working space first, then made a texture as they are.
void make_texture_through_config(const std::filesystem::path& in, const std::filesystem::path& out,
                                 const std::string& space, bool environment) {
  Image image = read_image(in);
  active_colors().to_working_space(image.pixels.data(), size_t(image.width) * image.height, image.channels, space);
  ExrLayout layout{image.width, image.height, 0, 0, 0, 0, {}};
  for (const auto& name : image.channel_names) layout.channels.push_back({name, false});
  const std::string bytes = encode_exr(layout, image.pixels.data(), {});
  TemporaryFile linear(out.string() + ".linear.exr");
  write_all(linear.fd(), bytes, linear.path());
  image_library().make_texture(linear.path(), out, "", kLinear, ocio_config(), environment);
}

// The header, checked against glint's limits; a missing file is refused before OpenImageIO loads.
ImageInfo read_info(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error("cannot read image " + path.string() +
                             (std::filesystem::exists(path) ? ": not a file" : ": no such file"));
  return image_library().info(path);
}

// Periodic and mirrored coordinates brought near [0, 1) in double: OpenImageIO wraps in float,
// and far from the origin (a ground plane's horizon) the rounding of s - floor(s) can land on
// the texel one past the edge.
float reduce(double x, TextureWrap wrap) {
  if (wrap == TextureWrap::Periodic) x -= std::floor(x);
  else if (wrap == TextureWrap::Mirror) x = 1.0 - std::abs(x - 2.0 * std::floor(0.5 * x) - 1.0);
  else return float(std::clamp(x, -1.0, 2.0));
  const float f = float(x);
  return f < 1.0f ? f : std::nextafter(1.0f, 0.0f);
}

// A footprint wider than the texture reads the coarsest level anyway; keeps floats finite.
float derivative(double d) { return std::isfinite(d) ? float(std::clamp(d, -16.0, 16.0)) : 0.0f; }

Color to_color(const float* v, int channels) { return channels >= 3 ? Color(v[0], v[1], v[2]) : Color(v[0]); }

}  // namespace

std::string resolve_texture_colorspace(const std::filesystem::path& path, const std::string& colorspace) {
  if (colorspace == "raw") return "";
  if (colorspace == "linear") return kLinear;
  if (colorspace == "sRGB") return "srgb_display";
  if (colorspace == "auto") {
    return read_info(path).floating_point ? kLinear : "srgb_display";
  }
  if (active_colors().has_color_space(colorspace)) return colorspace;
  std::string known = "auto, sRGB, linear, raw";
  for (const auto& name : active_colors().color_spaces()) known += ", " + name;
  throw std::runtime_error("unknown colour space \"" + colorspace + "\" for " + path.string() +
                           " (known: " + known + ", from the OpenColorIO config of the output)");
}

void make_texture_file(const std::filesystem::path& in, const std::filesystem::path& out,
                       const std::string& colorspace, bool environment) {
  const std::string space = resolve_texture_colorspace(in, colorspace);
  if (!is_glint_space(space)) return make_texture_through_config(in, out, space, environment);
  const bool convert = !space.empty() && space != kLinear;
  image_library().make_texture(in, out, convert ? space : "", kLinear, ocio_config(), environment);
}

struct TextureSystem::Impl {
  std::mutex mutex;
  std::map<std::pair<std::string, std::string>, std::unique_ptr<TextureFile>> files;
  std::unique_ptr<TextureBackend> backend;  // made with the first file, so that OpenImageIO loads only then
  double max_memory_mb = 0;                 // 0: OpenImageIO's default

  TextureBackend& lookups() {
    if (!backend) {
      backend = image_library().texture_backend();
      if (max_memory_mb > 0) backend->set_max_memory_mb(max_memory_mb);
    }
    return *backend;
  }
};

TextureSystem& TextureSystem::shared() {
  // Lives as long as the process and is never destroyed (OpenImageIO's TextureSystem is not
  // either; oiio/oiio_textures.cpp says why), and at exit nothing needs its memory back.
  static TextureSystem* system = new TextureSystem;
  return *system;
}

TextureSystem::TextureSystem() : impl_(std::make_unique<Impl>()) {}

TextureSystem::~TextureSystem() = default;

const TextureFile& TextureSystem::open(const std::filesystem::path& path, const std::string& colorspace) {
  std::lock_guard lock(impl_->mutex);
  auto& slot = impl_->files[{path.string(), colorspace}];
  if (slot) return *slot;
  read_info(path);  // a missing, unreadable or absurdly large image is refused before any conversion
  auto file = std::make_unique<TextureFile>();
  file->source = path;
  file->resolved = path;
  const std::string space = resolve_texture_colorspace(path, colorspace);
  file->colorspace = space.empty() ? "raw" : space == kLinear ? "linear" : space == "srgb_display" ? "sRGB" : space;
  if (!space.empty() && space != kLinear) {
    // Keyed by what the result depends on, so an edited image is converted again.
    const auto absolute = std::filesystem::absolute(path).lexically_normal();
    std::ostringstream key;
    key << absolute.string() << '|' << std::filesystem::file_size(path) << '|'
        << std::filesystem::last_write_time(path).time_since_epoch().count() << '|' << space << "|1";
    if (!is_glint_space(space)) key << '|' << active_colors().config_identity();
    const auto folder = file_cache_folder("GLINT_TEXTURE_CACHE", "textures");
    char name[40];
    std::snprintf(name, sizeof name, "%016zx.exr", std::hash<std::string>()(key.str()));
    file->resolved = folder / (absolute.stem().string() + "-" + name);
    if (!cache_entry_sealed(file->resolved, key.str())) {
      make_texture_file(path, file->resolved, colorspace);
      seal_cache_entry(file->resolved, key.str());
    }
  }
  const ImageInfo info = read_info(file->resolved);
  file->width = info.width, file->height = info.height, file->channels = info.channels;
  file->handle = impl_->lookups().handle(file->resolved);
  slot = std::move(file);
  return *slot;
}

Color TextureSystem::texture(const TextureFile& file, const TextureLookup& l) const {
  if (!std::isfinite(l.s) || !std::isfinite(l.t)) return Color(0.0);
  float dsdx = derivative(l.dsdx), dtdx = derivative(l.dtdx), dsdy = derivative(l.dsdy), dtdy = derivative(l.dtdy);
  if (!l.filter) dsdx = dtdx = dsdy = dtdy = 0;
  const int n = file.channels >= 3 ? 3 : 1;
  float v[3] = {0, 0, 0};
  if (!impl_->backend->texture(file.handle, l.wrap, l.filter, reduce(l.s, l.wrap), reduce(l.t, l.wrap), dsdx, dtdx,
                               dsdy, dtdy, n, v))
    return Color(0.0);
  return to_color(v, n);
}

Color TextureSystem::environment(const TextureFile& file, const Vec3& dir, const Vec3& ddx, const Vec3& ddy) const {
  const int n = file.channels >= 3 ? 3 : 1;
  float v[3] = {0, 0, 0};
  const float r[3] = {float(dir.x), float(dir.y), float(dir.z)}, rx[3] = {float(ddx.x), float(ddx.y), float(ddx.z)},
              ry[3] = {float(ddy.x), float(ddy.y), float(ddy.z)};
  if (!impl_->backend->environment(file.handle, r, rx, ry, n, v)) return Color(0.0);
  return to_color(v, n);
}

void TextureSystem::set_max_memory_mb(double mb) {
  std::lock_guard lock(impl_->mutex);
  impl_->max_memory_mb = mb;
  if (impl_->backend) impl_->backend->set_max_memory_mb(mb);
}

TextureStats TextureSystem::stats() const {
  std::lock_guard lock(impl_->mutex);
  if (impl_->backend) return impl_->backend->stats();
  TextureStats none;
  none.max_memory_mb = impl_->max_memory_mb;
  return none;
}

std::string TextureSystem::report() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->backend ? impl_->backend->report() : "no image textures were opened\n";
}

}  // namespace glint
