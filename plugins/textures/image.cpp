// An image texture looked up through the core TextureSystem (OpenImageIO): MIP-mapped and
// anisotropically filtered over the pixel's footprint in uv (from ray differentials), with wrap
// modes and a uv transform. 8-bit images are sRGB unless the scene says otherwise.
#include "glint/plugin.h"
#include "glint/texture_system.h"

#include <array>

namespace glint {
namespace {

TextureWrap wrap_mode(const std::string& name) {
  if (name == "clamp") return TextureWrap::Clamp;
  if (name == "black") return TextureWrap::Black;
  if (name == "mirror") return TextureWrap::Mirror;
  return TextureWrap::Periodic;
}

Vec2 pair(const Params& p, const char* name) {
  const auto v = p.get_floats(name);
  if (v.size() != 2) p.fail(name, "must hold 2 numbers [u, v], not " + std::to_string(v.size()));
  return Vec2(v[0], v[1]);
}

class ImageTexture final : public Texture {
 public:
  explicit ImageTexture(const Params& p)
      : wrap_(wrap_mode(p.get_string("wrap"))), filter_(p.get_bool("filter")), offset_(pair(p, "uv_offset")) {
    const Vec2 scale = pair(p, "uv_scale");
    const double a = glm::radians(p.get_float("uv_rotate")), c = std::cos(a), s = std::sin(a);
    // uv' = R(angle) (scale * uv) + offset; images have t down, uv has v up.
    to_st_ = {c * scale.x, -s * scale.y, s * scale.x, c * scale.y};
    const std::filesystem::path path = p.get_path("file");
    try {
      file_ = &TextureSystem::shared().open(path, p.get_string("colorspace"));
    } catch (const std::exception& e) {
      p.fail("file", e.what());
    }
  }

  Color evaluate(const Hit& hit) const override {
    const auto map = [&](double u, double v) { return Vec2(to_st_[0] * u + to_st_[1] * v, to_st_[2] * u + to_st_[3] * v); };
    const Vec2 uv = map(hit.uv.x, hit.uv.y) + offset_;
    const Vec2 dx = map(hit.dudx, hit.dvdx), dy = map(hit.dudy, hit.dvdy);
    return TextureSystem::shared().texture(*file_, uv.x, 1.0 - uv.y, dx.x, -dx.y, dy.x, -dy.y, wrap_, filter_);
  }

 private:
  const TextureFile* file_ = nullptr;
  TextureWrap wrap_;
  bool filter_;
  Vec2 offset_;
  std::array<double, 4> to_st_;  // row-major 2x2: the uv transform's linear part
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(
      Schema{"texture", "image",
             "An image file (PNG, JPEG, EXR, TIFF, HDR, ...) mapped by the surface's uv, filtered over the pixel "
             "footprint with MIP maps (OpenImageIO's TextureSystem).",
             {
                 {"file", ParamType::Path, Default::required(), "The image; a maketx texture (glint maketx) loads fastest"},
                 {"colorspace", ParamType::String, "auto",
                  "What the pixels are: auto (integer images sRGB, float images linear), sRGB, linear, raw (data, "
                  "as stored) or a colour space of glint's OpenColorIO config"},
                 {"wrap", ParamType::String, "periodic", "Outside [0, 1]: repeat, clamp to the edge, black, or mirror",
                  {}, {"periodic", "clamp", "black", "mirror"}},
                 {"uv_scale", ParamType::Floats, Json::array({1.0, 1.0}), "Repeats of the image per unit of u and v"},
                 {"uv_offset", ParamType::Floats, Json::array({0.0, 0.0}), "Added to uv after scale and rotation"},
                 {"uv_rotate", ParamType::Float, 0.0, "Turn of the image in uv, in degrees (after the scale)"},
                 {"filter", ParamType::Bool, true,
                  "Filter over the ray differentials' footprint; off: the nearest texel of the full image"},
             }},
      [](const Params& p) { return std::make_unique<ImageTexture>(p); });
}
