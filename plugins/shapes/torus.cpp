// A torus around the y axis, POV-Ray's: (sqrt(x^2 + z^2) - R)^2 + y^2 = r^2. The ray-torus quartic
// is solved by derivative splitting (glint/math/polynomial.h), starting from where the ray enters the
// bounding box so that its coefficients do not cancel when the ray starts far away.
#include "glint/contract/plugin.h"
#include "glint/math/polynomial.h"

#include <cstdio>

namespace glint {
namespace {

class Torus final : public AnalyticShape {
 public:
  explicit Torus(const Params& p)
      : AnalyticShape(p.get_transform("transform")), major_(p.get_float("major_radius")), minor_(p.get_float("minor_radius")) {}

  Bounds3 object_bounds() const override {
    const double e = major_ + minor_;
    return {Vec3(-e, -minor_, -e), Vec3(e, minor_, e)};
  }

  bool intersect_object(const Ray& ray, double tmax, double& t, Vec2& uv) const override {
    double t0, t1;
    if (!clip_to_bounds(ray, t0, t1)) return false;
    t0 = std::max(t0, ray.tmin);
    t1 = std::min(t1, tmax);
    if (!(t0 < t1)) return false;
    for (double s : polynomial_roots(quartic(ray, t0), 0.0, t1 - t0)) {
      const double candidate = t0 + s;
      if (candidate > ray.tmin && candidate < tmax) {
        t = candidate;
        uv = Vec2(0.0);
        return true;
      }
    }
    return false;
  }

  bool closed() const override { return true; }

  // Every real root inside the bounding box. Whether each one enters or leaves is read from the
  // quartic's sign between roots (negative inside), so a tangent double root, found once or twice,
  // changes nothing and is left out.
  void crossings_object(const Ray& ray, std::vector<Crossing>& out) const override {
    double t0, t1;
    if (!clip_to_bounds(ray, t0, t1)) return;
    const std::vector<double> q = quartic(ray, t0);
    const std::vector<double> roots = polynomial_roots(q, 0.0, t1 - t0);
    bool inside = false;  // the box entry is outside the torus
    for (size_t i = 0; i < roots.size(); ++i) {
      const bool after = i + 1 < roots.size() && polynomial_eval(q, 0.5 * (roots[i] + roots[i + 1])) < 0;
      if (after == inside) continue;
      out.push_back({t0 + roots[i], after, Vec2(0.0), 0});
      inside = after;
    }
  }

  LocalSurface surface_object(const Ray& ray, double t, const Vec2&) const override {
    LocalSurface s;
    s.p = ray.at(t);
    const double R2 = major_ * major_, r2 = minor_ * minor_;
    const double g = glm::dot(s.p, s.p) + R2 - r2;
    s.n = g * s.p - 2 * R2 * Vec3(s.p.x, 0, s.p.z);  // a quarter of the gradient
    if (glm::dot(s.n, s.n) == 0) s.n = -ray.direction;
    // The error of p: rounding in o + t d, plus the root's, |delta f| / |f'(t)| along d.
    const double scale = glm::dot(s.p, s.p) + R2 + r2;
    const double f_error = double_gamma(32) * (scale * scale + 4 * R2 * (s.p.x * s.p.x + s.p.z * s.p.z));
    const double df = std::abs(4 * glm::dot(s.n, ray.direction));
    s.p_error = double_gamma(4) * (glm::abs(ray.origin) + glm::abs(t * ray.direction)) +
                glm::abs(ray.direction) * (df > 0 ? f_error / df : 0.0);
    const double phi = std::atan2(s.p.z, s.p.x), ring = std::sqrt(s.p.x * s.p.x + s.p.z * s.p.z) - major_;
    const double theta = std::atan2(s.p.y, ring);
    s.uv = Vec2((phi < 0 ? phi + 2 * kPi : phi) / (2 * kPi), (theta < 0 ? theta + 2 * kPi : theta) / (2 * kPi));
    s.dpdu = 2 * kPi * Vec3(-s.p.z, 0, s.p.x);
    const Vec3 radial = glm::normalize(Vec3(s.p.x, 0, s.p.z));
    s.dpdv = 2 * kPi * minor_ * (-std::sin(theta) * radial + std::cos(theta) * Vec3(0, 1, 0));
    // n = g p - 2 R^2 (x, 0, z), differentiated along each tangent (dg = 2 p.dp).
    const auto dn = [&](const Vec3& dp) { return 2 * glm::dot(s.p, dp) * s.p + g * dp - 2 * R2 * Vec3(dp.x, 0, dp.z); };
    s.dndu = dn(s.dpdu);
    s.dndv = dn(s.dpdv);
    return s;
  }

  std::string summary() const override {
    char text[80];
    std::snprintf(text, sizeof text, "torus radii %g and %g", major_, minor_);
    return text;
  }

 private:
  // The ray-torus quartic in s = t - t0, re-origined at t0 (the box entry) so that its
  // coefficients do not cancel when the ray starts far away.
  std::vector<double> quartic(const Ray& ray, double t0) const {
    const Vec3 o = ray.at(t0), d = ray.direction;
    const double R2 = major_ * major_, r2 = minor_ * minor_;
    const double a = glm::dot(d, d), b = 2 * glm::dot(o, d), c = glm::dot(o, o) + R2 - r2;
    const double dxz = d.x * d.x + d.z * d.z, oxz = o.x * o.x + o.z * o.z, odxz = o.x * d.x + o.z * d.z;
    return {c * c - 4 * R2 * oxz, 2 * b * c - 8 * R2 * odxz, b * b + 2 * a * c - 4 * R2 * dxz, 2 * a * b, a * a};
  }

  bool clip_to_bounds(const Ray& ray, double& t0, double& t1) const {
    // Padded, so that a root on the box itself lies inside the interval searched.
    Bounds3 b = object_bounds();
    const Vec3 pad = 1e-6 * (b.hi - b.lo);
    b.lo -= pad;
    b.hi += pad;
    return clip_to_box(ray, b, t0, t1);
  }

  double major_, minor_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(Schema{"shape", "torus", "A torus around the y axis (POV-Ray's torus), solved as a quartic.",
                             {
                                 {"major_radius", ParamType::Float, 1.0, "Radius of the ring", Range::positive()},
                                 {"minor_radius", ParamType::Float, 0.25, "Radius of the tube", Range::positive()},
                             }},
                      [](const Params& p) { return std::make_unique<Torus>(p); });
}
