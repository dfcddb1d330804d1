// Perlin's improved noise (2002) in object space, as POV-Ray's [0, 1] noise: (n(P / scale) + 1) / 2.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/solid_pattern.h"

namespace glint {
namespace {

class NoiseTexture final : public SolidPattern {
 public:
  explicit NoiseTexture(const Params& p) : SolidPattern(p), warp_(get_turbulence_warp(p)) {}

 private:
  double value(const Vec3& q) const override {
    return pov_noise(warp_(q));
  }

  TurbulenceWarp warp_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(Schema{"texture", "noise", "Improved Perlin noise in object space, mapped to [0, 1] (POV-Ray's bozo).",
                               solid_pattern_params(turbulence_warp_params(
                                   "How far turbulence moves the point first (POV-Ray's turbulence on bozo)"),
                                                    "ramp", 1.0, true)},
                        [](const Params& p) { return std::make_unique<NoiseTexture>(p); });
}
