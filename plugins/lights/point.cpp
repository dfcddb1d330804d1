// A point light. Its colour is what a white Lambertian surface facing it reflects (POV-Ray's
// convention, irradiance pi * colour); falloff "none" is POV-Ray's default, "inverse_square" the
// physical 1/r^2 (then colour * pi is the intensity in W/sr, and 4 pi^2 colour the power; photons
// leave uniformly over the sphere). A light without falloff has no finite power and emits no photons.
// With area_size above [1, 1] it is POV-Ray's area_light: shading from the position, the shadow
// over a grid about it (kits/shading/shadow_grid.h).
#include "glint/contract/plugin.h"
#include "glint/kits/shading/area_light.h"
#include "glint/kits/shading/shadow_grid.h"
#include "glint/math/sampling.h"

namespace glint {
namespace {

class PointLight final : public Light {
 public:
  explicit PointLight(const Params& p)
      : position_(p.get_vec3("position")),
        color_(p.get_color("color")),
        inverse_square_(p.get_string("falloff") == "inverse_square"),
        shadows_(p.get_bool("shadows")),
        grid_(shadow_grid_from(p)) {}

  LightSample sample(const Vec3& p, const Vec2& u) const override {
    LightSample s;
    s.position = grid_ ? shadow_grid_sample(*grid_, position_, p, u) : position_;
    const Vec3 to_light = s.position - p;
    const double d2 = glm::dot(to_light, to_light);
    s.wi = to_light / std::sqrt(d2);
    s.irradiance = kPi * color_ * (inverse_square_ ? 1.0 / d2 : 1.0);
    return s;
  }
  bool is_delta() const override { return true; }
  bool casts_shadows() const override { return shadows_; }
  Vec3 position() const override { return position_; }
  const ShadowGrid* shadow_grid() const override { return grid_ ? &*grid_ : nullptr; }

  bool sample_emission(const Vec2&, const Vec2& u_direction, EmissionSample& out) const override {
    if (!inverse_square_) return false;
    out.ray.origin = position_;
    out.ray.direction = sample_uniform_sphere(u_direction);
    out.power = 4 * kPi * kPi * color_;  // intensity pi * colour over the density 1 / (4 pi)
    return !is_black(out.power);
  }
  double power() const override { return inverse_square_ ? light_power_of(4 * kPi * kPi * color_) : 0.0; }

 private:
  Vec3 position_;
  Color color_;
  bool inverse_square_, shadows_;
  std::optional<ShadowGrid> grid_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Light>(
      Schema{"light", "point", "A point light with POV-Ray (none) or physical (inverse_square) falloff.",
             with({
                 {"position", ParamType::Vec3, Default::required(), "Position"},
                 {"color", ParamType::Color, 1.0, "Colour: the radiance of a facing white diffuse surface",
                  Range::non_negative()},
                 {"falloff", ParamType::String, "none", "Distance falloff", {}, {"none", "inverse_square"}},
                 {"shadows", ParamType::Bool, true, "Cast shadows (false: POV-Ray's shadowless)"},
             }, shadow_grid_params())},
      [](const Params& p) { return std::make_unique<PointLight>(p); });
}
