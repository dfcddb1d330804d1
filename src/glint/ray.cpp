#include "glint/ray.h"

namespace glint {

Vec3 offset_ray_origin(const Vec3& p, const Vec3& p_error, const Vec3& ng, const Vec3& d) {
  const double distance = glm::dot(glm::abs(ng), p_error);
  Vec3 offset = distance * ng;
  if (glm::dot(d, ng) < 0) offset = -offset;
  Vec3 o = p + offset;
  // Round away from p so the rounding of the sum cannot undo the offset.
  for (int i = 0; i < 3; ++i) {
    if (offset[i] > 0) o[i] = std::nextafter(o[i], kInfinity);
    else if (offset[i] < 0) o[i] = std::nextafter(o[i], -kInfinity);
  }
  return o;
}

bool clip_to_box(const Ray& ray, const Bounds3& box, double& t0, double& t1) {
  t0 = -kInfinity, t1 = kInfinity;
  for (int a = 0; a < 3; ++a) {
    if (ray.direction[a] == 0) {  // parallel to the slab: inside it or not at all
      if (ray.origin[a] < box.lo[a] || ray.origin[a] > box.hi[a]) return false;
      continue;
    }
    double ta = (box.lo[a] - ray.origin[a]) / ray.direction[a], tb = (box.hi[a] - ray.origin[a]) / ray.direction[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

Ray Hit::spawn(const Vec3& d) const {
  Ray ray;
  ray.origin = offset_ray_origin(p, p_error, ng, d);
  ray.direction = d;
  return ray;
}

Ray Hit::spawn_to(const Vec3& target) const {
  Ray ray;
  ray.origin = offset_ray_origin(p, p_error, ng, target - p);
  ray.direction = target - ray.origin;
  ray.tmax = 1.0 - 1e-7;  // direction spans the whole segment; stop just short of the light
  return ray;
}

}  // namespace glint
