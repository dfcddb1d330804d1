// POV-Ray's marble in object space: v = x + turbulence Turb(P), through a triangle wave by default.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/solid_pattern.h"

namespace glint {
namespace {

class Marble final : public SolidPattern {
 public:
  explicit Marble(const Params& p)
      : SolidPattern(p),
        octaves_(get_octaves(p)),
        turbulence_(p.get_float("turbulence") * p.get_vec3("turbulence_axes").x) {}

 private:
  double value(const Vec3& q) const override {
    return q.x + (turbulence_ > 0 ? turbulence_ * pov_turbulence(q, octaves_) : 0.0);
  }

  Octaves octaves_;
  double turbulence_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  const std::vector<ParamSpec> own = {
      {"turbulence", ParamType::Float, 0.0, "How far turbulence displaces the pattern (POV-Ray's turbulence)",
       Range::non_negative()},
      {"turbulence_axes", ParamType::Vec3, Default::vec(1, 1, 1),
       "Multiplies turbulence per axis (POV-Ray's turbulence <x, y, z>; marble takes only x's)"},
  };
  registry.add<Texture>(Schema{"texture", "marble", "POV-Ray's marble: bands along x bent by turbulence.",
                               solid_pattern_params(own, "triangle", 1.0, true)},
                        [](const Params& p) { return std::make_unique<Marble>(p); });
}
