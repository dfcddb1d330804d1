// Perlin's improved noise (2002) in object space, as POV-Ray's [0, 1] noise: (n(P / scale) + 1) / 2.
#include "glint/pattern_params.h"
#include "glint/plugin.h"

namespace glint {
namespace {

class NoiseTexture final : public Texture {
 public:
  explicit NoiseTexture(const Params& p)
      : scale_(p.get_float("scale")), colours_(get_color_pipeline(p)) {}

  Color evaluate(const Hit& hit) const override { return colours_(value(hit.p_object / scale_)); }

 private:
  double value(const Vec3& q) const {
    return pov_noise(q);
  }

  double scale_;
  ColorPipeline colours_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  std::vector<ParamSpec> own = {
      {"scale", ParamType::Float, 1.0, "Size of the pattern in object units", Range::positive()},
  };
  own = with(std::move(own), color_pipeline_params("ramp", 1.0));
  registry.add<Texture>(Schema{"texture", "noise", "Improved Perlin noise in object space, mapped to [0, 1] (POV-Ray's bozo).", std::move(own)},
                        [](const Params& p) { return std::make_unique<NoiseTexture>(p); });
}
