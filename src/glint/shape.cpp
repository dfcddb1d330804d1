#include "glint/shape.h"

#include "glint/differentials.h"
#include "glint/material.h"

#include <stdexcept>

namespace glint {

Ray AnalyticShape::to_object(const Ray& ray) const {
  if (to_world_.is_identity()) return ray;
  Ray local = ray;
  local.origin = to_world_.inverse_point(ray.origin);
  local.direction = to_world_.inverse_vector(ray.direction);  // unnormalised: t is unchanged
  return local;
}

bool AnalyticShape::intersect(const Ray& ray, size_t, double tmax, double& t, Vec2& uv) const {
  return intersect_object(to_object(ray), tmax, t, uv);
}

bool Shape::transparent() const { return material_ && material_->lobes() & kLobeTransmission; }

void AnalyticShape::crossings_object(const Ray&, std::vector<Crossing>&) const {
  throw std::logic_error("crossings_object called on an open shape");
}

void AnalyticShape::crossings(const Ray& ray, std::vector<Crossing>& out) const {
  crossings_object(to_object(ray), out);
}

LocalSurface AnalyticShape::surface(const Ray& ray, double t, const Vec2& uv) const {
  LocalSurface s = surface_object(to_object(ray), t, uv);
  if (to_world_.is_identity()) return s;
  LocalSurface w = s;
  w.p = to_world_.point(s.p);
  w.p_error = to_world_.point_error(s.p, s.p_error);
  w.n = to_world_.normal(s.n);
  w.dpdu = to_world_.vector(s.dpdu);
  w.dpdv = to_world_.vector(s.dpdv);
  w.dndu = to_world_.normal(s.dndu);  // n is linear in the normal matrix, so are its derivatives
  w.dndv = to_world_.normal(s.dndv);
  return w;
}

void AnalyticShape::fill_hit(const Ray& ray, const RawHit& raw, Hit& hit) const {
  const LocalSurface s = surface_object(to_object(ray), raw.t, raw.uv);
  hit.t = raw.t;
  hit.p_object = s.p;
  hit.dpdu_object = s.dpdu;
  hit.dpdv_object = s.dpdv;
  hit.p = to_world_.point(s.p);
  hit.p_error = to_world_.point_error(s.p, s.p_error);
  const Vec3 n = to_world_.normal(s.n);
  hit.ng = glm::normalize(n);
  hit.ns = hit.ng;
  hit.dndu = unit_vector_derivative(n, to_world_.normal(s.dndu));
  hit.dndv = unit_vector_derivative(n, to_world_.normal(s.dndv));
  hit.dpdu = to_world_.vector(s.dpdu);
  hit.dpdv = to_world_.vector(s.dpdv);
  hit.uv = s.uv;
  hit.material = s.material;
}

}  // namespace glint
