#include "glint/kits/shading/area_light.h"

#include "glint/math/sampling.h"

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

PlanarAreaLight::PlanarAreaLight(const Vec3& center, const Vec3& unit_normal, double area, const Color& radiance,
                                 double power, bool two_sided)
    : center_(center), normal_(unit_normal), area_(area), radiance_(radiance), two_sided_(two_sided) {
  if (power >= 0) radiance_ *= power / (kPi * area_ * sides());
}

LightSample PlanarAreaLight::sample(const Vec3& p, const Vec2& u) const {
  LightSample s;
  s.pdf = 0;  // until a point of the light is found that sends light to p
  s.position = point(u);
  const Vec3 d = s.position - p;
  const double d2 = glm::dot(d, d);
  if (d2 == 0) return s;
  s.wi = d / std::sqrt(d2);
  const double cos_light = -glm::dot(s.wi, normal_);
  if (!(cos_light > 0 || (two_sided_ && cos_light < 0))) return s;
  s.pdf = area_to_solid_angle_pdf(1.0 / area_, d2, cos_light);
  if (!(s.pdf > 0) || !std::isfinite(s.pdf)) {
    s.pdf = 0;
    return s;
  }
  s.radiance = radiance_;
  s.irradiance = radiance_ / s.pdf;
  return s;
}

double PlanarAreaLight::pdf(const Vec3& p, const Vec3& wi) const {
  double t;
  Color radiance;
  Ray ray;
  ray.origin = p;
  ray.direction = wi;
  if (!intersect(ray, kInfinity, t, radiance)) return 0.0;
  const double len = glm::length(wi);
  return area_to_solid_angle_pdf(1.0 / area_, sqr(t * len), glm::dot(wi, normal_) / len);
}

bool PlanarAreaLight::intersect(const Ray& ray, double tmax, double& t, Color& radiance) const {
  const double denom = glm::dot(normal_, ray.direction);
  if (denom == 0 || (!two_sided_ && denom > 0)) return false;
  const double th = glm::dot(normal_, center_ - ray.origin) / denom;
  if (!(th > ray.tmin && th < tmax)) return false;
  if (!contains(ray.at(th) - center_)) return false;
  t = th;
  radiance = radiance_;
  return true;
}

bool PlanarAreaLight::sample_emission(const Vec2& u_position, const Vec2& u_direction, EmissionSample& out) const {
  Vec2 ud = u_direction;
  Vec3 n = normal_;
  if (two_sided_) {  // pick a side with the first coordinate and reuse what is left of it
    if (ud.x < 0.5) {
      ud.x *= 2;
    } else {
      ud.x = 2 * ud.x - 1;
      n = -n;
    }
  }
  out = cosine_emission(point(u_position), n, radiance_, 1.0 / (area_ * sides()), ud);
  return !is_black(out.power);
}

}  // namespace glint
