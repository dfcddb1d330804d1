// Lights. Delta lights (point, spot, directional) are sampled by every integrator; area and
// environment lights are also found by rays (intersect, escaped), so that path tracing can weigh
// light sampling against BSDF sampling (MIS), and they emit photons for light tracing.
#pragma once

#include "glint/contract/object.h"
#include "glint/contract/ray.h"

namespace glint {

class Scene;
class Shape;

// Light arriving at a point from one light sample.
struct LightSample {
  Vec3 wi{0.0};          // unit direction from the point towards the light
  Vec3 position{0.0};    // the sampled point on the light (for shadow rays)
  bool infinite = false; // a directional or environment light: shadow rays run to infinity
  // What the sample contributes per unit of Material::eval (which includes the cosine): the
  // irradiance E = pi * colour * falloff of a delta light on a surface facing it (with POV-Ray's
  // convention, no falloff, a white Lambertian surface facing the light has radiance equal to the
  // colour), or radiance / pdf for a sampled point of an area or environment light.
  Color irradiance{0.0};
  Color radiance{0.0};   // area and environment lights: the radiance arriving along -wi
  double pdf = 1.0;      // solid-angle density of wi; 1 for delta lights
};

// A ray leaving a light, for light tracing (photons).
struct EmissionSample {
  Ray ray;
  Color power{0.0};  // the flux the ray carries, already divided by its sampling density
};

// POV-Ray's area_light (docs/povray_model.md section 2): the light shades from its centre, and only
// its shadow is averaged, over a grid of points about the centre sampled by an adaptive quad-tree
// (kits/shading/shadow_grid.h).
struct ShadowGrid {
  Vec3 axis1{0.0}, axis2{0.0};  // the edges of the light's rectangle, centred on the light
  int size1 = 1, size2 = 1;     // points along each edge
  int adaptive = 100;           // quad-tree levels always split, whatever the corners say
  bool jitter = false;          // each point moved within its cell, by a hash of the shaded point
  bool circular = false;        // the rectangle stretched onto the ellipse it holds
  bool orient = false;          // the grid turned to face each shaded point
  bool illumination = false;    // shading from every point (POV-Ray's area_illumination)
};

class Light : public Object {
 public:
  static constexpr PluginKind kKind = PluginKind::Light;
  virtual LightSample sample(const Vec3& p, const Vec2& u) const = 0;
  virtual bool is_delta() const = 0;
  virtual bool casts_shadows() const { return true; }
  virtual void preprocess(const Scene&) {}
  virtual Vec3 position() const = 0;  // for info and export; a direction for directional lights

  // Solid-angle density with which sample(p, .) picks wi; 0 for delta lights.
  virtual double pdf(const Vec3& /*p*/, const Vec3& /*wi*/) const { return 0.0; }
  // Area lights are surfaces rays can meet: the nearest t in (ray.tmin, tmax) and the radiance
  // leaving the light back along the ray. Delta lights are never met.
  virtual bool intersect(const Ray& /*ray*/, double /*tmax*/, double& /*t*/, Color& /*radiance*/) const {
    return false;
  }
  // Lights that are shapes of the scene (emitting surfaces, which rays find as geometry): the
  // shape, and the solid-angle density with which sample(p, .) picks the point a ray from p met.
  virtual const Shape* emitting_shape() const { return nullptr; }
  virtual double pdf_at(const Vec3& /*p*/, const Hit& /*on_light*/) const { return 0.0; }
  // Radiance arriving along a ray that leaves the scene (environment lights); 0 for others.
  virtual Color escaped(const Ray& /*ray*/) const { return Color(0.0); }
  // A photon: a ray leaving the light and its power. false where the light cannot emit photons
  // (POV-Ray's no-falloff lights have no finite power).
  virtual bool sample_emission(const Vec2& /*u_position*/, const Vec2& /*u_direction*/, EmissionSample& /*out*/) const {
    return false;
  }
  // Total emitted power (flux), for choosing among lights in proportion; 0 if unknown.
  virtual double power() const { return 0.0; }
  // A POV-Ray area light's grid about position(); null for every other light. Such a light's
  // sample(p, u) picks a point of the grid's area by u, its centre at u = (0.5, 0.5).
  virtual const ShadowGrid* shadow_grid() const { return nullptr; }
};

}  // namespace glint
