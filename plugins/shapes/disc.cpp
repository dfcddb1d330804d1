// A disc (or an annulus, with an inner radius) in the plane through a centre, facing a normal.
#include "glint/contract/plugin.h"

#include <cstdio>

namespace glint {
namespace {

class Disc final : public AnalyticShape {
 public:
  explicit Disc(const Params& p)
      : AnalyticShape(p.get_transform("transform")),
        center_(p.get_vec3("center")),
        normal_(p.get_vec3("normal")),
        radius_(p.get_float("radius")),
        inner_(p.get_float("inner_radius")) {
    if (glm::length(normal_) == 0) p.fail("normal", "has zero length");
    if (inner_ >= radius_) p.fail("inner_radius", "must be smaller than radius");
    normal_ = glm::normalize(normal_);
    orthonormal_basis(normal_, u_, v_);
  }

  Bounds3 object_bounds() const override {
    // The disc's extent along each axis is radius * sqrt(1 - n_axis^2).
    const Vec3 half = radius_ * glm::sqrt(glm::max(Vec3(0.0), Vec3(1.0) - normal_ * normal_));
    return {center_ - half, center_ + half};
  }

  bool intersect_object(const Ray& ray, double tmax, double& t, Vec2& uv) const override {
    const double denom = glm::dot(normal_, ray.direction);
    if (denom == 0) return false;
    t = glm::dot(normal_, center_ - ray.origin) / denom;
    if (!(t > ray.tmin && t < tmax)) return false;
    const Vec3 q = ray.at(t) - center_;
    const double r2 = glm::dot(q, q) - sqr(glm::dot(q, normal_));
    uv = Vec2(0.0);
    return r2 <= radius_ * radius_ && r2 >= inner_ * inner_;
  }

  LocalSurface surface_object(const Ray& ray, double t, const Vec2&) const override {
    LocalSurface s;
    Vec3 q = ray.at(t) - center_;
    q -= glm::dot(q, normal_) * normal_;
    s.p = center_ + q;
    s.p_error = double_gamma(8) * (glm::abs(s.p) + glm::abs(center_));
    s.n = normal_;
    const double r = glm::length(q), phi = std::atan2(glm::dot(q, v_), glm::dot(q, u_));
    s.uv = Vec2((phi < 0 ? phi + 2 * kPi : phi) / (2 * kPi), (radius_ - r) / (radius_ - inner_));
    s.dpdu = u_;
    s.dpdv = v_;
    return s;
  }

  std::string summary() const override {
    char text[64];
    std::snprintf(text, sizeof text, "disc radius %g", radius_);
    return text;
  }

 private:
  Vec3 center_, normal_, u_, v_;
  double radius_, inner_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(Schema{"shape", "disc", "A flat disc, or an annulus with an inner radius.",
                             {
                                 {"center", ParamType::Vec3, Default::vec(0, 0, 0), "Centre"},
                                 {"normal", ParamType::Vec3, Default::vec(0, 1, 0), "Normal"},
                                 {"radius", ParamType::Float, 1.0, "Outer radius", Range::positive()},
                                 {"inner_radius", ParamType::Float, 0.0, "Radius of the hole", Range::non_negative()},
                             }},
                      [](const Params& p) { return std::make_unique<Disc>(p); });
}
