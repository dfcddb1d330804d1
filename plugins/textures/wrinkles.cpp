// POV-Ray's wrinkles in object space, which its documentation describes only as 1/f noise like
// granite with sharper features: v = 1/2 + k sum_{i<10} (N(2^i P) - 1/2) / 2^i, N the [0, 1]
// noise. With no formula to follow, the pattern is defined by POV-Ray's renders: k = 0.83 brings
// the spread to theirs, since glint's noise spreads more than POV-Ray's (docs/povray_model.md,
// section 5). glint's noise is its own, so no pattern of it can match point by point.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/solid_pattern.h"

namespace glint {
namespace {

class Wrinkles final : public SolidPattern {
 public:
  explicit Wrinkles(const Params& p) : SolidPattern(p), warp_(get_turbulence_warp(p)) {}

 private:
  double value(const Vec3& q) const override {
    const Vec3 w = warp_(q);
    double sum = 0, f = 1;
    for (int i = 0; i < 10; ++i, f *= 2) sum += (pov_noise(f * w) - 0.5) / f;
    return 0.5 + 0.83 * sum;
  }

  TurbulenceWarp warp_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(Schema{"texture", "wrinkles", "POV-Ray's wrinkles: ten octaves of noise, each half the last.",
                               solid_pattern_params(turbulence_warp_params(
                                   "How far turbulence moves the point first (POV-Ray's turbulence on wrinkles)"),
                                                    "ramp", 1.0, true)},
                        [](const Params& p) { return std::make_unique<Wrinkles>(p); });
}
