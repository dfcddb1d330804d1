#include "glint/contract/ray.h"

#include <bit>
#include <cstdint>
#include <limits>

namespace glint {
namespace {

// std::nextafter(x, +inf) and (x, -inf), inline: the libm call was 1.5 % of a Whitted render.
double next_up(double x) {
  if (!(x < kInfinity)) return x;  // +inf and NaN
  if (x == 0) return std::numeric_limits<double>::denorm_min();
  const auto bits = std::bit_cast<uint64_t>(x);
  return std::bit_cast<double>(x > 0 ? bits + 1 : bits - 1);
}

double next_down(double x) { return -next_up(-x); }

}  // namespace

Vec3 offset_ray_origin(const Vec3& p, const Vec3& p_error, const Vec3& ng, const Vec3& d) {
  const double distance = glm::dot(glm::abs(ng), p_error);
  Vec3 offset = distance * ng;
  if (glm::dot(d, ng) < 0) offset = -offset;
  Vec3 o = p + offset;
  // Round away from p so the rounding of the sum cannot undo the offset.
  for (int i = 0; i < 3; ++i) {
    if (offset[i] > 0) o[i] = next_up(o[i]);
    else if (offset[i] < 0) o[i] = next_down(o[i]);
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
  ray.time = time;
  ray.kind = glm::dot(d, ng) * glm::dot(wo, ng) > 0 ? RayKind::Reflected : RayKind::Other;
  return ray;
}

Ray Hit::spawn_to(const Vec3& target) const {
  Ray ray;
  ray.origin = offset_ray_origin(p, p_error, ng, target - p);
  ray.direction = target - ray.origin;
  ray.tmax = 1.0 - 1e-7;  // direction spans the whole segment; stop just short of the light
  ray.time = time;
  return ray;
}

void Hit::compute_differentials(const Ray& ray) {
  dpdx = dpdy = Vec3(0.0);
  dudx = dvdx = dudy = dvdy = 0;
  if (!ray.has_differentials) return;
  // Where the neighbouring rays meet the tangent plane at p.
  const double d = glm::dot(ng, p);
  const double nx = glm::dot(ng, ray.rx_direction), ny = glm::dot(ng, ray.ry_direction);
  if (nx == 0 || ny == 0) return;
  const double tx = (d - glm::dot(ng, ray.rx_origin)) / nx, ty = (d - glm::dot(ng, ray.ry_origin)) / ny;
  if (!std::isfinite(tx) || !std::isfinite(ty)) return;
  dpdx = ray.rx_origin + tx * ray.rx_direction - p;
  dpdy = ray.ry_origin + ty * ray.ry_direction - p;
  // Least squares for (du, dv) with dp = du dpdu + dv dpdv (pbrt-v4, section 10.1.1).
  const double ata00 = glm::dot(dpdu, dpdu), ata01 = glm::dot(dpdu, dpdv), ata11 = glm::dot(dpdv, dpdv);
  const double det = ata00 * ata11 - ata01 * ata01;
  if (!(std::abs(det) > 1e-300)) return;
  const double inv = 1 / det;
  const double atb0x = glm::dot(dpdu, dpdx), atb1x = glm::dot(dpdv, dpdx);
  const double atb0y = glm::dot(dpdu, dpdy), atb1y = glm::dot(dpdv, dpdy);
  dudx = (ata11 * atb0x - ata01 * atb1x) * inv;
  dvdx = (ata00 * atb1x - ata01 * atb0x) * inv;
  dudy = (ata11 * atb0y - ata01 * atb1y) * inv;
  dvdy = (ata00 * atb1y - ata01 * atb0y) * inv;
  // Huge footprints at grazing angles would blur the whole texture: clamp as pbrt does.
  for (double* v : {&dudx, &dvdx, &dudy, &dvdy}) *v = std::isfinite(*v) ? std::clamp(*v, -1e8, 1e8) : 0.0;
}

}  // namespace glint
