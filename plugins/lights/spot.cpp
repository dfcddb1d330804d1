// A spot light: a point light whose light is confined to a cone, with POV-Ray 3.7's spotlight
// model (docs/povray_model.md section 2). Full intensity inside inner_angle (POV-Ray's `radius`), none
// outside outer_angle (`falloff`), and between them smoothstep(cos outer, cos inner, cos theta);
// the whole cone is also weighted by cos(theta)^tightness (`tightness`). Colour and distance
// falloff follow the point light: irradiance pi * colour, no 1/r^2 unless "inverse_square".
// With inverse_square the intensity is pi * colour * attenuation, its integral over the cone the
// power, and photons leave uniformly within the outer cone; without, there is no finite power and
// no photons.
// With area_size above [1, 1] it is POV-Ray's area spotlight: the cone and shading from the
// position, the shadow over a grid about it (kits/shading/shadow_grid.h).
#include "glint/contract/plugin.h"
#include "glint/kits/shading/area_light.h"
#include "glint/kits/shading/shadow_grid.h"

namespace glint {
namespace {

class SpotLight final : public Light {
 public:
  explicit SpotLight(const Params& p)
      : position_(p.get_vec3("position")),
        color_(p.get_color("color")),
        cos_inner_(std::cos(radians(p.get_float("inner_angle")))),
        cos_outer_(std::cos(radians(p.get_float("outer_angle")))),
        tightness_(p.get_float("tightness")),
        inverse_square_(p.get_string("falloff") == "inverse_square"),
        shadows_(p.get_bool("shadows")),
        grid_(shadow_grid_from(p)) {
    if (glm::length(p.get_vec3("direction")) == 0) p.fail("direction", "has zero length");
    axis_ = glm::normalize(p.get_vec3("direction"));
    if (p.get_float("inner_angle") > p.get_float("outer_angle"))
      p.fail("inner_angle", "must not be wider than \"outer_angle\"");
    orthonormal_basis(axis_, t_, b_);
    cone_power_ = integrate_attenuation() * kPi;
  }

  // The fraction of the light that leaves along a direction at cos_theta from the axis.
  double attenuation(double cos_theta) const {
    if (cos_theta <= 0 || cos_theta <= cos_outer_) return 0;
    double a = tightness_ > 0 ? std::pow(cos_theta, tightness_) : 1.0;
    if (cos_theta < cos_inner_) {
      const double u = (cos_theta - cos_outer_) / (cos_inner_ - cos_outer_);
      a *= u * u * (3 - 2 * u);
    }
    return a;
  }

  LightSample sample(const Vec3& p, const Vec2& u) const override {
    LightSample s;
    s.position = grid_ ? shadow_grid_sample(*grid_, position_, p, u) : position_;
    const Vec3 to_light = s.position - p;
    const double d2 = glm::dot(to_light, to_light);
    s.wi = to_light / std::sqrt(d2);
    s.irradiance = kPi * color_ * attenuation(glm::dot(axis_, -s.wi)) * (inverse_square_ ? 1.0 / d2 : 1.0);
    return s;
  }
  bool is_delta() const override { return true; }
  bool casts_shadows() const override { return shadows_; }
  Vec3 position() const override { return position_; }
  const ShadowGrid* shadow_grid() const override { return grid_ ? &*grid_ : nullptr; }

  bool sample_emission(const Vec2&, const Vec2& u_direction, EmissionSample& out) const override {
    const double pdf = uniform_cone_pdf(cos_outer_);
    if (!inverse_square_ || pdf == 0) return false;
    const Vec3 local = sample_uniform_cone(u_direction, cos_outer_);
    out.ray.origin = position_;
    out.ray.direction = local.x * t_ + local.y * b_ + local.z * axis_;
    out.power = kPi * color_ * attenuation(local.z) / pdf;
    return !is_black(out.power);
  }
  double power() const override { return inverse_square_ ? light_power_of(cone_power_ * color_) : 0.0; }

 private:
  // The solid-angle integral of attenuation over the outer cone: 2 pi times its integral over
  // cos theta, by Simpson's rule on 2048 intervals. The integrand is smooth inside the cone; at
  // its edge it takes the limit from inside (a hard edge, inner = outer, jumps there).
  double integrate_attenuation() const {
    const int n = 2048;
    const double lo = std::max(cos_outer_, 0.0), h = (1.0 - lo) / n;
    double sum = attenuation(std::nextafter(lo, 1.0)) + attenuation(1.0);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * attenuation(lo + i * h);
    return 2 * kPi * sum * h / 3;
  }

  Vec3 position_, axis_, t_, b_;
  Color color_;
  double cos_inner_, cos_outer_, tightness_, cone_power_ = 0;
  bool inverse_square_, shadows_;
  std::optional<ShadowGrid> grid_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Light>(
      Schema{"light", "spot", "A spot light: a point light within a cone with a smooth edge (POV-Ray's spotlight).",
             with({
                 {"position", ParamType::Vec3, Default::required(), "Position"},
                 {"direction", ParamType::Vec3, Default::required(), "Axis of the cone, the way the light shines"},
                 {"color", ParamType::Color, 1.0, "Colour on the axis: the radiance of a facing white diffuse surface",
                  Range::non_negative()},
                 {"inner_angle", ParamType::Float, 30.0, "Half-angle in degrees of full intensity (POV-Ray radius)",
                  Range::closed(0, 180)},
                 {"outer_angle", ParamType::Float, 45.0,
                  "Half-angle in degrees where the light ends (POV-Ray falloff); beyond 90 the smooth edge only "
                  "widens, as no light leaves behind the spot",
                  Range::closed(0, 180)},
                 {"tightness", ParamType::Float, 0.0, "Exponent on the cosine to the axis (POV-Ray tightness)",
                  Range::non_negative()},
                 {"falloff", ParamType::String, "none", "Distance falloff", {}, {"none", "inverse_square"}},
                 {"shadows", ParamType::Bool, true, "Cast shadows (false: POV-Ray's shadowless)"},
             }, shadow_grid_params())},
      [](const Params& p) { return std::make_unique<SpotLight>(p); });
}
