// The crossings of a clipped solid (a quadric or a polynomial surface inside its box), for CSG:
// its surface's roots, and the box where the solid reaches it. A crossing on the box carries
// kClipBoxFace as its uv, and its surface is the face the point lies on, with its outward normal.
#pragma once

#include "glint/contract/shape.h"

#include <vector>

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

// The line enters the box at t0 and leaves at t1; roots ascending; inside(t) says whether the
// solid holds the line at t. Each root where the side changes is a crossing, and the box's own
// entry and exit are crossings where the solid reaches them.
template <class Inside>
void clipped_solid_crossings(double t0, double t1, const std::vector<double>& roots, const Inside& inside,
                             std::vector<Crossing>& out) {
  bool in = inside(t0);
  if (in) out.push_back({t0, true, kClipBoxFace, 0});
  for (size_t i = 0; i < roots.size(); ++i) {
    if (!(roots[i] > t0 && roots[i] < t1)) continue;
    const double next = i + 1 < roots.size() && roots[i + 1] < t1 ? roots[i + 1] : t1;
    const bool after = inside(0.5 * (roots[i] + next));
    if (after == in) continue;
    out.push_back({roots[i], after, Vec2(0.0), 0});
    in = after;
  }
  if (in) out.push_back({t1, false, kClipBoxFace, 0});
}

}  // namespace glint
