// The lat-long (equirectangular) mapping between directions and image coordinates, the same as
// OpenImageIO's lat-long environment lookups with +y up (TextureSystem::environment):
//   t = theta / pi, theta the angle from +y: t = 0 is the top row (the zenith), t = 1 the bottom;
//   s = phi / (2 pi) with phi = atan2(-x, z) + pi: s runs from -z (s = 0) through +x (s = 1/4),
//   +z (s = 1/2, the image's centre column) and -x (s = 3/4) back to -z. Seen from inside, facing
//   the centre column (+z) with +y up, s grows to the right: the panorama is not mirrored.
// The solid angle of a small patch ds dt is 2 pi^2 sin(theta) ds dt.
#pragma once

#include "glint/math/math.h"

#include <cmath>

namespace glint {

// (s, t) in [0,1]^2 of a direction (need not be unit length; 0 maps to (0.5, 0.5)).
inline Vec2 direction_to_latlong(const Vec3& d) {
  const double phi = std::atan2(-d.x, d.z) + kPi;
  const double theta = std::atan2(std::hypot(d.x, d.z), d.y);
  return Vec2(std::clamp(phi / (2 * kPi), 0.0, 1.0), std::clamp(theta / kPi, 0.0, 1.0));
}

// The unit direction of (s, t).
inline Vec3 latlong_to_direction(const Vec2& st) {
  const double phi = 2 * kPi * st.x, theta = kPi * st.y;
  const double sin_theta = std::sin(theta);
  return Vec3(sin_theta * std::sin(phi), std::cos(theta), -sin_theta * std::cos(phi));
}

// Jacobian from (s, t) to solid angle: d(omega) = latlong_jacobian(t) ds dt.
inline double latlong_jacobian(double t) { return 2 * kPi * kPi * std::sin(kPi * t); }

}  // namespace glint
