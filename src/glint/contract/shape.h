// Shapes put their geometry into the acceleration layer and turn a raw hit into a full Hit.
#pragma once

#include "glint/contract/object.h"
#include "glint/contract/params.h"
#include "glint/contract/ray.h"
#include "glint/contract/user_geometry.h"
#include "glint/math/transform.h"
#include "glint/math/transform_motion.h"

#include <memory>
#include <string>
#include <vector>

namespace glint {

class Accel;
class Material;

class Shape : public Object {
 public:
  static constexpr PluginKind kKind = PluginKind::Shape;

  virtual void build(Accel& accel) = 0;
  // Fills position (with its error bound), normals, uv and derivatives from a raw hit.
  virtual void fill_hit(const Ray& ray, const RawHit& raw, Hit& hit) const = 0;
  virtual Bounds3 bounds() const = 0;
  virtual std::string summary() const = 0;  // one line for `glint info`
  virtual size_t triangle_count() const { return 0; }
  // What a tool that exports the scene needs beyond the shape's parameters (`glint info --json
  // --geometry`): a tessellated shape's world-space triangles {"positions", "indices", "normals"
  // (when it has them)}; an instance's placements {"placements": [row-major 4x4 each], "parts":
  // [each part's geometry]}. null for analytic shapes.
  virtual Json geometry_json() const { return nullptr; }
  // Emitting shapes are lights sampled by area (kits/shading/surface_emitter.h). A shape that can
  // be sampled so prepares for it (once, before rendering) and returns true; sample_surface then
  // gives a point uniform in area over the whole surface, as a full hit (normals, uv, object-space
  // point; wo and t unset), at shutter open.
  virtual bool prepare_surface_sampling() { return false; }
  virtual double surface_area() const { return 0; }
  virtual void sample_surface(const Vec2& /*u*/, Hit& /*hit*/) const {}
  // Whether any surface of the shape transmits light (shadow rays then walk through it).
  virtual bool transparent() const;
  // Composites whose parts carry their own materials need none of their own.
  virtual bool has_part_materials() const { return false; }
  // Whether the shape moves while the shutter is open (motion blur).
  virtual bool has_motion() const { return false; }
  // Makes the shape move from `start` (its transform at shutter open) to `end` (at close), from
  // the parameter transform_end every shape has. Throws std::invalid_argument for shapes that
  // cannot move or a motion they cannot take.
  virtual void set_motion(const Transform& start, const Transform& end);

  // The parameters every shape has (transform, transform_end, material, name, shadows): the registry adds
  // them to each shape's schema, and applies the ones the factory leaves to apply_base_params.
  static std::vector<ParamSpec> base_params();
  void apply_base_params(const Params& p);

  void set_material(std::shared_ptr<const Material> m) { material_ = std::move(m); }
  const Material* material() const { return material_.get(); }
  void set_name(std::string name) { name_ = std::move(name); }
  const std::string& name() const { return name_; }
  bool casts_shadows() const { return casts_shadows_; }
  bool seen_by_camera() const { return seen_by_camera_; }
  bool seen_in_reflections() const { return seen_in_reflections_; }

 private:
  std::shared_ptr<const Material> material_;
  std::string name_;
  bool casts_shadows_ = true, seen_by_camera_ = true, seen_in_reflections_ = true;
};

// The surface of an analytic shape at a hit, in its own frame.
struct LocalSurface {
  Vec3 p{0.0};
  Vec3 p_error{0.0};
  Vec3 n{0.0};  // outward normal, any length
  Vec3 dpdu{0.0}, dpdv{0.0};
  Vec3 dndu{0.0}, dndv{0.0};  // derivatives of n as written (any length), 0 where it is constant
  Vec2 uv{0.0};
  const Material* material = nullptr;  // set by composites whose parts have their own
};

// Where a ray's line crosses the surface of a closed shape, and which way. CSG walks these.
struct Crossing {
  double t = 0.0;
  bool entering = true;  // the line goes from outside to inside
  Vec2 uv{0.0};          // what surface_object needs besides t
  int part = 0;          // for composites: which child made it
};

// A shape solved in its own frame: the ray is taken into object space (in double, so t is the
// same in both frames), and the surface comes back through the transform, normals by its inverse
// transpose. Sphere, quadric and later analytic shapes only write the object-space maths.
class AnalyticShape : public Shape, public UserGeometry {
 public:
  explicit AnalyticShape(const Transform& to_world) : to_world_(to_world) {}

  virtual Bounds3 object_bounds() const = 0;
  virtual bool intersect_object(const Ray& ray, double tmax, double& t, Vec2& uv) const = 0;
  virtual LocalSurface surface_object(const Ray& ray, double t, const Vec2& uv) const = 0;

  // Closed shapes bound a solid and can be CSG operands: they list every crossing of the ray's
  // whole line (any t, sorted by t) in object space. Open ones (disc, clipped quadric) cannot.
  virtual bool closed() const { return false; }
  virtual void crossings_object(const Ray& ray, std::vector<Crossing>& out) const;

  // The same queries for a ray in the frame the shape is placed in (the world, or a parent CSG).
  void crossings(const Ray& ray, std::vector<Crossing>& out) const;
  LocalSurface surface(const Ray& ray, double t, const Vec2& uv) const;

  void build(Accel& accel) override;
  // Over the whole shutter when the shape moves.
  Bounds3 bounds() const override;
  Bounds3 primitive_bounds(size_t) const override { return bounds(); }
  unsigned time_steps() const override { return moving_ && !motion_.rotates() ? 2 : 1; }
  Bounds3 primitive_bounds_at(size_t, unsigned step) const override;
  bool intersect(const Ray& ray, size_t, double tmax, double& t, Vec2& uv) const override;
  void fill_hit(const Ray& ray, const RawHit& raw, Hit& hit) const override;
  // At shutter open; a moving shape's placement at a ray's time is to_world(time).
  const Transform& to_world() const { return to_world_; }
  Transform to_world(double time) const { return moving_ ? motion_.at(time) : to_world_; }
  bool has_motion() const override { return moving_; }
  void set_motion(const Transform& start, const Transform& end) override;

 private:
  Ray to_object(const Ray& ray) const;
  const Transform& placement(double time, Transform& scratch) const;
  Transform to_world_;
  bool moving_ = false;
  TransformMotion motion_;
};

}  // namespace glint
