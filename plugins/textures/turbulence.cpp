// Perlin's turbulence (1985) in object space: sum_i omega^i |n(lambda^i P / scale)|, unwrapped by default.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/solid_pattern.h"

namespace glint {
namespace {

class TurbulenceTexture final : public SolidPattern {
 public:
  explicit TurbulenceTexture(const Params& p) : SolidPattern(p), octaves_(get_octaves(p)) {}

 private:
  double value(const Vec3& q) const override {
    return perlin_turbulence(q, octaves_);
  }

  Octaves octaves_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(Schema{"texture", "turbulence", "Perlin's turbulence (sum of absolute noise octaves), in object space.",
                               solid_pattern_params({}, "ramp", 0.0, true)},
                        [](const Params& p) { return std::make_unique<TurbulenceTexture>(p); });
}
