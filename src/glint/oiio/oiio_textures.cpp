// TextureBackend on OpenImageIO's TextureSystem.
#include "glint/oiio/oiio_module.h"

#include <OpenImageIO/Imath.h>
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/texture.h>

#include <stdexcept>

namespace glint::oiio {
namespace {

OIIO::TextureOpt::Wrap oiio_wrap(TextureWrap w) {
  switch (w) {
    case TextureWrap::Clamp: return OIIO::TextureOpt::WrapClamp;
    case TextureWrap::Black: return OIIO::TextureOpt::WrapBlack;
    case TextureWrap::Mirror: return OIIO::TextureOpt::WrapMirror;
    case TextureWrap::Periodic: break;
  }
  return OIIO::TextureOpt::WrapPeriodic;
}

class Textures : public TextureBackend {
 public:
  Textures() : ts_(OIIO::TextureSystem::create(false)) {
    // Untiled files are cut into 64 x 64 tiles in the cache, and files without MIP levels get
    // them on the fly, so any image works, only slower than a maketx texture.
    ts_->attribute("automip", 1);
    ts_->attribute("autotile", 64);
  }
  // Never destroyed: OpenImageIO 2.4's TextureSystem::destroy frees its object through a pointer
  // of the wrong type (AddressSanitizer's new-delete type mismatch), and TextureSystem::shared()
  // keeps this backend for the process's life anyway.

  void* handle(const std::filesystem::path& file) override {
    void* h = ts_->get_texture_handle(OIIO::ustring(file.string()));
    if (!h) throw std::runtime_error("cannot open texture " + file.string() + ": " + ts_->geterror());
    return h;
  }

  bool texture(void* handle, TextureWrap wrap, bool filter, float s, float t, float dsdx, float dtdx, float dsdy,
               float dtdy, int channels, float* out) const override {
    OIIO::TextureOpt opt;
    opt.swrap = opt.twrap = oiio_wrap(wrap);
    if (!filter) {
      opt.mipmode = OIIO::TextureOpt::MipModeNoMIP;
      opt.interpmode = OIIO::TextureOpt::InterpClosest;
    }
    return ts_->texture(static_cast<OIIO::TextureSystem::TextureHandle*>(handle), nullptr, opt, s, t, dsdx, dtdx, dsdy,
                        dtdy, channels, out);
  }

  bool environment(void* handle, const float dir[3], const float ddx[3], const float ddy[3], int channels,
                   float* out) const override {
    OIIO::TextureOpt opt;
    const Imath::V3f r(dir[0], dir[1], dir[2]), rx(ddx[0], ddx[1], ddx[2]), ry(ddy[0], ddy[1], ddy[2]);
    return ts_->environment(static_cast<OIIO::TextureSystem::TextureHandle*>(handle), nullptr, opt, r, rx, ry, channels,
                            out);
  }

  void set_max_memory_mb(double mb) override { ts_->attribute("max_memory_MB", float(mb)); }

  TextureStats stats() const override {
    TextureStats s;
    OIIO::ImageCache* cache = ts_->imagecache();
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

  std::string report() const override { return ts_->getstats(1, true); }

 private:
  OIIO::TextureSystem* ts_;
};

}  // namespace

std::unique_ptr<TextureBackend> make_textures() { return std::make_unique<Textures>(); }

}  // namespace glint::oiio
