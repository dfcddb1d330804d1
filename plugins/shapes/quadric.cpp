// A general quadric surface p^T Q p = 0 (p homogeneous, Q a symmetric 4x4 matrix), clipped to an
// axis-aligned box in object space so cylinders, cones, paraboloids and hyperboloids are bounded;
// its solid p^T Q p < 0 inside the box may be a CSG operand.
#include "glint/contract/plugin.h"
#include "glint/kits/geometry/clip_box_face.h"

#include <array>
#include <sstream>

namespace glint {
namespace {

// The eigenvalues of a symmetric 4x4 matrix by cyclic Jacobi rotations (exact enough for their
// signs, which is all the quadric needs).
std::array<double, 4> symmetric_eigenvalues(const double m[4][4]) {
  double a[4][4];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a[r][c] = m[r][c];
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = 0, diag = 0;
    for (int r = 0; r < 4; ++r) {
      diag += a[r][r] * a[r][r];
      for (int c = r + 1; c < 4; ++c) off += a[r][c] * a[r][c];
    }
    if (off <= 1e-30 * diag) break;
    for (int p = 0; p < 4; ++p)
      for (int q = p + 1; q < 4; ++q) {
        if (a[p][q] == 0) continue;
        // The rotation in the (p, q) plane that zeroes a[p][q].
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t = std::copysign(1.0, theta) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double cs = 1 / std::sqrt(t * t + 1), sn = t * cs;
        for (int k = 0; k < 4; ++k) {  // columns p and q
          const double kp = a[k][p], kq = a[k][q];
          a[k][p] = cs * kp - sn * kq;
          a[k][q] = sn * kp + cs * kq;
        }
        for (int k = 0; k < 4; ++k) {  // rows p and q
          const double pk = a[p][k], qk = a[q][k];
          a[p][k] = cs * pk - sn * qk;
          a[q][k] = sn * pk + cs * qk;
        }
      }
  }
  return {a[0][0], a[1][1], a[2][2], a[3][3]};
}

// Where p^T Q p = 0 has no solution but p = 0 in some direction, Q is semidefinite; then its real
// points are Q's null space, which spans no surface: nothing, a point, a line or a plane counted
// twice (along which the gradient vanishes). Returns why, or "" for a true surface.
std::string why_no_surface(const double q[4][4]) {
  const auto lambda = symmetric_eigenvalues(q);
  double largest = 0;
  for (double l : lambda) largest = std::max(largest, std::abs(l));
  int positive = 0, negative = 0;
  for (double l : lambda) {
    positive += l > 1e-12 * largest;
    negative += l < -1e-12 * largest;
  }
  if (positive != 0 && negative != 0) return "";
  if (positive + negative == 4) return "has no real points: p^T Q p keeps one sign everywhere";
  return "has no surface: Q is semidefinite, so its real points are at most a plane counted twice "
         "(where the gradient vanishes), a line or a point";
}

class Quadric final : public AnalyticShape {
 public:
  explicit Quadric(const Params& p) : AnalyticShape(p.get_transform("transform")) {
    if (p.has("Q") == p.has("coefficients"))
      p.fail(p.has("Q") ? "coefficients" : "Q", "give exactly one of \"Q\" (16 numbers) and \"coefficients\" (10)");
    if (p.has("Q")) {
      const auto m = p.get_floats("Q");
      if (m.size() != 16) p.fail("Q", "must hold 16 numbers (a 4x4 matrix, row by row), not " + std::to_string(m.size()));
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) q_[r][c] = m[size_t(r * 4 + c)];
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < r; ++c)
          if (std::abs(q_[r][c] - q_[c][r]) > 1e-12 * (std::abs(q_[r][c]) + std::abs(q_[c][r])))
            p.fail("Q", "must be symmetric (Q[" + std::to_string(r) + "][" + std::to_string(c) + "] differs from Q[" +
                            std::to_string(c) + "][" + std::to_string(r) + "])");
    } else {
      // POV-Ray's order: A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J.
      const auto k = p.get_floats("coefficients");
      if (k.size() != 10) p.fail("coefficients", "must hold 10 numbers A..J, not " + std::to_string(k.size()));
      q_[0][0] = k[0], q_[1][1] = k[1], q_[2][2] = k[2], q_[3][3] = k[9];
      q_[0][1] = q_[1][0] = k[3] / 2;
      q_[0][2] = q_[2][0] = k[4] / 2;
      q_[1][2] = q_[2][1] = k[5] / 2;
      q_[0][3] = q_[3][0] = k[6] / 2;
      q_[1][3] = q_[3][1] = k[7] / 2;
      q_[2][3] = q_[3][2] = k[8] / 2;
    }
    bool all_zero = true;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) all_zero = all_zero && q_[r][c] == 0;
    const char* given = p.has("Q") ? "Q" : "coefficients";
    if (all_zero) p.fail(given, "describes no surface: every term in x, y, z is zero");
    if (const std::string why = why_no_surface(q_); !why.empty()) p.fail(given, why);
    box_.lo = p.get_vec3("bounds_min");
    box_.hi = p.get_vec3("bounds_max");
    if (!(box_.lo.x < box_.hi.x && box_.lo.y < box_.hi.y && box_.lo.z < box_.hi.z))
      p.fail("bounds_max", "must be greater than bounds_min on every axis");
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) abs_q_[r][c] = std::abs(q_[r][c]);
  }

  Bounds3 object_bounds() const override { return box_; }

  bool intersect_object(const Ray& ray, double tmax, double& t, Vec2& uv) const override {
    double roots[2];
    const int n = line_roots(ray, roots);
    for (int i = 0; i < n; ++i) {
      const double r = roots[i];
      if (!(r > ray.tmin && r < tmax)) continue;
      if (!inside_box(ray.at(r))) continue;
      t = r;
      uv = Vec2(0.0);
      return true;
    }
    return false;
  }

  // The solid p^T Q p < 0 inside the box is closed: CSG meets the surface and, where the solid
  // reaches the box, the box's faces (a POV-Ray quadric is a solid, and its far box unseen).
  bool closed() const override { return true; }
  void crossings_object(const Ray& ray, std::vector<Crossing>& out) const override {
    double t0, t1;
    Bounds3 box = box_;
    const Vec3 pad = 1e-9 * (box.hi - box.lo);
    box.lo -= pad;
    box.hi += pad;
    if (!clip_to_box(ray, box, t0, t1)) return;
    auto f = [&](double t) {
      const Vec4 p(ray.at(t), 1.0);
      return dot4(p, mul(p));
    };
    double roots[2];
    const int n = line_roots(ray, roots);
    clipped_solid_crossings(t0, t1, std::vector<double>(roots, roots + n), [&](double t) { return f(t) < 0; }, out);
  }

  LocalSurface surface_object(const Ray& ray, double t, const Vec2& uv) const override {
    if (uv == kClipBoxFace) return clip_box_face(box_, ray, t);
    LocalSurface s;
    s.p = ray.at(t);
    const Vec4 p4(s.p, 1.0), d4(ray.direction, 0.0);
    s.n = Vec3(mul(p4));  // half the gradient of p^T Q p
    if (glm::dot(s.n, s.n) == 0) s.n = -ray.direction;  // the apex of a cone
    // The error of p: rounding in o + t d, plus the root's error, |delta f| / |f'(t)| along d.
    const double f_error = double_gamma(24) * dot4(glm::abs(p4), abs_mul(glm::abs(p4)));
    const double df = std::abs(2 * dot4(d4, mul(p4)));
    const double dt = df > 0 ? f_error / df : 0;
    s.p_error = double_gamma(4) * (glm::abs(ray.origin) + glm::abs(t * ray.direction)) + glm::abs(ray.direction) * dt;
    orthonormal_basis(glm::normalize(s.n), s.dpdu, s.dpdv);
    s.dndu = Vec3(mul(Vec4(s.dpdu, 0.0)));  // n = (Q p)_xyz is linear in p
    s.dndv = Vec3(mul(Vec4(s.dpdv, 0.0)));
    const Vec3 extent = box_.hi - box_.lo;
    s.uv = Vec2((s.p.x - box_.lo.x) / extent.x, (s.p.z - box_.lo.z) / extent.z);
    return s;
  }

  std::string summary() const override {
    std::ostringstream s;
    s << "quadric, clipped to (" << box_.lo.x << ", " << box_.lo.y << ", " << box_.lo.z << ") - (" << box_.hi.x
      << ", " << box_.hi.y << ", " << box_.hi.z << ")";
    return s.str();
  }

 private:
  // Where the ray's whole line meets the surface, ascending: a t^2 + 2 b t + c = 0, each root then
  // polished by one Newton step with f evaluated at the point itself (a t^2 + 2 b t + c loses
  // digits in proportion to the distance from the ray origin, p^T Q p only in proportion to |p|).
  int line_roots(const Ray& ray, double roots[2]) const {
    const Vec4 o(ray.origin, 1.0), d(ray.direction, 0.0);
    const Vec4 qo = mul(o), qd = mul(d);
    const double a = dot4(d, qd), b = dot4(d, qo), c = dot4(o, qo);
    int n = 0;
    const double scale = std::abs(a) + std::abs(b) + std::abs(c);
    if (std::abs(a) <= 1e-14 * scale) {  // the ray runs along an asymptotic direction: linear
      if (b == 0) return 0;
      roots[n++] = -c / (2 * b);
    } else {
      const double disc = b * b - a * c;
      if (disc < 0) return 0;
      const double q = -(b + std::copysign(std::sqrt(disc), b));
      roots[n++] = q / a;
      if (q != 0) roots[n++] = c / q;
      if (n == 2 && roots[0] > roots[1]) std::swap(roots[0], roots[1]);
    }
    for (int i = 0; i < n; ++i) {
      const Vec4 p(ray.at(roots[i]), 1.0);
      const Vec4 qp = mul(p);
      const double df = 2 * dot4(d, qp);
      if (df != 0) roots[i] -= dot4(p, qp) / df;
    }
    if (n == 2 && roots[0] > roots[1]) std::swap(roots[0], roots[1]);
    return n;
  }

  Vec4 mul(const Vec4& v) const { return apply(q_, v); }
  Vec4 abs_mul(const Vec4& v) const { return apply(abs_q_, v); }
  static Vec4 apply(const double m[4][4], const Vec4& v) {
    Vec4 out(0.0);
    for (int r = 0; r < 4; ++r) out[r] = m[r][0] * v.x + m[r][1] * v.y + m[r][2] * v.z + m[r][3] * v.w;
    return out;
  }
  static double dot4(const Vec4& a, const Vec4& b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
  bool inside_box(const Vec3& p) const {
    const Vec3 tol = 1e-9 * (box_.hi - box_.lo);
    return p.x >= box_.lo.x - tol.x && p.x <= box_.hi.x + tol.x && p.y >= box_.lo.y - tol.y &&
           p.y <= box_.hi.y + tol.y && p.z >= box_.lo.z - tol.z && p.z <= box_.hi.z + tol.z;
  }

  double q_[4][4] = {};
  double abs_q_[4][4] = {};
  Bounds3 box_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(
      Schema{"shape", "quadric",
             "A quadric p^T Q p = 0 clipped to a box in object space; solved in double with a Newton step.",
             {
                 {"Q", ParamType::Floats, Default::none(), "Symmetric 4x4 matrix, row by row (16 numbers)"},
                 {"coefficients", ParamType::Floats, Default::none(),
                  "POV-Ray order A..J: A x2 + B y2 + C z2 + D xy + E xz + F yz + G x + H y + I z + J"},
                 {"bounds_min", ParamType::Vec3, Default::vec(-1, -1, -1), "Clip box, lower corner (object space)"},
                 {"bounds_max", ParamType::Vec3, Default::vec(1, 1, 1), "Clip box, upper corner (object space)"},
             }},
      [](const Params& p) { return std::make_unique<Quadric>(p); });
}
