// A triangle mesh shape, handed to Embree as native triangles: what the mesh, bezier_patch and
// subdiv plugins all end in. Hit points are rebuilt in double from the barycentrics; the error
// bound covers Embree's float arithmetic, so rays leaving the surface cannot hit it again.
#pragma once

#include "glint/contract/params.h"
#include "glint/contract/shape.h"
#include "glint/math/distribution.h"
#include "glint/kits/geometry/mesh_data.h"

namespace glint {

class TriangleMesh : public Shape {
 public:
  // Places data in the world; degenerate triangles are skipped with a warning, non-finite or
  // out-of-range vertices are errors at the parameter `source`. smooth: vertex normals from the
  // faces when data has none.
  TriangleMesh(const MeshData& data, const Transform& to_world, const Params& p, const char* source,
               bool smooth, std::string label = "mesh");

  void build(Accel& accel) override;
  void fill_hit(const Ray& ray, const RawHit& raw, Hit& hit) const override;
  Bounds3 bounds() const override { return bounds_; }
  size_t triangle_count() const override { return indices_.size() / 3; }
  Json geometry_json() const override;
  std::string summary() const override;
  // Motion blur: the vertices at shutter open are where `start` put them; at close, where `end`
  // puts them, with time steps in between for a mesh that turns.
  void set_motion(const Transform& start, const Transform& end) override;
  bool has_motion() const override { return !step_positions_.empty(); }
  bool prepare_surface_sampling() override;
  double surface_area() const override { return area_; }
  void sample_surface(const Vec2& u, Hit& hit) const override;

 private:
  Vec3 vertex(uint32_t i) const { return Vec3(positions_[3 * i], positions_[3 * i + 1], positions_[3 * i + 2]); }
  // At a time within segment `segment` of a moving mesh (f in [0, 1] along it); -1: at rest.
  int moving_segment_at(double time) const;
  Vec3 vertex(uint32_t i, int segment, double f) const;
  Vec3 normal(uint32_t i, int segment, double f) const;
  std::vector<Vec3> smooth_normals(const MeshData& data) const;

  std::string label_;
  std::vector<float> positions_;  // world space, float: what Embree intersects
  std::vector<uint32_t> indices_;
  std::vector<Vec3> normals_;
  std::vector<std::vector<float>> step_positions_;  // moving meshes: vertices at each time step
  std::vector<std::vector<Vec3>> step_normals_;
  std::vector<Vec2> uvs_;
  Bounds3 bounds_;
  Distribution1D triangle_by_area_;  // for sample_surface, once prepared
  double area_ = 0;
};

}  // namespace glint
