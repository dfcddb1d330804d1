// Periodic step patterns and their box-filtered averages, for procedural textures that must not
// alias: the integral of a periodic step function over an interval has a closed form (pbrt's
// filtered checkerboard, generalised to any pulse), so a texture can average itself over the
// pixel's footprint exactly. A zero-width interval point-samples.
#pragma once

#include "glint/contract/ray.h"
#include "glint/contract/texture.h"

namespace glint {

// 1 where t mod period lies in [lo, hi), else 0 (0 <= lo <= hi <= period).
double periodic_pulse(double t, double period, double lo, double hi);
// The average of periodic_pulse over [a, b]; the point value when b <= a.
double periodic_pulse_average(double a, double b, double period, double lo, double hi);
// The average over [a, b] of the sign of a unit checker along one axis: +1 where floor(t) is
// even, -1 where odd. A 3D checker is the product of three of these, so its box average is the
// product of their averages.
double checker_sign_average(double a, double b);

// A two-colour pattern's colour where `first` covers the fraction w of the footprint (w in [0, 1])
// and `second` the rest; only the textures that contribute are evaluated.
inline Color blend_by_coverage(double w, const Texture& first, const Texture& second, const Hit& hit) {
  if (w >= 1) return first.evaluate(hit);
  if (w <= 0) return second.evaluate(hit);
  return w * first.evaluate(hit) + (1 - w) * second.evaluate(hit);
}

// Half-widths of the box that bounds the pixel's footprint (the parallelogram spanned by the
// derivatives toward the neighbouring pixels, centred on the hit).
inline double footprint_half_width(double dx, double dy) { return 0.5 * (std::abs(dx) + std::abs(dy)); }
inline Vec3 footprint_half_width(const Vec3& dx, const Vec3& dy) { return 0.5 * (glm::abs(dx) + glm::abs(dy)); }

// How p_object moves toward the neighbouring pixels: the uv footprint carried by the object-space
// surface derivatives.
inline Vec3 object_dpdx(const Hit& hit) { return hit.dudx * hit.dpdu_object + hit.dvdx * hit.dpdv_object; }
inline Vec3 object_dpdy(const Hit& hit) { return hit.dudy * hit.dpdu_object + hit.dvdy * hit.dpdv_object; }

// A 2D pattern's coordinates: st = rotate(uv * scale) + offset. The footprint maps through the
// same linear part.
struct UvTransform {
  Vec2 scale{1.0}, offset{0.0};
  double rotate_degrees = 0;

  Vec2 linear(const Vec2& d) const {
    const double a = radians(rotate_degrees), c = std::cos(a), s = std::sin(a);
    const Vec2 q = d * scale;
    return {c * q.x - s * q.y, s * q.x + c * q.y};
  }
  Vec2 apply(const Vec2& uv) const { return linear(uv) + offset; }
};

// A 2D pattern's point and footprint in st: centre and the half-widths of the bounding box.
struct StFootprint {
  Vec2 st{0.0};
  Vec2 half_width{0.0};
};
StFootprint st_footprint(const Hit& hit, const UvTransform& transform);

}  // namespace glint
