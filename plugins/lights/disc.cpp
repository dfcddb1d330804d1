// A disc-shaped area light: uniform radiance `color` from the face its normal points to (or both
// with two_sided), its points uniform by area through the concentric map (sampling, emission
// and ray hits: PlanarAreaLight in the core).
//
// Whitted takes one sample at u = (0.5, 0.5), the centre: the disc acts as a point light there of
// intensity L * area * cos(theta), the same total power (pi * L * area per side).
#include "glint/contract/plugin.h"
#include "glint/kits/shading/area_light.h"
#include "glint/math/sampling.h"

namespace glint {
namespace {

Vec3 unit_normal(const Params& p) {
  const Vec3 n = p.get_vec3("normal");
  if (glm::length(n) == 0) p.fail("normal", "has zero length");
  return glm::normalize(n);
}

class DiscLight final : public PlanarAreaLight {
 public:
  explicit DiscLight(const Params& p)
      : PlanarAreaLight(p.get_vec3("center"), unit_normal(p), kPi * sqr(p.get_float("radius")), p.get_color("color"),
                        p.has("power") ? p.get_float("power") : -1, p.get_bool("two_sided")),
        radius_(p.get_float("radius")) {
    orthonormal_basis(normal_, t_, b_);
  }

 private:
  Vec3 point(const Vec2& u) const override {
    const Vec2 d = radius_ * sample_uniform_disk(u);
    return center_ + d.x * t_ + d.y * b_;
  }
  bool contains(const Vec3& q) const override { return glm::dot(q, q) - sqr(glm::dot(q, normal_)) <= radius_ * radius_; }

  double radius_;
  Vec3 t_, b_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Light>(
      Schema{"light", "disc", "A disc-shaped area light emitting uniform radiance.",
             {
                 {"center", ParamType::Vec3, Default::required(), "Centre of the disc"},
                 {"normal", ParamType::Vec3, Default::vec(0, -1, 0), "The direction the light shines"},
                 {"radius", ParamType::Float, Default::required(), "Radius", Range::positive()},
                 {"color", ParamType::Color, 1.0, "Emitted radiance L (linear RGB)", Range::non_negative()},
                 {"power", ParamType::Float, Default::none(),
                  "Total flux in watts: when given, the radiance is color * power / (pi * area * sides), so that "
                  "each channel emits color * power",
                  Range::non_negative()},
                 {"two_sided", ParamType::Bool, false, "Emit from both faces"},
             }},
      [](const Params& p) { return std::make_unique<DiscLight>(p); });
}
