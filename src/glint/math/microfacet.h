// The GGX (Trowbridge-Reitz) microfacet distribution, isotropic, in a local frame whose +z is the
// macro-surface normal: the distribution of normals D (Walter et al. 2007, eq. 33), Smith's
// masking for it (Heitz 2014, "Understanding the masking-shadowing function", eq. 72 and the
// height-correlated form, eq. 99), and sampling of the normals visible from a direction (Heitz
// 2018, "Sampling the GGX distribution of visible normals"). Shared by the glossy mirror and glass.
#pragma once

#include "glint/math/math.h"

namespace glint {

class GgxDistribution {
 public:
  // alpha is the slope roughness; materials take alpha = roughness^2 (Burley 2012), so that a
  // roughness slider looks linear. Tiny values are raised to kMinAlpha to keep D finite.
  static constexpr double kMinAlpha = 1e-4;
  explicit GgxDistribution(double alpha) : alpha_(std::max(alpha, kMinAlpha)) {}
  double alpha() const { return alpha_; }

  // Density of microfacet normals m per unit projected area (integrates D(m) cos(m) to 1).
  double d(const Vec3& m) const;
  // Smith's Lambda(w): the masking G1(w) = 1 / (1 + Lambda(w)).
  double lambda(const Vec3& w) const;
  double g1(const Vec3& w) const { return 1.0 / (1.0 + lambda(w)); }
  // Height-correlated masking-shadowing of the pair.
  double g2(const Vec3& wo, const Vec3& wi) const { return 1.0 / (1.0 + lambda(wo) + lambda(wi)); }

  // A normal m (with m.z > 0) drawn from the normals visible from w, density visible_pdf(w, m).
  // w may lie below the surface: the distribution is symmetric, so it is sampled from -w.
  Vec3 sample_visible(const Vec3& w, const Vec2& u) const;
  // D_w(m) = G1(w) max(0, w.m) D(m) / |w.z|, with w turned to the upper side as sample_visible does.
  double visible_pdf(const Vec3& w, const Vec3& m) const;

 private:
  double alpha_;
};

}  // namespace glint
