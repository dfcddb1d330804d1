#include "glint/kits/texturing/filtered_pattern.h"

#include <algorithm>
#include <cmath>

namespace glint {

double periodic_pulse(double t, double period, double lo, double hi) {
  const double m = t - std::floor(t / period) * period;
  return m >= lo && m < hi ? 1.0 : 0.0;
}

double periodic_pulse_average(double a, double b, double period, double lo, double hi) {
  if (!(b > a)) return periodic_pulse(a, period, lo, hi);
  // Start at the period that holds a, so the integrals below stay small and exact.
  const double shift = std::floor(a / period) * period;
  a -= shift;
  b -= shift;
  // The integral of the pulse over [0, x]: whole periods, then the part of the last one.
  auto integral = [&](double x) {
    const double whole = std::floor(x / period);
    return whole * (hi - lo) + std::clamp(x - whole * period, lo, hi) - lo;
  };
  return (integral(b) - integral(a)) / (b - a);
}

double checker_sign_average(double a, double b) {
  // Even cells are [0, 1) of every period 2.
  return 2 * periodic_pulse_average(a, b, 2.0, 0.0, 1.0) - 1;
}

StFootprint st_footprint(const Hit& hit, const UvTransform& transform) {
  StFootprint f;
  f.st = transform.apply(hit.uv);
  const Vec2 dx = transform.linear({hit.dudx, hit.dvdx}), dy = transform.linear({hit.dudy, hit.dvdy});
  f.half_width = {footprint_half_width(dx.x, dy.x), footprint_half_width(dx.y, dy.y)};
  return f;
}

}  // namespace glint
