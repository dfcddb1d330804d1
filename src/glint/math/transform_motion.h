// A transform that moves while the shutter is open, for motion blur: object-to-world at shutter
// open (time 0) and close (time 1). In between, translation, rotation and scale-shear are each
// interpolated (Shoemake and Duff 1992): the linear part is split by polar decomposition into a
// rotation, interpolated by quaternion slerp, and a stretch, interpolated linearly. A spinning
// object keeps its shape, which interpolating matrices would not.
#pragma once

#include "glint/math/transform.h"

#include <glm/gtc/quaternion.hpp>

namespace glint {

class TransformMotion {
 public:
  TransformMotion() = default;
  // Throws std::invalid_argument when the stretch passes through a singular matrix (a scale that
  // changes sign, say).
  TransformMotion(const Transform& start, const Transform& end);

  Transform at(double time) const;
  const Transform& start() const { return start_; }
  const Transform& end() const { return end_; }
  // Whether the rotation changes: otherwise every point moves on a straight line at constant
  // speed, and the boxes at the two ends bound the motion when linearly interpolated.
  bool rotates() const { return rotates_; }
  double rotation_angle() const;  // radians turned from open to close
  // A box that holds the object box's image at every time in [0, 1].
  Bounds3 swept_bounds(const Bounds3& object) const;

 private:
  Transform start_, end_;
  Vec3 translation_[2]{Vec3(0.0), Vec3(0.0)};
  glm::dquat rotation_[2]{glm::dquat(1, 0, 0, 0), glm::dquat(1, 0, 0, 0)};
  Mat3 stretch_[2]{Mat3(1.0), Mat3(1.0)};
  bool rotates_ = false;
};

// Polar decomposition of a non-singular 3x3 matrix, m = rotation * stretch with a proper rotation
// (determinant +1); the stretch carries any reflection. Exposed for tests.
void polar_decompose(const Mat3& m, Mat3& rotation, Mat3& stretch);

}  // namespace glint
