// A rectangular area light (any parallelogram: the edges need not be perpendicular). It emits
// the uniform radiance `color` from the side its normal cross(edge_u, edge_v) points to, or from
// both sides with two_sided. Sampled by area and converted to solid angle (pbrt-v4 section 12.2);
// the light blocks nothing and its back is invisible.
//
// Whitted takes one sample at u = (0.5, 0.5), the centre: the rect acts as a point light there of
// intensity L * area * cos(theta) (the same total power, pi * L * area per side), which is exact
// far from the light and overestimates near it.
#include "glint/area_light.h"
#include "glint/plugin.h"

namespace glint {
namespace {

class RectLight final : public Light {
 public:
  explicit RectLight(const Params& p) : two_sided_(p.get_bool("two_sided")) {
    const Transform xf = p.get_transform("transform");
    center_ = xf.point(p.get_vec3("center"));
    edge_u_ = xf.vector(p.get_vec3("edge_u"));
    edge_v_ = xf.vector(p.get_vec3("edge_v"));
    const Vec3 n = glm::cross(edge_u_, edge_v_);
    area_ = glm::length(n);
    if (!(area_ > 0) || !std::isfinite(area_)) p.fail("edge_v", "makes a rect of zero area with \"edge_u\"");
    normal_ = n / area_;
    // The dual basis: (q . dual_u, q . dual_v) are q's coordinates along the edges.
    dual_u_ = glm::cross(edge_v_, normal_) / area_;
    dual_v_ = glm::cross(normal_, edge_u_) / area_;
    radiance_ = p.get_color("color");
    if (p.has("power")) radiance_ *= p.get_float("power") / (kPi * area_ * sides());
  }

  LightSample sample(const Vec3& p, const Vec2& u) const override {
    LightSample s;
    s.pdf = 0;  // until a point of the light is found that sends light to p
    s.position = center_ + (u.x - 0.5) * edge_u_ + (u.y - 0.5) * edge_v_;
    const Vec3 d = s.position - p;
    const double d2 = glm::dot(d, d);
    if (d2 == 0) return s;
    s.wi = d / std::sqrt(d2);
    const double cos_light = -glm::dot(s.wi, normal_);
    if (!emits_towards(cos_light)) return s;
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
    if (std::abs(glm::dot(q, dual_u_)) > 0.5 || std::abs(glm::dot(q, dual_v_)) > 0.5) return false;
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
    const Vec3 p = center_ + (u_position.x - 0.5) * edge_u_ + (u_position.y - 0.5) * edge_v_;
    out = cosine_emission(p, n, radiance_, 1.0 / (area_ * sides()), ud);
    return !is_black(out.power);
  }

  double power() const override { return light_power_of(radiance_) * kPi * area_ * sides(); }
  bool is_delta() const override { return false; }
  Vec3 position() const override { return center_; }

 private:
  double sides() const { return two_sided_ ? 2.0 : 1.0; }
  bool emits_towards(double cos_light) const { return cos_light > 0 || (two_sided_ && cos_light < 0); }

  Vec3 center_, edge_u_, edge_v_, normal_, dual_u_, dual_v_;
  double area_ = 0;
  Color radiance_;
  bool two_sided_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Light>(
      Schema{"light", "rect", "A rectangular (parallelogram) area light emitting uniform radiance.",
             {
                 {"center", ParamType::Vec3, Default::required(), "Centre of the rect"},
                 {"edge_u", ParamType::Vec3, Default::vec(1, 0, 0), "First edge vector (full length)"},
                 {"edge_v", ParamType::Vec3, Default::vec(0, 0, 1),
                  "Second edge vector; the light shines along cross(edge_u, edge_v) (down, by default)"},
                 {"transform", ParamType::Transform, Json::array(), "Applied to the centre and the edges"},
                 {"color", ParamType::Color, 1.0, "Emitted radiance L (linear RGB)", Range::non_negative()},
                 {"power", ParamType::Float, Default::none(),
                  "Total flux in watts: when given, the radiance is color * power / (pi * area * sides), so that "
                  "each channel emits color * power",
                  Range::non_negative()},
                 {"two_sided", ParamType::Bool, false, "Emit from both faces"},
             }},
      [](const Params& p) { return std::make_unique<RectLight>(p); });
}
