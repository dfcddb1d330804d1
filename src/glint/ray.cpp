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
