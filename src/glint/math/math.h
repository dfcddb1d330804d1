// Vector types and small numeric helpers. Shading maths is in double: glint keeps the precision
// POV-Ray users expect far from the origin; only the acceleration layer works in float.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;
using Vec4 = glm::dvec4;
using Mat3 = glm::dmat3;
using Mat4 = glm::dmat4;
using Color = glm::dvec3;  // linear, scene-referred RGB

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

inline double max_component(const Vec3& v) { return std::max({v.x, v.y, v.z}); }
inline double min_component(const Vec3& v) { return std::min({v.x, v.y, v.z}); }
inline double average(const Color& c) { return (c.x + c.y + c.z) / 3.0; }
inline bool is_finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline bool is_black(const Color& c) { return c.x == 0 && c.y == 0 && c.z == 0; }
inline double sqr(double x) { return x * x; }
inline double radians(double degrees) { return degrees * (kPi / 180.0); }

// Bound on the relative rounding error of n operations (pbrt-v4, section 6.8.1), for float
// (what the acceleration layer computes in) and for double (what analytic shapes compute in).
inline constexpr double float_gamma(int n) {
  constexpr double eps = 0.5 * std::numeric_limits<float>::epsilon();
  return n * eps / (1 - n * eps);
}
inline constexpr double double_gamma(int n) {
  constexpr double eps = 0.5 * std::numeric_limits<double>::epsilon();
  return n * eps / (1 - n * eps);
}

// An orthonormal basis around a unit vector (Duff et al. 2017).
inline void orthonormal_basis(const Vec3& n, Vec3& t, Vec3& b) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double c = n.x * n.y * a;
  t = Vec3(1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x);
  b = Vec3(c, sign + n.y * n.y * a, -n.y);
}

// That basis as a frame whose local +z is n: where BSDFs are written.
struct ShadingFrame {
  Vec3 t, b, n;
  explicit ShadingFrame(const Vec3& normal) : n(normal) { orthonormal_basis(n, t, b); }
  Vec3 to_local(const Vec3& v) const { return Vec3(glm::dot(v, t), glm::dot(v, b), glm::dot(v, n)); }
  Vec3 to_world(const Vec3& v) const { return v.x * t + v.y * b + v.z * n; }
};

struct Bounds3 {
  Vec3 lo{kInfinity};
  Vec3 hi{-kInfinity};

  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  void extend(const Vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void extend(const Bounds3& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  Vec3 corner(int i) const {
    return Vec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
  }
};

}  // namespace glint
