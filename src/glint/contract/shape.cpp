#include "glint/contract/shape.h"

#include "glint/contract/differentials.h"
#include "glint/contract/material.h"
#include "glint/render/accel.h"

#include <stdexcept>

namespace glint {

// The placement at time: the shape's one transform, or for a moving shape its motion's (written
// into scratch, so that a still shape copies nothing).
const Transform& AnalyticShape::placement(double time, Transform& scratch) const {
  if (!moving_) return to_world_;
  scratch = motion_.at(time);
  return scratch;
}

Ray AnalyticShape::to_object(const Ray& ray) const {
  if (!moving_ && to_world_.is_identity()) return ray;
  Transform scratch;
  const Transform& m = placement(ray.time, scratch);
  Ray local = ray;
  local.origin = m.inverse_point(ray.origin);
  local.direction = m.inverse_vector(ray.direction);  // unnormalised: t is unchanged
  return local;
}

Bounds3 AnalyticShape::bounds() const {
  return moving_ ? motion_.swept_bounds(object_bounds()) : to_world_.bounds(object_bounds());
}

Bounds3 AnalyticShape::primitive_bounds_at(size_t, unsigned step) const {
  if (time_steps() == 1) return bounds();
  return (step == 0 ? motion_.start() : motion_.end()).bounds(object_bounds());
}

std::vector<ParamSpec> Shape::base_params() {
  return {
      {"transform", ParamType::Transform, Json::array(), "Object-to-world transform: steps applied in the order written"},
      {"transform_end", ParamType::Transform, Default::none(),
       "Object-to-world transform at shutter close, for motion blur (transform is at open)"},
      {"material", ParamType::Material, Default::none(), "A material name from \"materials\", or a material object"},
      {"name", ParamType::String, Default::none(), "A name for messages and info"},
      {"shadows", ParamType::Bool, true, "Whether the shape blocks light (false: POV-Ray's no_shadow)"},
      {"seen_by_camera", ParamType::Bool, true, "Whether camera rays see the shape (false: POV-Ray's no_image)"},
      {"seen_in_reflections", ParamType::Bool, true,
       "Whether reflected rays see the shape (false: POV-Ray's no_reflection); refracted rays always do"},
  };
}

// The factory has applied "transform" itself (shapes differ in how they take it); motion, the
// material and the name are the same for every shape.
void Shape::apply_base_params(const Params& p) {
  if (p.has("material")) set_material(p.get_material("material"));
  if (p.has("name")) set_name(p.get_string("name"));
  casts_shadows_ = p.get_bool("shadows");
  seen_by_camera_ = p.get_bool("seen_by_camera");
  seen_in_reflections_ = p.get_bool("seen_in_reflections");
  if (p.has("transform_end")) {
    try {
      set_motion(p.get_transform("transform"), p.get_transform("transform_end"));
    } catch (const std::invalid_argument& e) {
      throw SceneError(p.location("transform_end"), e.what());
    }
  }
}

void AnalyticShape::build(Accel& accel) { accel.add_user_geometry(this, this); }

void Shape::set_motion(const Transform&, const Transform&) {
  throw std::invalid_argument("this shape cannot move (no motion blur for it)");
}

void AnalyticShape::set_motion(const Transform& start, const Transform& end) {
  const Bounds3 b = object_bounds();
  if (!is_finite(b.lo) || !is_finite(b.hi)) throw std::invalid_argument("an unbounded shape cannot move");
  motion_ = TransformMotion(start, end);
  to_world_ = start;
  moving_ = true;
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
  if (!moving_ && to_world_.is_identity()) return s;
  Transform scratch;
  const Transform& m = placement(ray.time, scratch);
  LocalSurface w = s;
  w.p = m.point(s.p);
  w.p_error = m.point_error(s.p, s.p_error);
  w.n = m.normal(s.n);
  w.dpdu = m.vector(s.dpdu);
  w.dpdv = m.vector(s.dpdv);
  w.dndu = m.normal(s.dndu);  // n is linear in the normal matrix, so are its derivatives
  w.dndv = m.normal(s.dndv);
  return w;
}

void AnalyticShape::fill_hit(const Ray& ray, const RawHit& raw, Hit& hit) const {
  const LocalSurface s = surface_object(to_object(ray), raw.t, raw.uv);
  Transform scratch;
  const Transform& m = placement(ray.time, scratch);
  hit.t = raw.t;
  hit.p_object = s.p;
  hit.dpdu_object = s.dpdu;
  hit.dpdv_object = s.dpdv;
  hit.p = m.point(s.p);
  hit.p_error = m.point_error(s.p, s.p_error);
  const Vec3 n = m.normal(s.n);
  hit.ng = glm::normalize(n);
  hit.ns = hit.ng;
  hit.dndu = unit_vector_derivative(n, m.normal(s.dndu));
  hit.dndv = unit_vector_derivative(n, m.normal(s.dndv));
  hit.dpdu = m.vector(s.dpdu);
  hit.dpdv = m.vector(s.dpdv);
  hit.uv = s.uv;
  hit.material = s.material;
}

}  // namespace glint
