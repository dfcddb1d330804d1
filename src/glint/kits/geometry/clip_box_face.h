// Where a clipped solid (a quadric or a polynomial surface inside its box) meets its box: the
// crossing CSG sees there carries kClipBoxFace as its uv, and the surface is the box face the
// point lies on, with that face's outward normal.
#pragma once

#include "glint/contract/shape.h"

namespace glint {

inline constexpr Vec2 kClipBoxFace{-1.0, -1.0};

inline LocalSurface clip_box_face(const Bounds3& box, const Ray& ray, double t) {
  LocalSurface s;
  s.p = ray.at(t);
  int axis = 0;
  double best = kInfinity, side = 1;
  for (int a = 0; a < 3; ++a)
    for (const double bound : {box.lo[a], box.hi[a]}) {
      const double gap = std::abs(s.p[a] - bound) / (box.hi[a] - box.lo[a]);
      if (gap < best) best = gap, axis = a, side = bound == box.lo[a] ? -1.0 : 1.0;
    }
  s.n = Vec3(0.0);
  s.n[axis] = side;
  s.p[axis] = side < 0 ? box.lo[axis] : box.hi[axis];
  s.p_error = double_gamma(4) * (glm::abs(ray.origin) + glm::abs(s.p));
  orthonormal_basis(s.n, s.dpdu, s.dpdv);
  return s;
}

}  // namespace glint
