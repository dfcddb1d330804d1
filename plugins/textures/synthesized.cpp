// A texture grown from a small example image by texture optimisation (Kwatra et al. 2005), made
// when the scene loads and kept in glint's synthesis cache, so the next load of the same example
// with the same parameters reads the file back. The result is then an image texture: looked up
// through the core TextureSystem, MIP-mapped and filtered over the ray differentials' footprint,
// in the example's colour space (8-bit examples are sRGB unless the scene says otherwise).
#include "glint/contract/build_context.h"
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/image_mapping.h"
#include "glint/kits/texturing/pattern_params.h"
#include "glint/kits/texturing/synthesis_cache.h"
#include "glint/kits/texturing/texture_system.h"

namespace glint {
namespace {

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

class SynthesizedTexture final : public MappedImageTexture {
 public:
  explicit SynthesizedTexture(const Params& p) : MappedImageTexture(p) {
    const std::filesystem::path example = p.get_path("example");
    const SynthesisOptions options = synthesis_options(p);
    try {
      const CachedSynthesis cached = cached_synthesis(example, options);
      // The cache entry is read by the render too: --resume re-renders when it is remade.
      if (p.context()) p.context()->note_input(cached.file);
      set_file(TextureSystem::shared().open(cached.file, example_colorspace(example, p.get_string("colorspace"))));
    } catch (const std::invalid_argument& e) {
      p.fail("levels", e.what());
    } catch (const std::exception& e) {
      p.fail("example", e.what());
    }
  }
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
             with({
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
                  "or a colour space of the OpenColorIO config in use ($OCIO or glint's own)"},
             }, ImageMapping::params())},
      [](const Params& p) { return std::make_unique<SynthesizedTexture>(p); });
}
