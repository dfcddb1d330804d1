#include "glint/render/fog.h"

#include <algorithm>
#include <cmath>

namespace glint {

double FogLayer::optical_depth(const Vec3& origin, const Vec3& dir, double length) const {
  if (!ground) return length;
  // Heights above offset; F is an antiderivative of the density over height.
  const double h0 = glm::dot(origin, up) - offset, dh = glm::dot(dir, up);
  const auto density = [&](double h) {
    if (h <= 0) return 1.0;
    return altitude > 0 ? 1.0 / (1.0 + (h / altitude) * (h / altitude)) : 0.0;
  };
  const auto F = [&](double h) {
    if (h <= 0) return h;
    return altitude > 0 ? altitude * std::atan(h / altitude) : 0.0;
  };
  if (std::abs(dh) < 1e-12) {  // level: the density of its one height
    const double rho = density(h0);
    return rho > 0 ? rho * length : 0.0;
  }
  if (std::isinf(length)) {
    if (dh < 0) return kInfinity;  // down for ever, into density 1
    const double top = altitude > 0 ? altitude * kPi / 2 : 0.0;  // F at infinite height
    return std::max(0.0, (top - F(h0)) / dh);
  }
  return std::max(0.0, (F(h0 + dh * length) - F(h0)) / dh);
}

FogBlend Fog::over(const Vec3& origin, const Vec3& dir, double length) const {
  FogBlend b;
  for (const FogLayer& layer : layers) {
    const double depth = layer.optical_depth(origin, dir, length);
    const double k = std::max(std::isinf(depth) ? 0.0 : std::exp(-depth / layer.distance), layer.transmit);
    b.multiply *= k * (Color(1.0 - layer.filter) + layer.filter * layer.color);
    b.add += (1.0 - k) * layer.color;
  }
  return b;
}

}  // namespace glint
