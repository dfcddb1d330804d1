// Rays and the surface record a hit produces.
#pragma once

#include "glint/math/math.h"

namespace glint {

class Shape;
class Material;

// What sent a ray, for the shapes that hide from some rays (POV-Ray's no_image, no_reflection).
enum class RayKind : uint8_t {
  Camera,     // from the camera
  Reflected,  // from a surface, back to the side the incoming ray came from
  Other,      // refracted or transmitted, towards a light, or traced for analysis
};

struct Ray {
  Vec3 origin{0.0};
  Vec3 direction{0.0, 0.0, 1.0};  // not necessarily unit length
  double tmin = 0.0;
  double tmax = kInfinity;
  double time = 0.0;  // shutter time in [0, 1], for motion blur
  RayKind kind = RayKind::Other;

  // Ray differentials (Igehy 1999) for texture filtering: the rays of the neighbouring pixels.
  bool has_differentials = false;
  Vec3 rx_origin{0.0}, rx_direction{0.0};
  Vec3 ry_origin{0.0}, ry_direction{0.0};

  Vec3 at(double t) const { return origin + t * direction; }
};

// Everything a material, texture or integrator needs to know about a ray's hit.
struct Hit {
  double t = kInfinity;
  Vec3 p{0.0};
  Vec3 p_error{0.0};  // bound on the absolute error of p, per axis
  Vec3 ng{0.0};       // unit geometric normal, on the side the shape calls outside
  Vec3 ns{0.0};       // unit shading normal, in the hemisphere of ng
  Vec2 uv{0.0};
  Vec3 dpdu{0.0}, dpdv{0.0};
  Vec3 p_object{0.0};  // the hit in the shape's own frame, for solid textures
  Vec3 dpdu_object{0.0}, dpdv_object{0.0};  // dp/du and dp/dv in that frame (solid-texture footprints, bump)
  Vec3 dndu{0.0}, dndv{0.0};  // how the shading normal turns over the surface (0: flat, or unknown)
  // The footprint of the pixel on the surface (pbrt-v4, after Igehy 1999): how p and uv change
  // from this ray to its neighbours one pixel right (x) and down (y). Zero without differentials.
  Vec3 dpdx{0.0}, dpdy{0.0};
  double dudx = 0, dvdx = 0, dudy = 0, dvdy = 0;
  Vec3 wo{0.0};        // unit direction back along the incoming ray
  bool front_face = true;  // the ray arrived from the outside (against ng)
  const Shape* shape = nullptr;
  const Material* material = nullptr;
  int primitive = 0;
  double time = 0.0;  // the ray's shutter time: rays spawned here keep it (motion blur)

  // The normal that faces the incoming ray: POV-Ray and Whitted shade with it.
  Vec3 facing_normal() const { return front_face ? ns : -ns; }

  // A ray leaving the surface in direction d. Its origin is moved off the surface by the error
  // bound of p along the geometric normal, to the side d goes (pbrt-v4, OffsetRayOrigin), so it
  // cannot hit the surface it starts on: no global epsilon to tune.
  Ray spawn(const Vec3& d) const;
  // A ray towards a point (a light); tmax stops it short of the target.
  Ray spawn_to(const Vec3& target) const;

  // Fills dpdx, dpdy and the uv derivatives from the ray's differentials (the neighbouring rays
  // meet the tangent plane at p); leaves them zero when the ray has none.
  void compute_differentials(const Ray& ray);
};

Vec3 offset_ray_origin(const Vec3& p, const Vec3& p_error, const Vec3& ng, const Vec3& d);

// The parameter interval [t0, t1] in which the ray's line is inside the box (slab method, Kay and
// Kajiya 1986), whatever tmin and tmax say; false if it misses.
bool clip_to_box(const Ray& ray, const Bounds3& box, double& t0, double& t1);

}  // namespace glint
