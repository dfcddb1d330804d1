// Reflection, refraction and the Fresnel equations, shared by every specular material.
#pragma once

#include "glint/math/math.h"

#include <optional>

namespace glint {

// Mirror direction of d (pointing at the surface) about the unit normal n.
inline Vec3 reflect(const Vec3& d, const Vec3& n) { return d - 2.0 * glm::dot(d, n) * n; }

// Refraction of unit d through the unit normal n facing the incoming ray (dot(d, n) <= 0),
// with eta = n_incident / n_transmitted (Heckbert's form, as POV-Ray writes it). Empty on total
// internal reflection.
inline std::optional<Vec3> refract(const Vec3& d, const Vec3& n, double eta) {
  const double c = -glm::dot(d, n);
  const double k = 1.0 + eta * eta * (c * c - 1.0);
  if (k < 0) return std::nullopt;
  return eta * d + (eta * c - std::sqrt(k)) * n;
}

// Unpolarised Fresnel reflectance of a dielectric boundary, for |cos| of the incident angle and
// the relative index n = n_transmitted / n_incident (Cook and Torrance 1982; POV-Ray's form).
// 1 under total internal reflection.
inline double fresnel_dielectric(double cos_i, double n) {
  const double c = std::clamp(std::abs(cos_i), 0.0, 1.0);
  const double g2 = n * n + c * c - 1.0;
  if (g2 <= 0) return 1.0;
  const double g = std::sqrt(g2);
  const double a = (g - c) / (g + c);
  const double b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
  return std::clamp(0.5 * a * a * (1.0 + b * b), 0.0, 1.0);
}

}  // namespace glint
