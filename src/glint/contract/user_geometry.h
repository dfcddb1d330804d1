// What the acceleration layer reports of a hit, and what an analytic shape gives it: the part of
// the Embree boundary (render/accel.h) that shapes implement.
#pragma once

#include "glint/contract/ray.h"
#include "glint/math/math.h"

#include <cstddef>

namespace glint {

class Shape;

inline constexpr unsigned kNoGeometry = ~0u;

struct RawHit {
  unsigned geometry = kNoGeometry;
  unsigned primitive = 0;
  double t = kInfinity;
  Vec2 uv{0.0};  // barycentrics for triangles; the shape's own for analytic ones
  const Shape* shape = nullptr;  // for a hit inside an instance: the instancing shape
  unsigned instance = kNoGeometry;  // which placement of that shape; geometry and primitive are
                                    // then the prototype's
};

// What an analytic shape gives the acceleration layer: bounds and a ray query per primitive.
class UserGeometry {
 public:
  virtual ~UserGeometry() = default;
  virtual size_t primitive_count() const { return 1; }
  virtual Bounds3 primitive_bounds(size_t primitive) const = 0;
  // Moving geometry: bounds at each of time_steps() evenly spaced shutter times (Embree
  // interpolates between them linearly, and every in-between position must lie inside).
  virtual unsigned time_steps() const { return 1; }
  virtual Bounds3 primitive_bounds_at(size_t primitive, unsigned /*step*/) const { return primitive_bounds(primitive); }
  // The nearest hit with ray.tmin < t < tmax; fills t and uv.
  virtual bool intersect(const Ray& ray, size_t primitive, double tmax, double& t, Vec2& uv) const = 0;
};

}  // namespace glint
