// POV-Ray's granite in object space: v = sum_{i<6} min(1/2, |1 - 2N(2^i 4P)|) / 2^i, N the [0, 1] noise.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/solid_pattern.h"

namespace glint {
namespace {

class Granite final : public SolidPattern {
 public:
  explicit Granite(const Params& p) : SolidPattern(p), warp_(get_turbulence_warp(p)) {}

 private:
  double value(const Vec3& q) const override {
    const Vec3 w = warp_(q);
    double v = 0, f = 1;
    for (int i = 0; i < 6; ++i, f *= 2) v += std::min(0.5, std::abs(1 - 2 * pov_noise(4 * f * w))) / f;
    return v;
  }

  TurbulenceWarp warp_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(Schema{"texture", "granite", "POV-Ray's granite: six octaves of absolute noise.",
                               solid_pattern_params(turbulence_warp_params(
                                   "How far turbulence moves the point first (POV-Ray's turbulence on granite)"),
                                                    "ramp", 1.0, true)},
                        [](const Params& p) { return std::make_unique<Granite>(p); });
}
