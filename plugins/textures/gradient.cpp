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
      : SolidPattern(p), warp_(get_turbulence_warp(p)) {
    const Vec3 d = p.get_vec3("direction");
    if (glm::length(d) == 0) p.fail("direction", "must not be the zero vector");
    direction_ = glm::normalize(d);
  }

 private:
  double value(const Vec3& q) const override {
    return glm::dot(warp_(q), direction_);
  }

  Vec3 direction_;
  TurbulenceWarp warp_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  std::vector<ParamSpec> own = {
      {"direction", ParamType::Vec3, Default::vec(1, 0, 0), "The direction the colours blend along (its length is ignored)"},
  };
  for (const ParamSpec& s : turbulence_warp_params("How far turbulence moves the point first (POV-Ray's turbulence)"))
    own.push_back(s);
  registry.add<Texture>(Schema{"texture", "gradient",
                               "POV-Ray's gradient: the colour map along a direction, repeating every unit.",
                               solid_pattern_params(own, "ramp", 1.0, true)},
                        [](const Params& p) { return std::make_unique<Gradient>(p); });
}
