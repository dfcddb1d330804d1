#include "glint/math/transform.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace glint {

Transform::Transform(const Mat4& m) : m_(m) {
  for (int c = 0; c < 4; ++c)
    if (!is_finite(Vec3(m[c])) || !std::isfinite(m[c][3]))
      throw std::invalid_argument("transform matrix has a NaN or infinite entry");
  const Mat3 linear(m);
  const double det = glm::determinant(linear);
  // Singular, or nearly: the smallest stretch the matrix gives, estimated as |det| over the two
  // longest columns (exact for orthogonal ones), is a vanishing share of the largest. So a
  // pattern stretched 1e5 along one axis and 0.01 along the others is fine; a flattened one is not.
  double len[3] = {glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2])};
  std::sort(len, len + 3);
  if (!(len[0] > 0) || !(std::abs(det) / (len[1] * len[2]) > 1e-12 * len[2])) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "transform matrix is singular (determinant %g)", det);
    throw std::invalid_argument(buf);
  }
  inv_ = glm::inverse(m);
  normal_matrix_ = glm::inverseTranspose(linear);
  identity_ = (m == Mat4(1.0));
}

Transform Transform::translate(const Vec3& t) { return Transform(glm::translate(Mat4(1.0), t)); }
Transform Transform::scale(const Vec3& s) { return Transform(glm::scale(Mat4(1.0), s)); }
Transform Transform::rotate(const Vec3& axis, double degrees) {
  if (!(glm::length(axis) > 0)) throw std::invalid_argument("rotation axis has zero length");
  return Transform(glm::rotate(Mat4(1.0), radians(degrees), glm::normalize(axis)));
}

Transform Transform::operator*(const Transform& rhs) const { return Transform(m_ * rhs.m_); }

Transform Transform::inverse() const {
  Transform t;
  t.m_ = inv_;
  t.inv_ = m_;
  t.normal_matrix_ = glm::transpose(Mat3(m_));
  t.identity_ = identity_;
  return t;
}

Bounds3 Transform::bounds(const Bounds3& b) const {
  Bounds3 out;
  if (b.empty()) return out;
  for (int i = 0; i < 8; ++i) out.extend(point(b.corner(i)));
  return out;
}

Vec3 Transform::point_error(const Vec3& p) const {
  Vec3 err(0.0);
  for (int r = 0; r < 3; ++r)
    err[r] = double_gamma(3) * (std::abs(m_[0][r] * p.x) + std::abs(m_[1][r] * p.y) +
                                std::abs(m_[2][r] * p.z) + std::abs(m_[3][r]));
  return err;
}

Vec3 Transform::point_error(const Vec3& p, const Vec3& p_err) const {
  Vec3 err = point_error(p);
  for (int r = 0; r < 3; ++r)
    err[r] += (1 + double_gamma(3)) * (std::abs(m_[0][r]) * p_err.x + std::abs(m_[1][r]) * p_err.y +
                                       std::abs(m_[2][r]) * p_err.z);
  return err;
}

}  // namespace glint
