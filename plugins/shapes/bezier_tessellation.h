// Bicubic Bezier patches and their tessellation into a watertight triangle mesh whose distance
// to the true surface is bounded. Shared by the bezier_patch plugin and its tests.
#pragma once

#include "glint/kits/geometry/mesh_data.h"

#include <array>
#include <vector>

namespace glint::bezier {

// 16 control points, row-major as POV-Ray's bicubic_patch lists them: P(u, v) =
// sum_i sum_j B_i(u) B_j(v) points[4 i + j], so u runs across rows and v along a row.
struct Patch {
  std::array<Vec3, 16> points;
  const Vec3& at(int i, int j) const { return points[size_t(4 * i + j)]; }
};

struct Derivatives {
  Vec3 p, du, dv, duv;
};

Vec3 evaluate(const Patch& patch, double u, double v);
Derivatives derivatives(const Patch& patch, double u, double v);
// The unit shading normal du x dv; where that vanishes (a boundary collapsed to a point, as at
// the teapot's lid and bottom) the limit of the normalised cross product from inside the patch.
// Zero, never NaN, where no direction can be found.
Vec3 normal(const Patch& patch, double u, double v);

// Bounds of |d2P/du2|, |d2P/dv2| and |d2P/dudv| over the patch: 6, 6 and 9 times the largest
// second (and mixed) difference of the control net.
struct CurvatureBound {
  double uu = 0, vv = 0, uv = 0;
};
CurvatureBound curvature_bound(const Patch& patch);

// The largest distance between the surface and its linear interpolation on a grid of nu x nv
// cells split into triangles: Taylor's remainder at each vertex of a triangle with legs h = 1/nu
// and k = 1/nv, with the variance of a coordinate over a triangle at most h^2/4, gives
// h^2/8 |Puu| + k^2/8 |Pvv| + h k/4 |Puv|.
double chord_error_bound(const CurvatureBound& c, int nu, int nv);

struct Steps {
  int u = 1, v = 1;
};

// The fewest steps whose chord_error_bound is at most tolerance (clamped to [1, max_steps]).
Steps steps_for_tolerance(const CurvatureBound& c, double tolerance, int max_steps);

// Makes patches that share a boundary curve (the same four control points, either way round) use
// the same number of steps along it: every shared edge then has the same vertices on both sides.
// Each direction of each patch takes the largest count of the patches it is tied to.
void match_shared_edges(const std::vector<Patch>& patches, std::vector<Steps>& steps);

// A uniform grid per patch: vertices on the surface (boundary vertices evaluated from their
// boundary curve in one canonical direction, so shared edges agree bit for bit), normals from
// normal(), uv the patch parameters. Triangles that two coincident vertices make degenerate (at
// collapsed boundaries) are left out. Each quad is split along its (u0, v0)-(u1, v1) diagonal,
// as POV-Ray's bicubic_patch does, and wound so that its face normal follows du x dv.
MeshData tessellate(const std::vector<Patch>& patches, const std::vector<Steps>& steps);

}  // namespace glint::bezier
