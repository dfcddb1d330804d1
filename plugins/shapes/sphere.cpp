// A sphere, intersected analytically in double precision.
#include "glint/contract/plugin.h"

#include <cstdio>

namespace glint {
namespace {

class Sphere final : public AnalyticShape {
 public:
  explicit Sphere(const Params& p)
      : AnalyticShape(p.get_transform("transform")), center_(p.get_vec3("center")), radius_(p.get_float("radius")) {}

  Bounds3 object_bounds() const override { return {center_ - Vec3(radius_), center_ + Vec3(radius_)}; }

  bool intersect_object(const Ray& ray, double tmax, double& t, Vec2& uv) const override {
    double t0, t1;
    if (!roots(ray, t0, t1)) return false;
    if (t0 > ray.tmin && t0 < tmax) t = t0;
    else if (t1 > ray.tmin && t1 < tmax) t = t1;
    else return false;
    uv = Vec2(0.0);
    return true;
  }

  bool closed() const override { return true; }

  void crossings_object(const Ray& ray, std::vector<Crossing>& out) const override {
    double t0, t1;
    if (!roots(ray, t0, t1)) return;
    out.push_back({t0, true, Vec2(0.0), 0});
    out.push_back({t1, false, Vec2(0.0), 0});
  }

  LocalSurface surface_object(const Ray& ray, double t, const Vec2&) const override {
    LocalSurface s;
    Vec3 q = ray.at(t) - center_;
    q *= radius_ / glm::length(q);  // back onto the surface
    s.p = center_ + q;
    s.p_error = double_gamma(8) * (glm::abs(s.p) + glm::abs(center_) + Vec3(radius_));
    s.n = q / radius_;
    double phi = std::atan2(q.z, q.x);
    if (phi < 0) phi += 2 * kPi;
    const double cos_theta = std::clamp(q.y / radius_, -1.0, 1.0);
    const double theta = std::acos(cos_theta), sin_theta = std::sin(theta);
    s.uv = Vec2(phi / (2 * kPi), theta / kPi);
    s.dpdu = Vec3(-2 * kPi * q.z, 0, 2 * kPi * q.x);
    s.dpdv = kPi * radius_ * Vec3(cos_theta * std::cos(phi), -sin_theta, cos_theta * std::sin(phi));
    s.dndu = s.dpdu / radius_;
    s.dndv = s.dpdv / radius_;
    return s;
  }

  std::string summary() const override {
    char text[64];
    std::snprintf(text, sizeof text, "sphere radius %g", radius_);
    return text;
  }

 private:
  // Both roots of the ray's line, t0 <= t1; false if it misses.
  bool roots(const Ray& ray, double& t0, double& t1) const {
    const Vec3 oc = ray.origin - center_;
    const double a = glm::dot(ray.direction, ray.direction);
    const double b = glm::dot(oc, ray.direction);  // half of the usual b
    const double c = glm::dot(oc, oc) - radius_ * radius_;
    // b^2 - ac computed as a(r^2 - |oc - (b/a) d|^2), which keeps its precision when the ray
    // passes far from the centre relative to the radius (pbrt-v4, section 6.8.4).
    const Vec3 f = oc - (b / a) * ray.direction;
    const double disc = a * (radius_ * radius_ - glm::dot(f, f));
    if (!(disc >= 0)) return false;
    const double q = -(b + std::copysign(std::sqrt(disc), b));
    t0 = q / a;
    t1 = q != 0 ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    return true;
  }

  Vec3 center_;
  double radius_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(Schema{"shape", "sphere", "A sphere, intersected analytically in double precision.",
                             {
                                 {"center", ParamType::Vec3, Default::vec(0, 0, 0), "Centre in object space"},
                                 {"radius", ParamType::Float, 1.0, "Radius", Range::positive()},
                             }},
                      [](const Params& p) { return std::make_unique<Sphere>(p); });
}
