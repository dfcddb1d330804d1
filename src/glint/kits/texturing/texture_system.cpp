#include "glint/kits/texturing/texture_system.h"

#include "glint/contract/files.h"
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/file_cache.h"
#include "glint/render/image_io.h"

#include <OpenImageIO/Imath.h>
#include <OpenImageIO/color.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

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

OIIO::TextureOpt::Wrap oiio_wrap(TextureWrap w) {
  switch (w) {
    case TextureWrap::Clamp: return OIIO::TextureOpt::WrapClamp;
    case TextureWrap::Black: return OIIO::TextureOpt::WrapBlack;
    case TextureWrap::Mirror: return OIIO::TextureOpt::WrapMirror;
    case TextureWrap::Periodic: break;
  }
  return OIIO::TextureOpt::WrapPeriodic;
}

OIIO::ImageSpec read_spec(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error("cannot read image " + path.string() +
                             (std::filesystem::exists(path) ? ": not a file" : ": no such file"));
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw std::runtime_error("cannot read image " + path.string() + ": " + OIIO::geterror());
  check_image_size(path, in->spec().width, in->spec().height, in->spec().nchannels);
  return in->spec();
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
    const OIIO::TypeDesc format = read_spec(path).format;
    return format.is_floating_point() ? kLinear : "srgb_display";
  }
  OIIO::ColorConfig config(ocio_config().string());
  for (const auto& name : config.getColorSpaceNames())
    if (name == colorspace) return name;
  std::string known = "auto, sRGB, linear, raw";
  for (const auto& name : config.getColorSpaceNames()) known += ", " + name;
  throw std::runtime_error("unknown colour space \"" + colorspace + "\" for " + path.string() + " (known: " + known + ")");
}

void make_texture_file(const std::filesystem::path& in, const std::filesystem::path& out,
                       const std::string& colorspace, bool environment) {
  const std::string space = resolve_texture_colorspace(in, colorspace);
  OIIO::ImageSpec config;
  config.format = OIIO::TypeDesc::HALF;
  config.tile_width = config.tile_height = 64;
  config.attribute("compression", "zip");
  config.attribute("maketx:filtername", "box");
  if (!space.empty() && space != kLinear) {
    config.attribute("maketx:incolorspace", space);
    config.attribute("maketx:outcolorspace", kLinear);
    config.attribute("maketx:colorconfig", ocio_config().string());
  }
  // Written under an exclusive temporary name and renamed: a reader never sees half a texture.
  TemporaryFile tmp(out);
  std::ostringstream log;
  const auto mode = environment ? OIIO::ImageBufAlgo::MakeTxEnvLatl : OIIO::ImageBufAlgo::MakeTxTexture;
  config.attribute("maketx:fileformatname", "exr");
  if (!OIIO::ImageBufAlgo::make_texture(mode, in.string(), tmp.path().string(), config, &log))
    throw std::runtime_error("cannot make a texture of " + in.string() + ": " + OIIO::geterror());
  tmp.commit();
}

struct TextureSystem::Impl {
  OIIO::TextureSystem* ts = nullptr;
  std::mutex mutex;
  std::map<std::pair<std::string, std::string>, std::unique_ptr<TextureFile>> files;
};

TextureSystem& TextureSystem::shared() {
  // Lives as long as the process and is never destroyed: OpenImageIO 2.4's TextureSystem::destroy
  // frees its object through a pointer of the wrong type (AddressSanitizer's new-delete type
  // mismatch), and at exit nothing needs its memory back.
  static TextureSystem* system = new TextureSystem;
  return *system;
}

TextureSystem::TextureSystem() : impl_(std::make_unique<Impl>()) {
  impl_->ts = OIIO::TextureSystem::create(false);
  // Untiled files are cut into 64 x 64 tiles in the cache, and files without MIP levels get
  // them on the fly, so any image works, only slower than a maketx texture.
  impl_->ts->attribute("automip", 1);
  impl_->ts->attribute("autotile", 64);
}

TextureSystem::~TextureSystem() { OIIO::TextureSystem::destroy(impl_->ts); }

const TextureFile& TextureSystem::open(const std::filesystem::path& path, const std::string& colorspace) {
  std::lock_guard lock(impl_->mutex);
  auto& slot = impl_->files[{path.string(), colorspace}];
  if (slot) return *slot;
  read_spec(path);  // a missing, unreadable or absurdly large image is refused before any conversion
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
    const auto folder = file_cache_folder("GLINT_TEXTURE_CACHE", "textures");
    char name[40];
    std::snprintf(name, sizeof name, "%016zx.exr", std::hash<std::string>()(key.str()));
    file->resolved = folder / (absolute.stem().string() + "-" + name);
    if (!cache_entry_sealed(file->resolved, key.str())) {
      make_texture_file(path, file->resolved, colorspace);
      seal_cache_entry(file->resolved, key.str());
    }
  }
  const OIIO::ImageSpec spec = read_spec(file->resolved);
  file->width = spec.width, file->height = spec.height, file->channels = spec.nchannels;
  file->handle = impl_->ts->get_texture_handle(OIIO::ustring(file->resolved.string()));
  if (!file->handle) throw std::runtime_error("cannot open texture " + path.string() + ": " + impl_->ts->geterror());
  slot = std::move(file);
  return *slot;
}

Color TextureSystem::texture(const TextureFile& file, const TextureLookup& l) const {
  OIIO::TextureOpt opt;
  opt.swrap = opt.twrap = oiio_wrap(l.wrap);
  if (!std::isfinite(l.s) || !std::isfinite(l.t)) return Color(0.0);
  float dsdx = derivative(l.dsdx), dtdx = derivative(l.dtdx), dsdy = derivative(l.dsdy), dtdy = derivative(l.dtdy);
  if (!l.filter) {
    opt.mipmode = OIIO::TextureOpt::MipModeNoMIP;
    opt.interpmode = OIIO::TextureOpt::InterpClosest;
    dsdx = dtdx = dsdy = dtdy = 0;
  }
  const int n = file.channels >= 3 ? 3 : 1;
  float v[3] = {0, 0, 0};
  auto* handle = static_cast<OIIO::TextureSystem::TextureHandle*>(file.handle);
  if (!impl_->ts->texture(handle, nullptr, opt, reduce(l.s, l.wrap), reduce(l.t, l.wrap), dsdx, dtdx, dsdy, dtdy, n, v))
    return Color(0.0);
  return to_color(v, n);
}

Color TextureSystem::environment(const TextureFile& file, const Vec3& dir, const Vec3& ddx, const Vec3& ddy) const {
  OIIO::TextureOpt opt;
  const int n = file.channels >= 3 ? 3 : 1;
  float v[3] = {0, 0, 0};
  auto* handle = static_cast<OIIO::TextureSystem::TextureHandle*>(file.handle);
  const Imath::V3f r(float(dir.x), float(dir.y), float(dir.z)), rx(float(ddx.x), float(ddx.y), float(ddx.z)),
      ry(float(ddy.x), float(ddy.y), float(ddy.z));
  if (!impl_->ts->environment(handle, nullptr, opt, r, rx, ry, n, v)) return Color(0.0);
  return to_color(v, n);
}

void TextureSystem::set_max_memory_mb(double mb) { impl_->ts->attribute("max_memory_MB", float(mb)); }

TextureStats TextureSystem::stats() const {
  TextureStats s;
  OIIO::ImageCache* cache = impl_->ts->imagecache();
  int64_t memory = 0;
  float limit = 0;
  cache->getattribute("stat:cache_memory_used", OIIO::TypeInt64, &memory);
  cache->getattribute("max_memory_MB", OIIO::TypeFloat, &limit);
  cache->getattribute("stat:bytes_read", OIIO::TypeInt64, &s.bytes_read);
  cache->getattribute("stat:unique_files", OIIO::TypeInt, &s.files);
  cache->getattribute("stat:tiles_created", OIIO::TypeInt, &s.tiles);
  s.memory_mb = double(memory) / (1024.0 * 1024.0);
  s.max_memory_mb = limit;
  return s;
}

std::string TextureSystem::report() const { return impl_->ts->getstats(1, true); }

}  // namespace glint
