// A directional (distant) light: parallel rays, no falloff; POV-Ray's `parallel` light. Its
// power is that which crosses the disc covering the scene's bounding sphere, perpendicular to the
// light (irradiance pi * colour over pi R^2), and photons leave that disc uniformly (pbrt-v4
// section 12.4); a scene without finite bounds gives no power and no photons.
#include "glint/contract/plugin.h"
#include "glint/kits/shading/area_light.h"
#include "glint/math/sampling.h"
#include "glint/render/scene.h"

namespace glint {
namespace {

class DirectionalLight final : public Light {
 public:
  explicit DirectionalLight(const Params& p)
      : to_light_(-glm::normalize(p.get_vec3("direction"))), color_(p.get_color("color")) {
    if (glm::length(p.get_vec3("direction")) == 0) p.fail("direction", "has zero length");
  }

  LightSample sample(const Vec3& p, const Vec2&) const override {
    LightSample s;
    s.wi = to_light_;
    s.position = p + to_light_;
    s.infinite = true;
    s.irradiance = kPi * color_;
    return s;
  }
  bool is_delta() const override { return true; }
  Vec3 position() const override { return -to_light_; }

  void preprocess(const Scene& scene) override {
    const Bounds3 b = scene.bounds();
    scene_radius_ = 0;
    if (b.empty() || !is_finite(b.lo) || !is_finite(b.hi)) return;
    scene_center_ = 0.5 * (b.lo + b.hi);
    scene_radius_ = 0.5 * glm::length(b.hi - b.lo);
    orthonormal_basis(to_light_, t_, b_);
  }
  bool sample_emission(const Vec2& u_position, const Vec2&, EmissionSample& out) const override {
    if (!(scene_radius_ > 0)) return false;
    const Vec2 d = scene_radius_ * sample_uniform_disk(u_position);
    out.ray.origin = scene_center_ + scene_radius_ * to_light_ + d.x * t_ + d.y * b_;
    out.ray.direction = -to_light_;
    out.power = kPi * color_ * (kPi * scene_radius_ * scene_radius_);
    return !is_black(out.power);
  }
  double power() const override { return light_power_of(kPi * color_) * kPi * scene_radius_ * scene_radius_; }

 private:
  Vec3 to_light_, t_{0.0}, b_{0.0}, scene_center_{0.0};
  Color color_;
  double scene_radius_ = 0;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Light>(
      Schema{"light", "directional", "A distant light shining along a direction.",
             {
                 {"direction", ParamType::Vec3, Default::required(), "Direction the light travels"},
                 {"color", ParamType::Color, 1.0, "Colour: the radiance of a facing white diffuse surface",
                  Range::non_negative()},
             }},
      [](const Params& p) { return std::make_unique<DirectionalLight>(p); });
}
