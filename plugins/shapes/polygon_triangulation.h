// Triangles covering a polygon with holes, by ear clipping: each hole is first joined to the
// outline by a bridge to a vertex it can see (Eberly, "Triangulation by Ear Clipping", 2002),
// then ears (convex corners whose triangle holds no other corner) are cut off one by one.
#pragma once

#include "glint/math/math.h"

#include <array>
#include <vector>

namespace glint {

// outline counter-clockwise, holes clockwise, none crossing another. Returns index triples into
// the points of outline then holes, in order, each counter-clockwise.
std::vector<std::array<uint32_t, 3>> triangulate_polygon(const std::vector<Vec2>& outline,
                                                         const std::vector<std::vector<Vec2>>& holes);

// Twice the signed area: positive for a counter-clockwise loop.
double signed_area2(const std::vector<Vec2>& loop);

// Whether q lies inside the loop (even-odd).
bool inside_loop(const std::vector<Vec2>& loop, const Vec2& q);

}  // namespace glint
