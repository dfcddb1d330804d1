// Fractional Brownian motion in object space: 1/2 + 1/2 sum_i omega^i n(lambda^i P / scale), unwrapped by default.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/solid_pattern.h"

namespace glint {
namespace {

class FbmTexture final : public SolidPattern {
 public:
  explicit FbmTexture(const Params& p) : SolidPattern(p), octaves_(get_octaves(p)) {}

 private:
  double value(const Vec3& q) const override {
    return 0.5 + 0.5 * fbm(q, octaves_);
  }

  Octaves octaves_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(Schema{"texture", "fbm", "Fractional Brownian motion of improved Perlin noise, in object space.",
                               solid_pattern_params({}, "ramp", 0.0, true)},
                        [](const Params& p) { return std::make_unique<FbmTexture>(p); });
}
