// POV-Ray's gradient in object space: v = q . d / |d| along the direction d, through a ramp wave
// by default, so the colour map repeats every unit; turbulence moves the point first,
// q + turbulence DTurb(q) (per axis with turbulence_axes), as POV-Ray's turbulence does for any
// pattern.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/solid_pattern.h"

namespace glint {
namespace {

class Gradient final : public SolidPattern {
 public:
  explicit Gradient(const Params& p)
      : SolidPattern(p),
        octaves_(get_octaves(p)),
        turbulence_(p.get_float("turbulence") * p.get_vec3("turbulence_axes")) {
    const Vec3 d = p.get_vec3("direction");
    if (glm::length(d) == 0) p.fail("direction", "must not be the zero vector");
    direction_ = glm::normalize(d);
  }

 private:
  double value(const Vec3& q) const override {
    const Vec3 moved = turbulence_ != Vec3(0) ? q + turbulence_ * pov_vector_turbulence(q, octaves_) : q;
    return glm::dot(moved, direction_);
  }

  Vec3 direction_;
  Octaves octaves_;
  Vec3 turbulence_;  // per axis
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  const std::vector<ParamSpec> own = {
      {"direction", ParamType::Vec3, Default::vec(1, 0, 0), "The direction the colours blend along (its length is ignored)"},
      {"turbulence", ParamType::Float, 0.0, "How far turbulence moves the point first (POV-Ray's turbulence)",
       Range::non_negative()},
      {"turbulence_axes", ParamType::Vec3, Default::vec(1, 1, 1),
       "Multiplies turbulence per axis (POV-Ray's turbulence <x, y, z>)"},
  };
  registry.add<Texture>(Schema{"texture", "gradient",
                               "POV-Ray's gradient: the colour map along a direction, repeating every unit.",
                               solid_pattern_params(own, "ramp", 1.0, true)},
                        [](const Params& p) { return std::make_unique<Gradient>(p); });
}
