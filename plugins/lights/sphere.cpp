// A spherical area light: uniform radiance `color` leaving its surface outwards. Seen from
// outside it is sampled uniformly in the cone of directions it subtends (pbrt-v4 section 6.2.4),
// so a sample's weight L / pdf is exactly L times that solid angle; points inside receive nothing
// (the inner side does not emit). The light blocks nothing.
//
// Whitted takes one sample at u = (0.5, 0.5), the direction to the centre, and gets the
// irradiance L * 2 pi (1 - cos theta_max) * cos: the analytic pi L sin^2(theta_max) * cos of a
// sphere above the horizon times 2 / (1 + cos theta_max), exact far away and at most twice it near.
#include "glint/contract/plugin.h"
#include "glint/kits/shading/area_light.h"
#include "glint/math/sampling.h"

namespace glint {
namespace {

class SphereLight final : public Light {
 public:
  explicit SphereLight(const Params& p) : center_(p.get_vec3("center")), radius_(p.get_float("radius")) {
    area_ = 4 * kPi * radius_ * radius_;
    radiance_ = p.get_color("color");
    if (p.has("power")) radiance_ *= p.get_float("power") / (kPi * area_);
  }

  LightSample sample(const Vec3& p, const Vec2& u) const override {
    LightSample s;
    s.pdf = 0;  // until a point of the light is found that sends light to p
    const Vec3 to_center = center_ - p;
    const double d2 = glm::dot(to_center, to_center);
    if (d2 <= radius_ * radius_) return s;
    const double d = std::sqrt(d2);
    const Vec3 axis = to_center / d;
    const double cos_max = std::sqrt(std::max(0.0, 1.0 - radius_ * radius_ / d2));
    Vec3 t, b;
    orthonormal_basis(axis, t, b);
    const Vec3 local = sample_uniform_cone(u, cos_max);
    s.wi = glm::normalize(local.x * t + local.y * b + local.z * axis);
    // The nearer crossing of the sphere along wi (the tangent point at the cone's edge).
    const double cos_theta = local.z;
    const double sin2 = std::max(0.0, 1.0 - cos_theta * cos_theta);
    const double distance = d * cos_theta - std::sqrt(std::max(0.0, radius_ * radius_ - d2 * sin2));
    s.position = p + distance * s.wi;
    s.pdf = uniform_cone_pdf(cos_max);
    if (!(s.pdf > 0) || !std::isfinite(s.pdf)) {
      s.pdf = 0;
      return s;
    }
    s.radiance = radiance_;
    s.irradiance = radiance_ / s.pdf;
    return s;
  }

  double pdf(const Vec3& p, const Vec3& wi) const override {
    const Vec3 to_center = center_ - p;
    const double d2 = glm::dot(to_center, to_center);
    if (d2 <= radius_ * radius_) return 0.0;
    const double cos_max = std::sqrt(std::max(0.0, 1.0 - radius_ * radius_ / d2));
    const double cos_theta = glm::dot(to_center, wi) / (std::sqrt(d2) * glm::length(wi));
    return cos_theta >= cos_max ? uniform_cone_pdf(cos_max) : 0.0;
  }

  bool intersect(const Ray& ray, double tmax, double& t, Color& radiance) const override {
    const Vec3 oc = ray.origin - center_;
    const double c = glm::dot(oc, oc) - radius_ * radius_;
    if (c <= 0) return false;  // inside: the inner side does not emit
    const double a = glm::dot(ray.direction, ray.direction);
    const double b = glm::dot(oc, ray.direction);
    if (b >= 0) return false;  // moving away from the centre
    // The discriminant from the closest approach, which keeps its precision for small spheres
    // far away (pbrt-v4 section 6.8.1).
    const Vec3 f = oc - (b / a) * ray.direction;
    const double disc = radius_ * radius_ - glm::dot(f, f);
    if (disc < 0) return false;
    const double q = -b + std::sqrt(a * disc);  // -(b + sign(b) sqrt(...)) with b < 0
    const double t0 = c / q;                    // the nearer root
    if (!(t0 > ray.tmin && t0 < tmax)) return false;
    t = t0;
    radiance = radiance_;
    return true;
  }

  bool sample_emission(const Vec2& u_position, const Vec2& u_direction, EmissionSample& out) const override {
    const Vec3 n = sample_uniform_sphere(u_position);
    out = cosine_emission(center_ + radius_ * n, n, radiance_, 1.0 / area_, u_direction);
    return !is_black(out.power);
  }

  double power() const override { return light_power_of(radiance_) * kPi * area_; }
  bool is_delta() const override { return false; }
  Vec3 position() const override { return center_; }

 private:
  Vec3 center_;
  double radius_, area_ = 0;
  Color radiance_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Light>(
      Schema{"light", "sphere", "A spherical area light emitting uniform radiance outwards.",
             {
                 {"center", ParamType::Vec3, Default::required(), "Centre of the sphere"},
                 {"radius", ParamType::Float, Default::required(), "Radius", Range::positive()},
                 {"color", ParamType::Color, 1.0, "Emitted radiance L (linear RGB)", Range::non_negative()},
                 {"power", ParamType::Float, Default::none(),
                  "Total flux in watts: when given, the radiance is color * power / (4 pi^2 radius^2), so that "
                  "each channel emits color * power",
                  Range::non_negative()},
             }},
      [](const Params& p) { return std::make_unique<SphereLight>(p); });
}
