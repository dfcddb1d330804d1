// A texture grown from a small example image by texture optimisation (Kwatra et al. 2005), made
// when the scene loads and kept in glint's synthesis cache, so the next load of the same example
// with the same parameters reads the file back. The result is then an image texture: looked up
// through the core TextureSystem, MIP-mapped and filtered over the ray differentials' footprint,
// in the example's colour space (8-bit examples are sRGB unless the scene says otherwise).
#include "glint/builder.h"
#include "glint/plugin.h"
#include "glint/synthesis_cache.h"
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

SynthesisOptions synthesis_options(const Params& p) {
  SynthesisOptions o;
  const auto size = p.get_ints("size");
  if (size.size() != 2 || size[0] < 1 || size[1] < 1 || size[0] > 8192 || size[1] > 8192)
    p.fail("size", "must be [width, height] with both in [1, 8192]");
  o.width = int(size[0]), o.height = int(size[1]);
  o.seed = uint64_t(p.get_int("seed"));
  o.tileable = p.get_bool("tileable");
  o.levels = p.get_int("levels");
  o.iterations = p.get_int("iterations");
  return o;
}

// The name TextureSystem::open takes for the colour space the example's pixels are in (the cache
// file is float, so "auto" must be decided from the example, not from it).
std::string example_colorspace(const std::filesystem::path& example, const std::string& requested) {
  const std::string space = resolve_texture_colorspace(example, requested);
  if (space.empty()) return "raw";
  if (space == "lin_srgb") return "linear";
  if (space == "srgb_display") return "sRGB";
  return space;
}

class SynthesizedTexture final : public Texture {
 public:
  explicit SynthesizedTexture(const Params& p)
      : wrap_(wrap_mode(p.get_string("wrap"))), filter_(p.get_bool("filter")), offset_(pair(p, "uv_offset")) {
    const Vec2 scale = pair(p, "uv_scale");
    const double a = glm::radians(p.get_float("uv_rotate")), c = std::cos(a), s = std::sin(a);
    to_st_ = {c * scale.x, -s * scale.y, s * scale.x, c * scale.y};  // as the image texture's
    const std::filesystem::path example = p.get_path("example");
    const SynthesisOptions options = synthesis_options(p);
    try {
      const CachedSynthesis cached = cached_synthesis(example, options);
      // The cache entry is read by the render too: --resume re-renders when it is remade.
      if (p.context()) p.context()->note_input(cached.file);
      file_ = &TextureSystem::shared().open(cached.file, example_colorspace(example, p.get_string("colorspace")));
    } catch (const std::invalid_argument& e) {
      p.fail("levels", e.what());
    } catch (const std::exception& e) {
      p.fail("example", e.what());
    }
  }

  Color evaluate(const Hit& hit) const override {
    const auto map = [&](double u, double v) { return Vec2(to_st_[0] * u + to_st_[1] * v, to_st_[2] * u + to_st_[3] * v); };
    const Vec2 uv = map(hit.uv.x, hit.uv.y) + offset_;
    Vec2 dx = map(hit.dudx, hit.dvdx), dy = map(hit.dudy, hit.dvdy);
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return Color(0.0);
    // OpenImageIO reads past a tile for a non-finite footprint: filter nothing then.
    if (!std::isfinite(dx.x + dx.y + dy.x + dy.y)) dx = dy = Vec2(0.0);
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
      Schema{"texture", "synthesized",
             "A texture synthesized from a small example image (Kwatra et al. 2005 texture optimisation) when the "
             "scene loads, cached on disk by its inputs ($GLINT_CACHE_DIR or ~/.cache/glint/synth), then mapped by "
             "uv like an image texture.",
             {
                 {"example", ParamType::Path, Default::required(), "The example image (any format glint reads)"},
                 {"size", ParamType::Ints, Json::array({256, 256}), "Width and height of the synthesized image"},
                 {"seed", ParamType::Int, 0, "Seed of the random start; another seed, another texture",
                  Range::non_negative()},
                 {"tileable", ParamType::Bool, true, "Make the result wrap seamlessly (it repeats under uv_scale)"},
                 {"levels", ParamType::Int, 3, "Resolution levels of the synthesis (coarse to fine)",
                  Range::closed(1, 8)},
                 {"iterations", ParamType::Int, 4, "Search-and-blend iterations per level and neighbourhood size",
                  Range::closed(1, 50)},
                 {"colorspace", ParamType::String, "auto",
                  "What the example's pixels are: auto (integer images sRGB, float images linear), sRGB, linear, raw "
                  "or a colour space of glint's OpenColorIO config"},
                 {"wrap", ParamType::String, "periodic", "Outside [0, 1]: repeat, clamp to the edge, black, or mirror",
                  {}, {"periodic", "clamp", "black", "mirror"}},
                 {"uv_scale", ParamType::Floats, Json::array({1.0, 1.0}), "Repeats of the texture per unit of u and v"},
                 {"uv_offset", ParamType::Floats, Json::array({0.0, 0.0}), "Added to uv after scale and rotation"},
                 {"uv_rotate", ParamType::Float, 0.0, "Turn of the texture in uv, in degrees (after the scale)"},
                 {"filter", ParamType::Bool, true,
                  "Filter over the ray differentials' footprint; off: the nearest texel of the full image"},
             }},
      [](const Params& p) { return std::make_unique<SynthesizedTexture>(p); });
}
