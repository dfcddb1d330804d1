#include "glint/kits/shading/surface_emitter.h"

#include "glint/kits/shading/area_light.h"

namespace glint {

SurfaceEmitter::SurfaceEmitter(const Shape& shape) : shape_(shape) {
  // The power, for choosing among lights: the mean emission over a fixed stratified set of points
  // (a Fibonacci lattice), pi * area * mean radiance from each face that emits.
  constexpr int kPoints = 256;
  Color sum(0.0);
  for (int i = 0; i < kPoints; ++i) {
    Hit q = point(Vec2((i + 0.5) / kPoints, std::fmod(i * 0.6180339887498949, 1.0)));
    q.front_face = true;
    sum += shape_.material()->emitted(q);
  }
  power_ = light_power_of(sum / double(kPoints)) * kPi * shape_.surface_area() * sides();
}

Hit SurfaceEmitter::point(const Vec2& u) const {
  Hit hit;
  shape_.sample_surface(u, hit);
  return hit;
}

Vec3 SurfaceEmitter::position() const {
  const Bounds3 b = shape_.bounds();
  return 0.5 * (b.lo + b.hi);
}

LightSample SurfaceEmitter::sample(const Vec3& p, const Vec2& u) const {
  LightSample s;
  s.pdf = 0;  // until a point is found that sends light to p
  Hit q = point(u);
  Vec3 d = q.p - p;
  const double d2 = glm::dot(d, d);
  if (!(d2 > 0)) return s;
  s.wi = d / std::sqrt(d2);
  s.pdf = area_to_solid_angle_pdf(1.0 / shape_.surface_area(), d2, glm::dot(q.ng, s.wi));
  if (!(s.pdf > 0) || !std::isfinite(s.pdf)) {
    s.pdf = 0;
    return s;
  }
  q.wo = -s.wi;
  q.front_face = glm::dot(q.ng, q.wo) > 0;
  s.radiance = shape_.material()->emitted(q);
  s.irradiance = s.radiance / s.pdf;
  // Off the emitting surface towards p, so that the shadow ray cannot stop on the light itself.
  s.position = offset_ray_origin(q.p, q.p_error, q.ng, -s.wi);
  return s;
}

double SurfaceEmitter::pdf_at(const Vec3& p, const Hit& on_light) const {
  const Vec3 d = on_light.p - p;
  const double d2 = glm::dot(d, d);
  if (!(d2 > 0)) return 0;
  return area_to_solid_angle_pdf(1.0 / shape_.surface_area(), d2, glm::dot(on_light.ng, d) / std::sqrt(d2));
}

bool SurfaceEmitter::sample_emission(const Vec2& u_position, const Vec2& u_direction, EmissionSample& out) const {
  Hit q = point(u_position);
  // With two faces, one picked by the first coordinate, what is left of it reused.
  Vec2 ud = u_direction;
  Vec3 n = q.ng;
  if (sides() == 2) {
    if (ud.x < 0.5) {
      ud.x *= 2;
    } else {
      ud.x = 2 * ud.x - 1;
      n = -n;
    }
  }
  q.wo = n;
  q.front_face = glm::dot(q.ng, n) > 0;
  out = cosine_emission(q.p, n, shape_.material()->emitted(q), 1.0 / (sides() * shape_.surface_area()), ud);
  out.ray.origin = offset_ray_origin(q.p, q.p_error, q.ng, out.ray.direction);
  return !is_black(out.power);
}

}  // namespace glint
