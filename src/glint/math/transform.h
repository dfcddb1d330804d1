// Affine transforms with their inverse kept beside them; normals go through the inverse transpose.
#pragma once

#include "glint/math/math.h"

namespace glint {

class Transform {
 public:
  Transform() = default;
  // Throws std::invalid_argument when the matrix is singular or not finite.
  explicit Transform(const Mat4& m);

  static Transform translate(const Vec3& t);
  static Transform scale(const Vec3& s);
  static Transform rotate(const Vec3& axis, double degrees);

  Transform operator*(const Transform& rhs) const;  // rhs applied first
  Transform inverse() const;

  Vec3 point(const Vec3& p) const { return Vec3(m_ * Vec4(p, 1.0)); }
  Vec3 vector(const Vec3& v) const { return Mat3(m_) * v; }
  Vec3 normal(const Vec3& n) const { return normal_matrix_ * n; }  // not normalised
  Vec3 inverse_point(const Vec3& p) const { return Vec3(inv_ * Vec4(p, 1.0)); }
  Vec3 inverse_vector(const Vec3& v) const { return Mat3(inv_) * v; }
  Bounds3 bounds(const Bounds3& b) const;

  // Bound on the absolute error of point(p) when p itself is exact (pbrt-v4, eq. 6.19).
  Vec3 point_error(const Vec3& p) const;
  // Bound on the error of point(p) when p carries error p_err.
  Vec3 point_error(const Vec3& p, const Vec3& p_err) const;

  const Mat4& matrix() const { return m_; }
  bool is_identity() const { return identity_; }

 private:
  Mat4 m_{1.0};
  Mat4 inv_{1.0};
  Mat3 normal_matrix_{1.0};
  bool identity_ = true;
};

}  // namespace glint
