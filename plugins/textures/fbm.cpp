// Fractional Brownian motion in object space: 1/2 + 1/2 sum_i omega^i n(lambda^i P / scale), unwrapped by default.
#include "glint/pattern_params.h"
#include "glint/plugin.h"

namespace glint {
namespace {

class FbmTexture final : public Texture {
 public:
  explicit FbmTexture(const Params& p)
      : scale_(p.get_float("scale")), colours_(get_color_pipeline(p)), octaves_(get_octaves(p)) {}

  Color evaluate(const Hit& hit) const override { return colours_(value(hit.p_object / scale_)); }

 private:
  double value(const Vec3& q) const {
    return 0.5 + 0.5 * fbm(q, octaves_);
  }

  double scale_;
  ColorPipeline colours_;
  Octaves octaves_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  std::vector<ParamSpec> own = {
      {"scale", ParamType::Float, 1.0, "Size of the pattern in object units", Range::positive()},
  };
  own = with(std::move(own), color_pipeline_params("ramp", 0.0));
  own = with(std::move(own), octave_params());
  registry.add<Texture>(Schema{"texture", "fbm", "Fractional Brownian motion of improved Perlin noise, in object space.", std::move(own)},
                        [](const Params& p) { return std::make_unique<FbmTexture>(p); });
}
