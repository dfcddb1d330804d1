// An infinite plane n . p = d, one- or two-sided. One-sided planes are invisible from behind.
// As a CSG operand it is POV-Ray's half-space n . p <= d: the side the normal points to is outside.
#include "glint/contract/plugin.h"

namespace glint {
namespace {

// Beyond this, an "infinite" plane ends: the acceleration structure needs finite bounds, and
// POV-Ray also stops rays at 1e7.
constexpr double kExtent = 1e7;

class Plane final : public AnalyticShape {
 public:
  explicit Plane(const Params& p)
      : AnalyticShape(p.get_transform("transform")), normal_(p.get_vec3("normal")), two_sided_(p.get_bool("two_sided")) {
    if (glm::length(normal_) == 0) p.fail("normal", "has zero length");
    normal_ = glm::normalize(normal_);
    offset_ = p.get_float("offset");
  }

  Bounds3 object_bounds() const override {
    Bounds3 b{Vec3(-kExtent), Vec3(kExtent)};
    // Flat along an axis-aligned normal: a thin box keeps the BVH useful for the rest.
    for (int a = 0; a < 3; ++a)
      if (std::abs(normal_[a]) == 1) b.lo[a] = b.hi[a] = offset_ * normal_[a];
    return b;
  }

  bool intersect_object(const Ray& ray, double tmax, double& t, Vec2& uv) const override {
    const double denom = glm::dot(normal_, ray.direction);
    if (denom == 0 || (!two_sided_ && denom > 0)) return false;
    t = (offset_ - glm::dot(normal_, ray.origin)) / denom;
    uv = Vec2(0.0);
    return t > ray.tmin && t < tmax && max_component(glm::abs(ray.at(t))) <= kExtent;
  }

  bool closed() const override { return true; }

  // One crossing where the line meets the plane. A line parallel to it lies wholly inside or
  // outside; inside, it lists an entering crossing at -infinity so that the state before the
  // first crossing is still "the opposite of the first crossing".
  void crossings_object(const Ray& ray, std::vector<Crossing>& out) const override {
    const double denom = glm::dot(normal_, ray.direction);
    const double height = glm::dot(normal_, ray.origin) - offset_;
    if (denom == 0) {
      if (height < 0) out.push_back({-kInfinity, true, Vec2(0.0), 0});
      return;
    }
    out.push_back({-height / denom, denom < 0, Vec2(0.0), 0});
  }

  LocalSurface surface_object(const Ray& ray, double t, const Vec2&) const override {
    LocalSurface s;
    s.p = ray.at(t);
    s.p -= (glm::dot(normal_, s.p) - offset_) * normal_;  // back onto the plane
    s.p_error = double_gamma(8) * (glm::abs(s.p) + Vec3(std::abs(offset_)));
    s.n = normal_;
    orthonormal_basis(normal_, s.dpdu, s.dpdv);
    s.uv = Vec2(glm::dot(s.p, s.dpdu), glm::dot(s.p, s.dpdv));
    return s;
  }

  std::string summary() const override { return two_sided_ ? "plane" : "plane (one-sided)"; }

 private:
  Vec3 normal_;
  double offset_ = 0;
  bool two_sided_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(Schema{"shape", "plane", "An infinite plane normal . p = offset (POV-Ray's plane).",
                             {
                                 {"normal", ParamType::Vec3, Default::vec(0, 1, 0), "Normal; the outside it faces"},
                                 {"offset", ParamType::Float, 0.0, "Distance from the origin along the normal"},
                                 {"two_sided", ParamType::Bool, true, "Visible from behind too (ignored in a CSG, where the plane bounds a half-space)"},
                             }},
                      [](const Params& p) { return std::make_unique<Plane>(p); });
}
