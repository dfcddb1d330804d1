#include "glint/area_light.h"

#include "glint/sampling.h"

namespace glint {

Vec3 sample_uniform_cone(const Vec2& u, double cos_max) {
  const Vec2 d = sample_uniform_disk(u);
  const double r2 = glm::dot(d, d);
  if (r2 == 0) return Vec3(0, 0, 1);
  const double one_minus_cos = r2 * (1.0 - cos_max);
  const double cos_theta = 1.0 - one_minus_cos;
  const double sin_theta = std::sqrt(std::max(0.0, one_minus_cos * (2.0 - one_minus_cos)));
  const double scale = sin_theta / std::sqrt(r2);
  return Vec3(d.x * scale, d.y * scale, cos_theta);
}

double uniform_cone_pdf(double cos_max) {
  const double solid_angle = 2 * kPi * (1.0 - cos_max);
  return solid_angle > 0 ? 1.0 / solid_angle : 0.0;
}

EmissionSample cosine_emission(const Vec3& p, const Vec3& n, const Color& radiance, double area_pdf,
                               const Vec2& u_direction) {
  Vec3 t, b;
  orthonormal_basis(n, t, b);
  const Vec3 local = sample_cosine_hemisphere(u_direction);
  EmissionSample e;
  e.ray.origin = p;
  e.ray.direction = local.x * t + local.y * b + local.z * n;
  e.power = area_pdf > 0 && local.z > 0 ? radiance * (kPi / area_pdf) : Color(0.0);
  return e;
}

}  // namespace glint
