// POV-Ray's granite in object space: v = sum_{i<6} min(1/2, |1 - 2N(2^i 4P)|) / 2^i, N the [0, 1] noise.
#include "glint/pattern_params.h"
#include "glint/plugin.h"

namespace glint {
namespace {

class Granite final : public Texture {
 public:
  explicit Granite(const Params& p)
      : scale_(p.get_float("scale")), colours_(get_color_pipeline(p)) {}

  Color evaluate(const Hit& hit) const override { return colours_(value(hit.p_object / scale_)); }

 private:
  double value(const Vec3& q) const {
    double v = 0, f = 1;
    for (int i = 0; i < 6; ++i, f *= 2) v += std::min(0.5, std::abs(1 - 2 * pov_noise(4 * f * q))) / f;
    return v;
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
  registry.add<Texture>(Schema{"texture", "granite", "POV-Ray's granite: six octaves of absolute noise.", std::move(own)},
                        [](const Params& p) { return std::make_unique<Granite>(p); });
}
