#include "glint/contract/differentials.h"

namespace glint {
namespace {

// The incoming direction and the facing normal at the hit, with their changes from this ray to
// its neighbours one pixel over in x and in y.
struct Footprint {
  Vec3 d, ddx, ddy;
  Vec3 n, dndx, dndy;
};

bool footprint(const Hit& hit, const Ray& incoming, Footprint& f) {
  if (!incoming.has_differentials) return false;
  if (glm::dot(hit.dpdx, hit.dpdx) == 0 && glm::dot(hit.dpdy, hit.dpdy) == 0) return false;
  f.d = glm::normalize(incoming.direction);
  f.ddx = glm::normalize(incoming.rx_direction) - f.d;
  f.ddy = glm::normalize(incoming.ry_direction) - f.d;
  const double side = hit.front_face ? 1.0 : -1.0;
  f.n = hit.facing_normal();
  f.dndx = side * (hit.dndu * hit.dudx + hit.dndv * hit.dvdx);
  f.dndy = side * (hit.dndu * hit.dudy + hit.dndv * hit.dvdy);
  return true;
}

Ray with_origins(const Hit& hit, Ray ray) {
  ray.has_differentials = true;
  ray.rx_origin = hit.p + hit.dpdx;
  ray.ry_origin = hit.p + hit.dpdy;
  return ray;
}

// r = d - 2 (d.n) n, differentiated (Igehy 1999, equation 13).
Vec3 reflected_change(const Footprint& f, const Vec3& dd, const Vec3& dn) {
  const double dn_dot = glm::dot(dd, f.n) + glm::dot(f.d, dn);
  return dd - 2.0 * (glm::dot(f.d, f.n) * dn + dn_dot * f.n);
}

// t = eta d + mu n with mu = eta c - c_t, c = -d.n and c_t = sqrt(1 - eta^2 (1 - c^2)) = -t.n,
// differentiated (Igehy 1999, equations 14-17): dmu = (eta - eta^2 c / c_t) dc.
Vec3 refracted_change(const Footprint& f, const Vec3& t, double eta, const Vec3& dd, const Vec3& dn) {
  const double c = -glm::dot(f.d, f.n), c_t = -glm::dot(t, f.n);
  const double mu = eta * c - c_t;
  const double dc = -(glm::dot(dd, f.n) + glm::dot(f.d, dn));
  const double dmu = (eta - eta * eta * c / c_t) * dc;
  return eta * dd + mu * dn + dmu * f.n;
}

}  // namespace

Vec3 unit_vector_derivative(const Vec3& v, const Vec3& dv) {
  const double length = glm::length(v);
  if (!(length > 0)) return Vec3(0.0);
  const Vec3 u = v / length;
  return (dv - glm::dot(u, dv) * u) / length;
}

Ray spawn_reflected(const Hit& hit, const Ray& incoming, const Vec3& direction) {
  Ray ray = hit.spawn(direction);
  Footprint f;
  if (!footprint(hit, incoming, f)) return ray;
  const Vec3 r = glm::normalize(direction);
  ray = with_origins(hit, ray);
  ray.rx_direction = r + reflected_change(f, f.ddx, f.dndx);
  ray.ry_direction = r + reflected_change(f, f.ddy, f.dndy);
  return ray;
}

Ray spawn_refracted(const Hit& hit, const Ray& incoming, const Vec3& direction, double eta) {
  Ray ray = hit.spawn(direction);
  Footprint f;
  if (!footprint(hit, incoming, f)) return ray;
  const Vec3 t = glm::normalize(direction);
  if (!(-glm::dot(t, f.n) > 1e-9)) return ray;  // grazing: the derivative of c_t blows up
  ray = with_origins(hit, ray);
  ray.rx_direction = t + refracted_change(f, t, eta, f.ddx, f.dndx);
  ray.ry_direction = t + refracted_change(f, t, eta, f.ddy, f.dndy);
  return ray;
}

}  // namespace glint
