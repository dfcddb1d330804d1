// POV-Ray's wood in object space: rings around the z axis, v = |(x', y')| with
// x' = x + sin(2 pi frac((x + T.x) turbulence.x)), likewise y, T = DTurb(P) the vector turbulence,
// and no displacement without turbulence; through a triangle wave by default.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/solid_pattern.h"

namespace glint {
namespace {

class Wood final : public SolidPattern {
 public:
  explicit Wood(const Params& p)
      : SolidPattern(p),
        octaves_(get_octaves(p)),
        turbulence_(p.get_float("turbulence") * p.get_vec3("turbulence_axes")) {}

 private:
  double value(const Vec3& q) const override {
    double x = q.x, y = q.y;
    if (turbulence_ != Vec3(0)) {
      const Vec3 t = pov_vector_turbulence(q, octaves_);
      auto cycle = [](double u) { return std::sin(2 * kPi * (u - std::floor(u))); };
      x += cycle((q.x + t.x) * turbulence_.x);
      y += cycle((q.y + t.y) * turbulence_.y);
    }
    return std::sqrt(x * x + y * y);
  }

  Octaves octaves_;
  Vec3 turbulence_;  // per axis: wood takes x's and y's
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  const std::vector<ParamSpec> own = {
      {"turbulence", ParamType::Float, 0.0, "How far turbulence displaces the rings (POV-Ray's turbulence)",
       Range::non_negative()},
      {"turbulence_axes", ParamType::Vec3, Default::vec(1, 1, 1),
       "Multiplies turbulence per axis (POV-Ray's turbulence <x, y, z>; wood takes x's and y's)"},
  };
  registry.add<Texture>(Schema{"texture", "wood", "POV-Ray's wood: rings around the z axis bent by turbulence.",
                               solid_pattern_params(own, "triangle", 1.0, true)},
                        [](const Params& p) { return std::make_unique<Wood>(p); });
}
