// Maths shared by the area lights (rect, disc, sphere) and by lights that emit into a cone:
// uniform sampling of a cone of directions, the change of density from area to solid angle, and
// cosine-weighted emission from a surface point.
#pragma once

#include "glint/contract/light.h"
#include "glint/math/math.h"

namespace glint {

// A direction uniform in the cone of half-angle acos(cos_max) about +z. The unit square goes to
// the disc by the concentric map and the disc to the cap by Lambert's equal-area map
// (1 - cos theta proportional to r^2), so u = (0.5, 0.5) gives the axis itself: integrators that
// take a single sample at the centre of the square (Whitted) see the light from its centre.
Vec3 sample_uniform_cone(const Vec2& u, double cos_max);
// 1 / solid angle of that cone (2 pi (1 - cos_max)); 0 for an empty cone.
double uniform_cone_pdf(double cos_max);

// Converts a density per unit area at a point of a surface to one per unit solid angle seen from
// a point at squared distance distance2, where the surface's normal makes |cos_light| with the
// line between them (pbrt-v4 section 4.2.3). 0 where the surface is seen edge-on.
inline double area_to_solid_angle_pdf(double area_pdf, double distance2, double cos_light) {
  const double c = std::abs(cos_light);
  return c > 0 ? area_pdf * distance2 / c : 0.0;
}

// A photon leaving point p of an emitting surface with unit normal n, cosine-weighted about n,
// carrying the flux L * pi / area_pdf (the radiance L over the density area_pdf * cos / pi).
EmissionSample cosine_emission(const Vec3& p, const Vec3& n, const Color& radiance, double area_pdf,
                               const Vec2& u_direction);

// A flux as one number, for comparing lights: the mean of its channels.
inline double light_power_of(const Color& flux) { return average(flux); }

// A flat area light of uniform radiance (rect, disc): sampled by area and converted to solid
// angle (pbrt-v4 section 12.2), emitting from the side its normal points to or from both. It
// blocks nothing and its back is invisible. A shape says where its points are and which are in.
class PlanarAreaLight : public Light {
 public:
  LightSample sample(const Vec3& p, const Vec2& u) const override;
  double pdf(const Vec3& p, const Vec3& wi) const override;
  bool intersect(const Ray& ray, double tmax, double& t, Color& radiance) const override;
  bool sample_emission(const Vec2& u_position, const Vec2& u_direction, EmissionSample& out) const override;
  double power() const override { return light_power_of(radiance_) * kPi * area_ * sides(); }
  bool is_delta() const override { return false; }
  Vec3 position() const override { return center_; }

 protected:
  // With power >= 0 (given), radiance is scaled so that each channel emits radiance * power.
  PlanarAreaLight(const Vec3& center, const Vec3& unit_normal, double area, const Color& radiance, double power,
                  bool two_sided);
  // The point of the light for u in [0,1)^2, uniform by area; u = (0.5, 0.5) is the centre, where
  // Whitted's single sample takes it.
  virtual Vec3 point(const Vec2& u) const = 0;
  // Whether a point of the light's plane, given from the centre, is on the light.
  virtual bool contains(const Vec3& from_center) const = 0;

  Vec3 center_, normal_;

 private:
  double sides() const { return two_sided_ ? 2.0 : 1.0; }
  double area_;
  Color radiance_;
  bool two_sided_;
};

}  // namespace glint
