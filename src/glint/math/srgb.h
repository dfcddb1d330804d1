// The sRGB transfer function (IEC 61966-2-1): display-encoded values to linear light.
#pragma once

#include <cmath>

namespace glint {

inline double srgb_to_linear(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

}  // namespace glint
