// An algebraic surface F(x, y, z) = 0 of any degree up to 8 (POV-Ray's poly, cubic and quartic),
// clipped to a box in object space; inside is F < 0. Along a ray F is a polynomial in t, found
// by expanding each term; its roots are found by derivative splitting (glint/math/polynomial.h)
// from the box entry or the ray origin, whichever comes later, so that the coefficients do not
// cancel when the ray starts far away.
#include "glint/contract/plugin.h"
#include "glint/kits/geometry/clip_box_face.h"
#include "glint/math/polynomial.h"

#include <algorithm>
#include <sstream>

namespace glint {
namespace {

constexpr int kMaxDegree = 8;

struct Term {
  int i, j, k;  // the powers of x, y and z
  double c;
};

// The terms in POV-Ray's order: x's power from the degree down, then y's, then z's (docs/
// povray_import.md): x^4, x^3 y, x^3 z, x^3, x^2 y^2, ..., z, 1 for a quartic.
std::vector<Term> terms_in_pov_order(int degree, const std::vector<double>& c) {
  std::vector<Term> terms;
  size_t n = 0;
  for (int i = degree; i >= 0; --i)
    for (int j = degree - i; j >= 0; --j)
      for (int k = degree - i - j; k >= 0; --k, ++n)
        if (c[n] != 0) terms.push_back({i, j, k, c[n]});
  return terms;
}

size_t term_count(int degree) { return size_t((degree + 1) * (degree + 2) * (degree + 3) / 6); }

// a * b for polynomials in t (coefficient of t^i at i).
std::vector<double> multiply(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> r(a.size() + b.size() - 1, 0.0);
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}

double ipow(double x, int n) {
  double r = 1;
  for (int i = 0; i < n; ++i) r *= x;
  return r;
}

class Polynomial final : public AnalyticShape {
 public:
  explicit Polynomial(const Params& p) : AnalyticShape(p.get_transform("transform")) {
    degree_ = p.get_int("degree");
    const std::vector<double> c = p.get_floats("coefficients");
    if (c.size() != term_count(degree_))
      p.fail("coefficients", "must hold " + std::to_string(term_count(degree_)) + " numbers for degree " +
                                 std::to_string(degree_) + ", not " + std::to_string(c.size()));
    for (double v : c)
      if (!std::isfinite(v)) p.fail("coefficients", "must be finite numbers");
    terms_ = terms_in_pov_order(degree_, c);
    bool surface = false;
    for (const Term& t : terms_) surface = surface || t.i + t.j + t.k > 0;
    if (!surface) p.fail("coefficients", "describe no surface: every term in x, y, z is zero");
    box_.lo = p.get_vec3("bounds_min");
    box_.hi = p.get_vec3("bounds_max");
    if (!(box_.lo.x < box_.hi.x && box_.lo.y < box_.hi.y && box_.lo.z < box_.hi.z))
      p.fail("bounds_max", "must be greater than bounds_min on every axis");
  }

  Bounds3 object_bounds() const override { return box_; }

  bool intersect_object(const Ray& ray, double tmax, double& t, Vec2& uv) const override {
    double t0, t1;
    if (!clip_to_box(ray, padded_box(), t0, t1)) return false;
    const double from = std::max(t0, ray.tmin), to = std::min(t1, tmax);
    if (!(from < to)) return false;
    for (double s : polynomial_roots(along(ray, from), 0.0, to - from)) {
      const double candidate = polish(ray, from + s);
      if (candidate > ray.tmin && candidate < tmax) {
        t = candidate;
        uv = Vec2(0.0);
        return true;
      }
    }
    return false;
  }

  // The solid F < 0 inside the box is closed: CSG meets its surface and, where the solid reaches
  // the box, the box's faces. Every crossing of the whole line, its side read from F's sign
  // between roots.
  bool closed() const override { return true; }
  void crossings_object(const Ray& ray, std::vector<Crossing>& out) const override {
    double t0, t1;
    if (!clip_to_box(ray, padded_box(), t0, t1)) return;
    const double origin = std::clamp(0.0, t0, t1);
    const std::vector<double> f = along(ray, origin);
    std::vector<double> roots = polynomial_roots(f, t0 - origin, t1 - origin);
    for (double& r : roots) r = polish(ray, origin + r);
    std::sort(roots.begin(), roots.end());
    clipped_solid_crossings(t0, t1, roots, [&](double t) { return polynomial_eval(f, t - origin) < 0; }, out);
  }

  LocalSurface surface_object(const Ray& ray, double t, const Vec2& uv) const override {
    LocalSurface s;
    s.p = ray.at(t);
    if (uv == kClipBoxFace) return clip_box_face(box_, ray, t);
    double f, f_scale;
    Vec3 grad;
    Mat3 hessian;
    evaluate(s.p, f, f_scale, grad, hessian);
    s.n = glm::dot(grad, grad) > 0 ? grad : -ray.direction;  // a singular point: face the ray
    // The error of p: rounding in o + t d, plus the root's, |delta F| / |F'(t)| along d.
    const double df = std::abs(glm::dot(grad, ray.direction));
    const double f_error = double_gamma(4 * degree_ + 8) * f_scale;
    s.p_error = double_gamma(4) * (glm::abs(ray.origin) + glm::abs(t * ray.direction)) +
                glm::abs(ray.direction) * (df > 0 ? f_error / df : 0.0);
    orthonormal_basis(glm::normalize(s.n), s.dpdu, s.dpdv);
    s.dndu = hessian * s.dpdu;
    s.dndv = hessian * s.dpdv;
    return s;
  }

  std::string summary() const override {
    std::ostringstream s;
    s << "polynomial surface of degree " << degree_ << " (" << terms_.size() << " terms), clipped to (" << box_.lo.x
      << ", " << box_.lo.y << ", " << box_.lo.z << ") - (" << box_.hi.x << ", " << box_.hi.y << ", " << box_.hi.z << ")";
    return s.str();
  }

 private:
  // F along the ray, in s = t - from.
  std::vector<double> along(const Ray& ray, double from) const {
    const Vec3 o = ray.at(from), d = ray.direction;
    // powers[a][n]: (o_a + s d_a)^n as a polynomial in s.
    std::vector<double> powers[3][kMaxDegree + 1];
    for (int a = 0; a < 3; ++a) {
      powers[a][0] = {1.0};
      for (int n = 1; n <= degree_; ++n) powers[a][n] = multiply(powers[a][n - 1], {o[a], d[a]});
    }
    std::vector<double> f(size_t(degree_ + 1), 0.0);
    for (const Term& term : terms_) {
      const std::vector<double> m = multiply(multiply(powers[0][term.i], powers[1][term.j]), powers[2][term.k]);
      for (size_t n = 0; n < m.size(); ++n) f[n] += term.c * m[n];
    }
    // Trailing zeros (the ray runs along an asymptotic direction) lower the degree.
    while (f.size() > 1 && f.back() == 0) f.pop_back();
    return f;
  }

  // One Newton step on F evaluated at the point itself, which loses digits only in proportion to
  // |p|, not to the distance the ray has come.
  double polish(const Ray& ray, double t) const {
    double f, scale;
    Vec3 grad;
    Mat3 hessian;
    evaluate(ray.at(t), f, scale, grad, hessian);
    const double df = glm::dot(grad, ray.direction);
    if (df == 0) return t;
    const double step = f / df;
    return std::abs(step) < 1e-3 * (std::abs(t) + 1) ? t - step : t;
  }

  // F at p, the sum of its terms' magnitudes (for the rounding bound), its gradient and Hessian.
  void evaluate(const Vec3& p, double& f, double& scale, Vec3& grad, Mat3& hessian) const {
    f = scale = 0;
    grad = Vec3(0.0);
    hessian = Mat3(0.0);
    for (const Term& t : terms_) {
      const int n[3] = {t.i, t.j, t.k};
      double pw[3], d1[3], d2[3];  // x^n, n x^(n-1), n (n-1) x^(n-2) per axis
      for (int a = 0; a < 3; ++a) {
        pw[a] = ipow(p[a], n[a]);
        d1[a] = n[a] >= 1 ? n[a] * ipow(p[a], n[a] - 1) : 0.0;
        d2[a] = n[a] >= 2 ? n[a] * (n[a] - 1) * ipow(p[a], n[a] - 2) : 0.0;
      }
      f += t.c * pw[0] * pw[1] * pw[2];
      scale += std::abs(t.c) * std::abs(pw[0] * pw[1] * pw[2]);
      grad += t.c * Vec3(d1[0] * pw[1] * pw[2], pw[0] * d1[1] * pw[2], pw[0] * pw[1] * d1[2]);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          double h = t.c;
          for (int c = 0; c < 3; ++c) h *= (c == a && c == b) ? d2[c] : (c == a || c == b) ? d1[c] : pw[c];
          hessian[b][a] += h;  // glm: column b, row a
        }
    }
  }

  Bounds3 padded_box() const {
    Bounds3 b = box_;
    const Vec3 pad = 1e-9 * (b.hi - b.lo);
    b.lo -= pad;
    b.hi += pad;
    return b;
  }

  int degree_ = 4;
  std::vector<Term> terms_;
  Bounds3 box_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(
      Schema{"shape", "polynomial",
             "An algebraic surface F(x, y, z) = 0 of degree 1 to 8 (POV-Ray's poly, cubic, quartic), clipped to a box.",
             {
                 {"degree", ParamType::Int, 4, "The polynomial's degree", Range::closed(1, kMaxDegree)},
                 {"coefficients", ParamType::Floats, Default::none(),
                  "POV-Ray's order: x's power from the degree down, then y's, then z's (x^4, x^3 y, x^3 z, x^3, "
                  "x^2 y^2, ... z, 1 for degree 4); (d+1)(d+2)(d+3)/6 numbers"},
                 {"bounds_min", ParamType::Vec3, Default::vec(-1, -1, -1), "Clip box, lower corner (object space)"},
                 {"bounds_max", ParamType::Vec3, Default::vec(1, 1, 1), "Clip box, upper corner (object space)"},
             }},
      [](const Params& p) { return std::make_unique<Polynomial>(p); });
}
