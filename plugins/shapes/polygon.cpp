// A planar polygon, convex or not, with optional holes: a ray-plane hit, then an even-odd
// crossing test of the outline and every hole, projected onto the plane's dominant axes.
#include "glint/contract/plugin.h"

#include <cstdio>

namespace glint {
namespace {

class Polygon final : public AnalyticShape {
 public:
  explicit Polygon(const Params& p) : AnalyticShape(p.get_transform("transform")) {
    loops_.push_back(read_loop(p, "points"));
    if (p.has("holes")) {
      const auto flat = p.get_floats("holes");
      const auto counts = p.has("hole_sizes") ? p.get_ints("hole_sizes") : std::vector<int64_t>{int64_t(flat.size() / 3)};
      size_t at = 0;
      for (int64_t n : counts) {
        if (n < 3 || at + size_t(n) * 3 > flat.size())
          p.fail("hole_sizes", "each hole needs at least 3 points, and the sizes must add up to the points in \"holes\"");
        loops_.emplace_back();
        for (int64_t i = 0; i < n; ++i, at += 3) loops_.back().emplace_back(flat[at], flat[at + 1], flat[at + 2]);
      }
      if (at != flat.size()) p.fail("hole_sizes", "the sizes must add up to the points in \"holes\"");
    }
    // Newell's method: a normal robust to concave outlines and collinear points.
    Vec3 n(0.0);
    const auto& outline = loops_[0];
    for (size_t i = 0; i < outline.size(); ++i) {
      const Vec3 &a = outline[i], &b = outline[(i + 1) % outline.size()];
      n += Vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    if (glm::length(n) == 0) p.fail("points", "the outline has no area");
    normal_ = glm::normalize(n);
    offset_ = glm::dot(normal_, outline[0]);
    double size = 0;
    for (const auto& loop : loops_)
      for (const Vec3& v : loop) {
        bounds_.extend(v);
        size = std::max(size, glm::length(v - outline[0]));
      }
    for (const auto& loop : loops_)
      for (const Vec3& v : loop)
        if (std::abs(glm::dot(normal_, v) - offset_) > 1e-9 * std::max(1.0, size))
          p.fail(&loop == &loops_[0] ? "points" : "holes", "the points are not in one plane");
    // Project onto the two axes the plane is least steep against.
    const Vec3 a = glm::abs(normal_);
    drop_ = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
  }

  Bounds3 object_bounds() const override { return bounds_; }

  bool intersect_object(const Ray& ray, double tmax, double& t, Vec2& uv) const override {
    const double denom = glm::dot(normal_, ray.direction);
    if (denom == 0) return false;
    t = (offset_ - glm::dot(normal_, ray.origin)) / denom;
    if (!(t > ray.tmin && t < tmax)) return false;
    const Vec2 q = project(ray.at(t));
    bool inside = false;
    for (const auto& loop : loops_)
      for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
        const Vec2 a = project(loop[i]), b = project(loop[j]);
        if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
      }
    uv = Vec2(0.0);
    return inside;
  }

  LocalSurface surface_object(const Ray& ray, double t, const Vec2&) const override {
    LocalSurface s;
    s.p = ray.at(t);
    s.p -= (glm::dot(normal_, s.p) - offset_) * normal_;
    s.p_error = double_gamma(8) * (glm::abs(s.p) + Vec3(std::abs(offset_)));
    s.n = normal_;
    orthonormal_basis(normal_, s.dpdu, s.dpdv);
    s.uv = project(s.p);
    return s;
  }

  std::string summary() const override {
    char text[64];
    std::snprintf(text, sizeof text, "polygon, %zu points, %zu holes", loops_[0].size(), loops_.size() - 1);
    return text;
  }

 private:
  static std::vector<Vec3> read_loop(const Params& p, const char* key) {
    const auto flat = p.get_floats(key);
    if (flat.size() % 3 || flat.size() < 9) p.fail(key, "needs at least 3 points, x y z each");
    std::vector<Vec3> loop;
    for (size_t i = 0; i < flat.size(); i += 3) loop.emplace_back(flat[i], flat[i + 1], flat[i + 2]);
    return loop;
  }
  Vec2 project(const Vec3& v) const { return drop_ == 0 ? Vec2(v.y, v.z) : drop_ == 1 ? Vec2(v.z, v.x) : Vec2(v.x, v.y); }

  std::vector<std::vector<Vec3>> loops_;  // the outline, then the holes
  Vec3 normal_{0.0};
  double offset_ = 0;
  int drop_ = 2;
  Bounds3 bounds_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(
      Schema{"shape", "polygon", "A planar polygon, convex or not, with optional holes (even-odd rule).",
             {
                 {"points", ParamType::Floats, Default::required(), "The outline, x y z per point, in one plane"},
                 {"holes", ParamType::Floats, Default::none(), "Points of the holes, one after another"},
                 {"hole_sizes", ParamType::Ints, Default::none(), "How many points each hole has (default: one hole)",
                  Range::at_least(3)},
             }},
      [](const Params& p) { return std::make_unique<Polygon>(p); });
}
