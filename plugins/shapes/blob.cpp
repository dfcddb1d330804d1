// A blob (POV-Ray's): the surface where a sum of component fields equals a threshold, inside
// where it is greater. A component of radius R and strength s adds s (1 - (d / R)^2)^2 where its
// distance d < R: to a sphere component's centre, or to a cylinder component's axis segment
// (hemispherical caps). Each component may carry its own transform (an ellipsoidal field).
// Along a ray, d^2 is a quadratic in t on each piece of a component's support (a cylinder has
// three: the two caps and the side), so the field is a quartic there: the ray's support pieces
// split it into spans where the sum is one quartic, solved exactly (glint/math/polynomial.h).
#include "glint/contract/plugin.h"
#include "glint/math/polynomial.h"

#include <algorithm>
#include <sstream>

namespace glint {
namespace {

struct Component {
  Vec3 a{0.0}, b{0.0};  // a sphere's centre (b unused), or a cylinder's ends, in its own frame
  double radius = 1, strength = 1;
  bool cylinder = false;
  Transform frame;  // the component's frame -> the blob's
};

// One piece of a component's support along a ray, in s = t - base: where the field is
// strength * (1 - q(s) / R^2)^2 with q the quadratic squared distance.
struct Piece {
  double lo, hi;
  double q[3];  // q(s) = q[0] + q[1] s + q[2] s^2
  const Component* c;
};

// |p + s v|^2 as a quadratic in s.
void squared_length(const Vec3& p, const Vec3& v, double q[3]) {
  q[0] = glm::dot(p, p);
  q[1] = 2 * glm::dot(p, v);
  q[2] = glm::dot(v, v);
}

// The s where q(s) < r2 (q convex, so one interval), within [lo, hi].
bool below(const double q[3], double r2, double lo, double hi, double& from, double& to) {
  if (q[2] <= 0) {  // a ray that does not move in the component's frame: q constant
    if (!(q[0] < r2)) return false;
    from = lo, to = hi;
    return lo < hi;
  }
  const double disc = q[1] * q[1] - 4 * q[2] * (q[0] - r2);
  if (disc <= 0) return false;
  const double root = std::sqrt(disc);
  // The stable pair of roots.
  const double k = -0.5 * (q[1] + (q[1] >= 0 ? root : -root));
  double s0 = k / q[2], s1 = k != 0 ? (q[0] - r2) / k : s0;
  if (s0 > s1) std::swap(s0, s1);
  from = std::max(s0, lo);
  to = std::min(s1, hi);
  return from < to;
}

class Blob final : public AnalyticShape {
 public:
  explicit Blob(const Params& p) : AnalyticShape(p.get_transform("transform")), threshold_(p.get_float("threshold")) {
    const std::vector<double> spheres = p.has("spheres") ? p.get_floats("spheres") : std::vector<double>{};
    const std::vector<double> cylinders = p.has("cylinders") ? p.get_floats("cylinders") : std::vector<double>{};
    if (spheres.size() % 5) p.fail("spheres", "holds 5 numbers per sphere (centre, radius, strength)");
    if (cylinders.size() % 8) p.fail("cylinders", "holds 8 numbers per cylinder (two ends, radius, strength)");
    for (size_t i = 0; i < spheres.size(); i += 5)
      components_.push_back({Vec3(spheres[i], spheres[i + 1], spheres[i + 2]), Vec3(0.0), spheres[i + 3], spheres[i + 4], false, {}});
    for (size_t i = 0; i < cylinders.size(); i += 8) {
      Component c{Vec3(cylinders[i], cylinders[i + 1], cylinders[i + 2]),
                  Vec3(cylinders[i + 3], cylinders[i + 4], cylinders[i + 5]), cylinders[i + 6], cylinders[i + 7], true, {}};
      if (c.a == c.b) p.fail("cylinders", "a cylinder's two ends must differ");
      components_.push_back(c);
    }
    if (components_.empty()) p.fail("spheres", "a blob needs at least one sphere or cylinder");
    if (p.has("frames")) {
      const std::vector<Transform> frames = p.get_transforms("frames");
      if (frames.size() != components_.size())
        p.fail("frames", "needs one transform per component (" + std::to_string(components_.size()) + "), not " +
                             std::to_string(frames.size()));
      for (size_t i = 0; i < frames.size(); ++i) components_[i].frame = frames[i];
    }
    for (const Component& c : components_) {
      if (!(c.radius > 0)) p.fail(c.cylinder ? "cylinders" : "spheres", "radii must be above 0");
      for (const Vec3& end : {c.a, c.cylinder ? c.b : c.a})
        for (int k = 0; k < 8; ++k)
          bounds_.extend(c.frame.point(end + c.radius * Vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1)));
    }
  }

  Bounds3 object_bounds() const override { return bounds_; }

  bool intersect_object(const Ray& ray, double tmax, double& t, Vec2& uv) const override {
    double t0, t1;
    if (!clip_to_box(ray, bounds_, t0, t1)) return false;
    const double from = std::max(t0, ray.tmin), to = std::min(t1, tmax);
    if (!(from < to)) return false;
    std::vector<double> roots;
    solve(ray, from, from, to, roots, true);
    if (roots.empty()) return false;
    t = roots.front();
    uv = Vec2(0.0);
    return true;
  }

  bool closed() const override { return true; }
  void crossings_object(const Ray& ray, std::vector<Crossing>& out) const override {
    double t0, t1;
    if (!clip_to_box(ray, bounds_, t0, t1)) return;
    const double base = std::clamp(0.0, t0, t1);
    std::vector<double> roots;
    solve(ray, base, t0, t1, roots, false);
    for (const double r : roots) {
      // Entering where the field rises through the threshold.
      const Vec3 g = gradient(ray.at(r));
      out.push_back({r, glm::dot(g, ray.direction) > 0, Vec2(0.0), 0});
    }
  }

  LocalSurface surface_object(const Ray& ray, double t, const Vec2&) const override {
    LocalSurface s;
    s.p = ray.at(t);
    const Vec3 g = gradient(s.p);
    s.n = glm::dot(g, g) > 0 ? -g : -ray.direction;  // the field falls outwards
    s.p_error = 1e-9 * (glm::abs(ray.origin) + glm::abs(s.p) + Vec3(1.0));
    orthonormal_basis(glm::normalize(s.n), s.dpdu, s.dpdv);
    return s;
  }

  std::string summary() const override {
    std::ostringstream s;
    s << "blob of " << components_.size() << " components, threshold " << threshold_;
    return s.str();
  }

 private:
  // Every piece of every component's support along the ray within [lo, hi], in s = t - base.
  std::vector<Piece> pieces(const Ray& ray, double base, double lo, double hi) const {
    std::vector<Piece> out;
    const Vec3 origin = ray.at(base);
    for (const Component& c : components_) {
      const Vec3 o = c.frame.inverse_point(origin), d = c.frame.inverse_vector(ray.direction);
      const double r2 = c.radius * c.radius;
      auto add = [&](const Vec3& p, const Vec3& v, double from, double to) {
        Piece piece{0, 0, {0, 0, 0}, &c};
        squared_length(p, v, piece.q);
        if (below(piece.q, r2, from, to, piece.lo, piece.hi)) out.push_back(piece);
      };
      if (!c.cylinder) {
        add(o - c.a, d, lo - base, hi - base);
        continue;
      }
      // Along the axis w the point's place h(s) = h0 + h1 s: below 0 the cap at a, above 1 the
      // cap at b, between them the distance to the line.
      const Vec3 w = c.b - c.a;
      const double ww = glm::dot(w, w), h0 = glm::dot(o - c.a, w) / ww, h1 = glm::dot(d, w) / ww;
      double cut0 = -kInfinity, cut1 = kInfinity;  // s where h = 0 and h = 1, in order
      if (h1 != 0) {
        cut0 = -h0 / h1;
        cut1 = (1 - h0) / h1;
      }
      const double s_lo = lo - base, s_hi = hi - base;
      auto span = [&](double a, double b, auto&& piece) {
        a = std::max(a, s_lo), b = std::min(b, s_hi);
        if (a < b) piece(a, b);
      };
      const Vec3 po = o - c.a - h0 * w, pv = d - h1 * w;  // the offset from the axis line
      if (h1 == 0) {
        if (h0 < 0) add(o - c.a, d, s_lo, s_hi);
        else if (h0 > 1) add(o - c.b, d, s_lo, s_hi);
        else add(po, pv, s_lo, s_hi);
        continue;
      }
      const double first = std::min(cut0, cut1), second = std::max(cut0, cut1);
      const Vec3& start_cap = h1 > 0 ? c.a : c.b;  // the cap before the first cut
      const Vec3& end_cap = h1 > 0 ? c.b : c.a;
      span(-kInfinity, first, [&](double a, double b) { add(o - start_cap, d, a, b); });
      span(first, second, [&](double a, double b) { add(po, pv, a, b); });
      span(second, kInfinity, [&](double a, double b) { add(o - end_cap, d, a, b); });
    }
    return out;
  }

  // The roots of field = threshold along the ray in [lo, hi], ascending (only the first when
  // `first`): the pieces' ends split the line into spans where the field is one quartic.
  void solve(const Ray& ray, double base, double lo, double hi, std::vector<double>& roots, bool first) const {
    const std::vector<Piece> all = pieces(ray, base, lo, hi);
    if (all.empty()) return;
    std::vector<double> cuts;
    for (const Piece& p : all) cuts.push_back(p.lo), cuts.push_back(p.hi);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    for (size_t i = 0; i + 1 < cuts.size(); ++i) {
      const double a = cuts[i], b = cuts[i + 1], mid = 0.5 * (a + b);
      // The sum of s (1 - q / R^2)^2 over the pieces covering the span, less the threshold.
      std::vector<double> f = {-threshold_, 0, 0, 0, 0};
      bool any = false;
      for (const Piece& p : all) {
        if (!(p.lo <= mid && mid <= p.hi)) continue;
        any = true;
        const double k = 1 / (p.c->radius * p.c->radius);
        const double u[3] = {1 - k * p.q[0], -k * p.q[1], -k * p.q[2]};  // 1 - q / R^2
        const double s = p.c->strength;
        f[0] += s * u[0] * u[0];
        f[1] += s * 2 * u[0] * u[1];
        f[2] += s * (u[1] * u[1] + 2 * u[0] * u[2]);
        f[3] += s * 2 * u[1] * u[2];
        f[4] += s * u[2] * u[2];
      }
      if (!any) continue;
      for (const double r : polynomial_roots(f, a, b)) {
        const double t = base + r;
        if (!roots.empty() && std::abs(t - roots.back()) <= 1e-12 * (std::abs(t) + 1)) continue;  // on a cut
        roots.push_back(t);
        if (first) return;
      }
    }
  }

  // The gradient of the field at p (blob frame).
  Vec3 gradient(const Vec3& p) const {
    Vec3 g(0.0);
    for (const Component& c : components_) {
      const Vec3 q = c.frame.inverse_point(p);
      Vec3 offset = q - c.a;
      if (c.cylinder) {
        const Vec3 w = c.b - c.a;
        const double h = std::clamp(glm::dot(q - c.a, w) / glm::dot(w, w), 0.0, 1.0);
        offset = q - (c.a + h * w);
      }
      const double k = 1 / (c.radius * c.radius), u = 1 - k * glm::dot(offset, offset);
      if (u <= 0) continue;
      // d/dq of s u^2 = s 2u (-2k offset); back to the blob's frame by the inverse transpose.
      const Vec3 local = c.strength * 2 * u * (-2 * k) * offset;
      g += c.frame.normal(local);
    }
    return g;
  }

  double threshold_;
  std::vector<Component> components_;
  Bounds3 bounds_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(
      Schema{"shape", "blob",
             "The surface where a sum of sphere and cylinder fields equals a threshold (POV-Ray's blob).",
             {
                 {"threshold", ParamType::Float, 1.0, "The field's value on the surface; inside, it is greater",
                  Range::positive()},
                 {"spheres", ParamType::Floats, Default::none(),
                  "Sphere components, 5 numbers each: centre x y z, radius, strength (negative repels)"},
                 {"cylinders", ParamType::Floats, Default::none(),
                  "Cylinder components with hemispherical caps, 8 numbers each: one end, the other, radius, strength"},
                 {"frames", ParamType::Transforms, Default::none(),
                  "One transform per component (spheres first, then cylinders), placing its field in the blob"},
             }},
      [](const Params& p) { return std::make_unique<Blob>(p); });
}
