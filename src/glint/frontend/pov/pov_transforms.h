// POV-Ray's transformations as 4x4 matrices in its own (left-handed) coordinates, for column
// vectors: p' = M p. `rotate <a, b, c>` turns about x by a, then y by b, then z by c, in degrees.
#pragma once

#include "glint/math/math.h"

#include <glm/gtc/matrix_transform.hpp>

namespace glint::pov {

inline Mat4 rotation(const Vec3& degrees) {
  Mat4 m(1.0);
  m = glm::rotate(Mat4(1.0), radians(degrees.x), Vec3(1, 0, 0)) * m;
  m = glm::rotate(Mat4(1.0), radians(degrees.y), Vec3(0, 1, 0)) * m;
  m = glm::rotate(Mat4(1.0), radians(degrees.z), Vec3(0, 0, 1)) * m;
  return m;
}

inline Mat4 axis_rotation(const Vec3& axis, double degrees) {
  return glm::rotate(Mat4(1.0), radians(degrees), glm::normalize(axis));
}

inline Mat4 translation(const Vec3& v) { return glm::translate(Mat4(1.0), v); }
inline Mat4 scaling(const Vec3& v) { return glm::scale(Mat4(1.0), v); }

// `matrix <a, b, c, d, e, f, g, h, i, j, k, l>` maps a row vector: p' = p [a b c; d e f; g h i] +
// <j, k, l>.
inline Mat4 row_matrix(const double* v) {
  Mat4 m(1.0);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[r][c] = v[r * 3 + c];  // glm: m[column][row]
  m[3] = glm::dvec4(v[9], v[10], v[11], 1.0);
  return m;
}

inline Vec3 apply_point(const Mat4& m, const Vec3& p) { return Vec3(m * glm::dvec4(p, 1.0)); }
inline Vec3 apply_vector(const Mat4& m, const Vec3& v) { return Vec3(m * glm::dvec4(v, 0.0)); }

}  // namespace glint::pov
