// POV-Ray's fog (docs/povray_model.md section 8, "Fog"): not a medium that scatters light but a
// blend of what a ray brings towards a colour, by how far the ray travels through the fog. A constant fog
// has density 1 everywhere; a ground fog has density 1 up to `offset` along `up` and
// 1 / (1 + ((h - offset) / altitude)^2) above, integrated along the ray in closed form. Each
// layer leaves k = max(exp(-depth / distance), transmit) of the light, filtered by its colour as
// its `filter` says, and adds (1 - k) times its colour; layers multiply what they leave and add
// what they add (all three measured against POV-Ray 3.7's renders).
#pragma once

#include "glint/contract/ray.h"

#include <vector>

namespace glint {

struct FogLayer {
  Color color{0.0};
  double filter = 0;    // the share of the light left that the colour filters
  double transmit = 0;  // the least share of the light the layer leaves
  double distance = 1;  // a ray this long through density 1 keeps exp(-1) of its light
  bool ground = false;  // POV-Ray's fog_type 2
  double offset = 0;    // ground fog: the height up to which the density is 1
  double altitude = 0;  // ground fog: the height above offset at which it is 1/2 (0: none above)
  Vec3 up{0, 1, 0};     // unit

  // The integral of the density along origin + s dir, s in [0, length] (dir unit; length may be
  // infinite, and the result with it).
  double optical_depth(const Vec3& origin, const Vec3& dir, double length) const;
};

// What the fog makes of the radiance L a ray brings: multiply * L + add.
struct FogBlend {
  Color multiply{1.0};
  Color add{0.0};
  Color apply(const Color& L) const { return multiply * L + add; }
};

struct Fog {
  std::vector<FogLayer> layers;
  bool empty() const { return layers.empty(); }
  // For a ray from origin along the unit dir that travels length (infinite: it leaves the scene).
  FogBlend over(const Vec3& origin, const Vec3& dir, double length) const;
};

}  // namespace glint
