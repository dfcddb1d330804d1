#include "glint/math/microfacet.h"

namespace glint {

double GgxDistribution::d(const Vec3& m) const {
  if (m.z <= 0) return 0.0;
  const double a2 = alpha_ * alpha_;
  const double k = m.z * m.z * (a2 - 1.0) + 1.0;  // cos^2 (a^2 + tan^2): eq. 33 without the tangent
  return a2 / (kPi * k * k);
}

double GgxDistribution::lambda(const Vec3& w) const {
  const double cos2 = w.z * w.z;
  if (cos2 == 0) return kInfinity;
  const double tan2 = std::max(0.0, 1.0 - cos2) / cos2;
  return 0.5 * (std::sqrt(1.0 + alpha_ * alpha_ * tan2) - 1.0);
}

Vec3 GgxDistribution::sample_visible(const Vec3& w, const Vec2& u) const {
  // Stretch the view direction to the configuration where the surface is a hemisphere of unit
  // roughness, sample the projected hemisphere there, and unstretch (Heitz 2018, section 4).
  const Vec3 wv = w.z < 0 ? -w : w;
  const Vec3 vh = glm::normalize(Vec3(alpha_ * wv.x, alpha_ * wv.y, wv.z));
  const double len2 = vh.x * vh.x + vh.y * vh.y;
  const Vec3 t1 = len2 > 0 ? Vec3(-vh.y, vh.x, 0) / std::sqrt(len2) : Vec3(1, 0, 0);
  const Vec3 t2 = glm::cross(vh, t1);
  const double r = std::sqrt(u.x);
  const double phi = 2 * kPi * u.y;
  const double p1 = r * std::cos(phi);
  double p2 = r * std::sin(phi);
  const double s = 0.5 * (1.0 + vh.z);
  p2 = (1.0 - s) * std::sqrt(std::max(0.0, 1.0 - p1 * p1)) + s * p2;  // the half disc that vh sees
  const Vec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
  return glm::normalize(Vec3(alpha_ * nh.x, alpha_ * nh.y, std::max(1e-12, nh.z)));
}

double GgxDistribution::visible_pdf(const Vec3& w, const Vec3& m) const {
  const Vec3 wv = w.z < 0 ? -w : w;
  if (wv.z == 0) return 0.0;
  return g1(wv) * std::max(0.0, glm::dot(wv, m)) * d(m) / wv.z;
}

}  // namespace glint
