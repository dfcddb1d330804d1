// An emitting shape as an area light: the lights a scene gets from shapes whose material emits
// (Material::emitted: glTF's emissive meshes, a diffuse panel with an emission). Its points are
// sampled uniformly by area over the whole surface (Shape::sample_surface) and converted to solid
// angle, so path tracing and distributed ray tracing weigh it against BSDF sampling by MIS: rays
// find it as geometry (Scene::intersect), and pdf_at gives the density the light strategy had.
// It emits photons cosine-weighted from the faces that emit.
#pragma once

#include "glint/contract/light.h"
#include "glint/contract/material.h"
#include "glint/contract/shape.h"

namespace glint {

class SurfaceEmitter final : public Light {
 public:
  // shape must be prepared for surface sampling (Shape::prepare_surface_sampling) and emit.
  explicit SurfaceEmitter(const Shape& shape);

  LightSample sample(const Vec3& p, const Vec2& u) const override;
  bool is_delta() const override { return false; }
  Vec3 position() const override;
  double pdf_at(const Vec3& p, const Hit& on_light) const override;
  bool sample_emission(const Vec2& u_position, const Vec2& u_direction, EmissionSample& out) const override;
  double power() const override { return power_; }
  const Shape* emitting_shape() const override { return &shape_; }

 private:
  Hit point(const Vec2& u) const;  // a point of the surface, uniform in area
  double sides() const { return shape_.material()->emits_from_both_faces() ? 2.0 : 1.0; }
  const Shape& shape_;
  double power_ = 0;  // estimated from a fixed set of surface points
};

}  // namespace glint
