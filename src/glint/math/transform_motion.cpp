#include "glint/math/transform_motion.h"

#include <stdexcept>

namespace glint {

void polar_decompose(const Mat3& m, Mat3& rotation, Mat3& stretch) {
  // Higham's iteration R <- (R + R^-T) / 2 converges quadratically to the orthogonal factor.
  Mat3 r = m;
  for (int i = 0; i < 100; ++i) {
    const Mat3 next = 0.5 * (r + glm::transpose(glm::inverse(r)));
    double change = 0;
    for (int c = 0; c < 3; ++c) change = std::max(change, max_component(glm::abs(next[c] - r[c])));
    r = next;
    if (change < 1e-15) break;
  }
  stretch = glm::transpose(r) * m;
  if (glm::determinant(r) < 0) {  // m = (-r)(-s): a proper rotation and a reflecting stretch
    r = -r;
    stretch = -stretch;
  }
  rotation = r;
}

TransformMotion::TransformMotion(const Transform& start, const Transform& end) : start_(start), end_(end) {
  const Transform* ends[2] = {&start, &end};
  for (int i = 0; i < 2; ++i) {
    const Mat4& m = ends[i]->matrix();
    translation_[i] = Vec3(m[3]);
    Mat3 r;
    polar_decompose(Mat3(m), r, stretch_[i]);
    rotation_[i] = glm::normalize(glm::quat_cast(r));
  }
  if (glm::dot(rotation_[0], rotation_[1]) < 0) rotation_[1] = -rotation_[1];  // the short way round
  rotates_ = rotation_[0] != rotation_[1];
  // det of the interpolated stretch is a cubic in time: a sign change or a near-zero value on a
  // fine grid means the object collapses on the way.
  const double d0 = glm::determinant(stretch_[0]);
  for (int k = 0; k <= 64; ++k) {
    const double t = k / 64.0;
    const double d = glm::determinant((1 - t) * stretch_[0] + t * stretch_[1]);
    if (!(d * d0 > 1e-12 * d0 * d0))
      throw std::invalid_argument("transform and transform_end scale the object through zero on the way");
  }
}

double TransformMotion::rotation_angle() const {
  return 2 * std::acos(std::min(1.0, std::abs(glm::dot(rotation_[0], rotation_[1]))));
}

Transform TransformMotion::at(double time) const {
  if (time <= 0) return start_;
  if (time >= 1) return end_;
  const Mat3 r = glm::mat3_cast(glm::slerp(rotation_[0], rotation_[1], time));
  const Mat3 s = (1 - time) * stretch_[0] + time * stretch_[1];
  Mat4 m(r * s);
  m[3] = Vec4((1 - time) * translation_[0] + time * translation_[1], 1.0);
  return Transform(m);
}

Bounds3 TransformMotion::swept_bounds(const Bounds3& object) const {
  Bounds3 out = start_.bounds(object);
  out.extend(end_.bounds(object));
  if (!rotates_ || object.empty()) return out;
  // At time t a point p lands at T(t) + R(t) S(t) p, and |R(t) S(t) p| = |S(t) p| is at most the
  // larger of |S0 p| and |S1 p| (a norm is convex along the straight line from S0 p to S1 p), and
  // over the box at most its value at a corner. T(t) runs straight from T0 to T1.
  double radius = 0;
  for (int i = 0; i < 8; ++i)
    for (int e = 0; e < 2; ++e) radius = std::max(radius, glm::length(stretch_[e] * object.corner(i)));
  for (int e = 0; e < 2; ++e) {
    out.extend(translation_[e] - Vec3(radius));
    out.extend(translation_[e] + Vec3(radius));
  }
  return out;
}

}  // namespace glint
