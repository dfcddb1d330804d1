// A disc-shaped area light: uniform radiance `color` from the face its normal points to (or both
// with two_sided). Sampled uniformly by area through the concentric map and converted to solid
// angle; the light blocks nothing and its back is invisible.
//
// Whitted takes one sample at u = (0.5, 0.5), the centre: the disc acts as a point light there of
// intensity L * area * cos(theta), the same total power (pi * L * area per side).
#include "glint/area_light.h"
#include "glint/plugin.h"
#include "glint/sampling.h"

namespace glint {
namespace {

class DiscLight final : public Light {
 public:
  explicit DiscLight(const Params& p)
      : center_(p.get_vec3("center")), radius_(p.get_float("radius")), two_sided_(p.get_bool("two_sided")) {
    const Vec3 n = p.get_vec3("normal");
    if (glm::length(n) == 0) p.fail("normal", "has zero length");
    normal_ = glm::normalize(n);
    orthonormal_basis(normal_, t_, b_);
    area_ = kPi * radius_ * radius_;
    radiance_ = p.get_color("color");
    if (p.has("power")) radiance_ *= p.get_float("power") / (kPi * area_ * sides());
  }

  LightSample sample(const Vec3& p, const Vec2& u) const override {
    LightSample s;
    s.pdf = 0;  // until a point of the light is found that sends light to p
    const Vec2 d = radius_ * sample_uniform_disk(u);
    s.position = center_ + d.x * t_ + d.y * b_;
    const Vec3 to = s.position - p;
    const double d2 = glm::dot(to, to);
    if (d2 == 0) return s;
    s.wi = to / std::sqrt(d2);
    const double cos_light = -glm::dot(s.wi, normal_);
    if (!(cos_light > 0 || (two_sided_ && cos_light < 0))) return s;
    s.pdf = area_to_solid_angle_pdf(1.0 / area_, d2, cos_light);
    if (!(s.pdf > 0) || !std::isfinite(s.pdf)) {
      s.pdf = 0;
      return s;
    }
    s.radiance = radiance_;
    s.irradiance = radiance_ / s.pdf;
    return s;
  }

  double pdf(const Vec3& p, const Vec3& wi) const override {
    double t;
    Color radiance;
    Ray ray;
    ray.origin = p;
    ray.direction = wi;
    if (!intersect(ray, kInfinity, t, radiance)) return 0.0;
    const double len = glm::length(wi);
    return area_to_solid_angle_pdf(1.0 / area_, sqr(t * len), glm::dot(wi, normal_) / len);
  }

  bool intersect(const Ray& ray, double tmax, double& t, Color& radiance) const override {
    const double denom = glm::dot(normal_, ray.direction);
    if (denom == 0 || (!two_sided_ && denom > 0)) return false;
    const double th = glm::dot(normal_, center_ - ray.origin) / denom;
    if (!(th > ray.tmin && th < tmax)) return false;
    const Vec3 q = ray.at(th) - center_;
    if (glm::dot(q, q) - sqr(glm::dot(q, normal_)) > radius_ * radius_) return false;
    t = th;
    radiance = radiance_;
    return true;
  }

  bool sample_emission(const Vec2& u_position, const Vec2& u_direction, EmissionSample& out) const override {
    Vec2 ud = u_direction;
    Vec3 n = normal_;
    if (two_sided_) {  // pick a side with the first coordinate and reuse what is left of it
      if (ud.x < 0.5) {
        ud.x *= 2;
      } else {
        ud.x = 2 * ud.x - 1;
        n = -n;
      }
    }
    const Vec2 d = radius_ * sample_uniform_disk(u_position);
    out = cosine_emission(center_ + d.x * t_ + d.y * b_, n, radiance_, 1.0 / (area_ * sides()), ud);
    return !is_black(out.power);
  }

  double power() const override { return light_power_of(radiance_) * kPi * area_ * sides(); }
  bool is_delta() const override { return false; }
  Vec3 position() const override { return center_; }

 private:
  double sides() const { return two_sided_ ? 2.0 : 1.0; }

  Vec3 center_, normal_, t_, b_;
  double radius_, area_ = 0;
  Color radiance_;
  bool two_sided_;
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
