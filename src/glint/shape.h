// Shapes put their geometry into the acceleration layer and turn a raw hit into a full Hit.
#pragma once

#include "glint/accel.h"
#include "glint/object.h"
#include "glint/ray.h"
#include "glint/transform.h"

#include <memory>
#include <string>

namespace glint {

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

  // Set by the scene builder from the parameters every shape has.
  void set_material(std::shared_ptr<const Material> m) { material_ = std::move(m); }
  const Material* material() const { return material_.get(); }
  void set_name(std::string name) { name_ = std::move(name); }
  const std::string& name() const { return name_; }

 private:
  std::shared_ptr<const Material> material_;
  std::string name_;
};

// The surface of an analytic shape at a hit, in its own frame.
struct LocalSurface {
  Vec3 p{0.0};
  Vec3 p_error{0.0};
  Vec3 n{0.0};  // outward normal, any length
  Vec3 dpdu{0.0}, dpdv{0.0};
  Vec2 uv{0.0};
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

  void build(Accel& accel) override { accel.add_user_geometry(this, this); }
  Bounds3 bounds() const override { return to_world_.bounds(object_bounds()); }
  Bounds3 primitive_bounds(size_t) const override { return bounds(); }
  bool intersect(const Ray& ray, size_t, double tmax, double& t, Vec2& uv) const override;
  void fill_hit(const Ray& ray, const RawHit& raw, Hit& hit) const override;
  const Transform& to_world() const { return to_world_; }

 private:
  Ray to_object(const Ray& ray) const;
  Transform to_world_;
};

}  // namespace glint
