// POV-Ray's spiral1 in object space: arms winding about the z axis like a screw, one turn a unit
// along z and a unit outwards. Its documentation gives no formula; POV-Ray's renders under a ramp
// wave are v = r + z + N (theta / 2 pi + 1/4) for N arms, r and theta polar about z with theta
// from +x towards +y (docs/povray_model.md, section 5), through a triangle wave by default.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/solid_pattern.h"

namespace glint {
namespace {

class Spiral final : public SolidPattern {
 public:
  explicit Spiral(const Params& p) : SolidPattern(p), arms_(p.get_float("arms")), warp_(get_turbulence_warp(p)) {}

 private:
  double value(const Vec3& point) const override {
    const Vec3 q = warp_(point);
    const double r = std::sqrt(q.x * q.x + q.y * q.y);
    return r + q.z + arms_ * (std::atan2(q.y, q.x) / (2 * kPi) + 0.25);
  }

  double arms_;
  TurbulenceWarp warp_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  std::vector<ParamSpec> own = {{"arms", ParamType::Float, 1.0, "How many arms wind about the z axis"}};
  for (const ParamSpec& s : turbulence_warp_params("How far turbulence moves the point first (POV-Ray's turbulence)"))
    own.push_back(s);
  registry.add<Texture>(Schema{"texture", "spiral1", "POV-Ray's spiral1: arms winding about the z axis like a screw.",
                               solid_pattern_params(own, "triangle", 1.0, true)},
                        [](const Params& p) { return std::make_unique<Spiral>(p); });
}
