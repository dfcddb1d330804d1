// The acceleration layer. Every Embree call in glint lives in accel.cpp, so that moving from
// Embree 3 to Embree 4 touches that file alone. Embree traverses in float; analytic shapes get the
// double-precision ray through the intersection context and solve their roots in double.
#pragma once

#include "glint/contract/user_geometry.h"
#include "glint/math/transform.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace glint {

class Accel {
 public:
  Accel();
  ~Accel();
  Accel(const Accel&) = delete;
  Accel& operator=(const Accel&) = delete;

  // positions: x,y,z per vertex plus one float of padding Embree may read past the end; the
  // buffers are shared, not copied, and must outlive the Accel.
  unsigned add_triangles(const std::vector<float>& positions, size_t vertex_count,
                         const std::vector<uint32_t>& indices, const Shape* owner);
  // A moving mesh: one position buffer per evenly spaced shutter time (two or more, each padded
  // as above); Embree interpolates vertices linearly between them.
  unsigned add_moving_triangles(const std::vector<std::vector<float>>& positions, size_t vertex_count,
                                const std::vector<uint32_t>& indices, const Shape* owner);
  unsigned add_user_geometry(const UserGeometry* geometry, const Shape* owner);
  // Places a committed prototype (another Accel) by to_world; hits report owner and placement.
  // Instances hold references, not copies (thousands cost little more memory than one), so
  // prototype and to_world must outlive this Accel.
  unsigned add_instance(const Accel& prototype, const Transform& to_world, const Shape* owner, unsigned placement);
  void commit();

  // shadow: only the shapes that cast shadows (Shape::casts_shadows), as occluded() sees them.
  bool intersect(const Ray& ray, RawHit& hit, bool shadow = false) const;
  bool occluded(const Ray& ray) const;
  const Shape* shape(unsigned geometry) const { return owners_[geometry]; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<const Shape*> owners_;
};

// Embree's version and CPU dispatch, for `glint info` and the benchmark.
std::string embree_description();
// Sets the floating-point modes Embree is fastest with (flush denormals) on this thread.
void enable_fast_float_mode();

}  // namespace glint
