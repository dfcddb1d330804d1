#pragma once

#include "glint/object.h"
#include "glint/ray.h"

namespace glint {

class Scene;

// Light arriving at a point from one light sample.
struct LightSample {
  Vec3 wi{0.0};          // unit direction from the point towards the light
  Vec3 position{0.0};    // the sampled point on the light (for shadow rays)
  bool infinite = false; // a directional light: shadow rays run to infinity
  // Irradiance on a surface facing the light, E = pi * colour * falloff. With POV-Ray's convention
  // (no falloff) a white Lambertian surface facing the light has radiance equal to the colour.
  Color irradiance{0.0};
  double pdf = 1.0;      // per unit area or solid angle; 1 for delta lights
};

class Light : public Object {
 public:
  static constexpr PluginKind kKind = PluginKind::Light;
  virtual LightSample sample(const Vec3& p, const Vec2& u) const = 0;
  virtual bool is_delta() const = 0;
  virtual bool casts_shadows() const { return true; }
  virtual void preprocess(const Scene&) {}
  virtual Vec3 position() const = 0;  // for info and export; a direction for directional lights
};

}  // namespace glint
