#include "polygon_triangulation.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace glint {
namespace {

double cross(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// q inside the counter-clockwise triangle abc or on its edges.
bool in_triangle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& q) {
  return cross(a, b, q) >= 0 && cross(b, c, q) >= 0 && cross(c, a, q) >= 0;
}

// Joins a hole (clockwise) into the loop (indices into points) by a bridge from its rightmost
// vertex M to a vertex of the loop that M sees: the loop then runs ... V, M, hole..., M, V ...
void bridge_hole(std::vector<uint32_t>& loop, const std::vector<uint32_t>& hole, const std::vector<Vec2>& pts) {
  size_t mi = 0;
  for (size_t i = 1; i < hole.size(); ++i)
    if (pts[hole[i]].x > pts[hole[mi]].x) mi = i;
  const Vec2 m = pts[hole[mi]];
  // The nearest crossing of the ray from M along +x with an edge of the loop.
  double best_x = std::numeric_limits<double>::infinity();
  size_t edge = loop.size();
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec2 a = pts[loop[i]], b = pts[loop[(i + 1) % loop.size()]];
    if (std::min(a.y, b.y) > m.y || std::max(a.y, b.y) < m.y) continue;
    const double x = a.y == b.y ? std::max(a.x, b.x) : a.x + (m.y - a.y) * (b.x - a.x) / (b.y - a.y);
    if (x >= m.x && x < best_x) {
      best_x = x;
      edge = i;
    }
  }
  size_t vi;
  if (edge == loop.size()) {
    // No edge to the right (a hole outside its outline): join at the nearest vertex.
    vi = 0;
    for (size_t i = 1; i < loop.size(); ++i)
      if (glm::length(pts[loop[i]] - m) < glm::length(pts[loop[vi]] - m)) vi = i;
  } else {
    const size_t a = edge, b = (edge + 1) % loop.size();
    vi = pts[loop[a]].x > pts[loop[b]].x ? a : b;
    const Vec2 p(best_x, m.y), v = pts[loop[vi]];
    // A reflex vertex of the loop inside the triangle M, P, V would block the view: take the
    // one making the smallest angle with the ray instead.
    double best_angle = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < loop.size(); ++i) {
      const Vec2 q = pts[loop[i]];
      if (q == v) continue;
      const Vec2 prev = pts[loop[(i + loop.size() - 1) % loop.size()]], next = pts[loop[(i + 1) % loop.size()]];
      if (cross(prev, q, next) > 0) continue;  // convex
      const bool inside = cross(m, p, v) >= 0 ? in_triangle(m, p, v, q) : in_triangle(m, v, p, q);
      if (!inside) continue;
      const double angle = std::atan2(std::abs(q.y - m.y), q.x - m.x);
      if (angle < best_angle || (angle == best_angle && glm::length(q - m) < glm::length(pts[loop[vi]] - m))) {
        best_angle = angle;
        vi = i;
      }
    }
  }
  // A vertex an earlier bridge doubled appears twice: join at the copy whose corner opens toward M.
  const Vec2 v = pts[loop[vi]];
  for (size_t i = 0; i < loop.size(); ++i) {
    if (pts[loop[i]] != v) continue;
    const Vec2 prev = pts[loop[(i + loop.size() - 1) % loop.size()]], next = pts[loop[(i + 1) % loop.size()]];
    const bool left_in = cross(prev, v, m) >= 0, right_in = cross(v, next, m) >= 0;
    if (cross(prev, v, next) > 0 ? left_in && right_in : left_in || right_in) {
      vi = i;
      break;
    }
  }
  std::vector<uint32_t> joined(loop.begin(), loop.begin() + long(vi) + 1);
  for (size_t k = 0; k <= hole.size(); ++k) joined.push_back(hole[(mi + k) % hole.size()]);
  joined.push_back(loop[vi]);
  joined.insert(joined.end(), loop.begin() + long(vi) + 1, loop.end());
  loop.swap(joined);
}

}  // namespace

double signed_area2(const std::vector<Vec2>& loop) {
  double a = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec2 &p = loop[i], &q = loop[(i + 1) % loop.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return a;
}

bool inside_loop(const std::vector<Vec2>& loop, const Vec2& q) {
  bool in = false;
  for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const Vec2 &a = loop[i], &b = loop[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

std::vector<std::array<uint32_t, 3>> triangulate_polygon(const std::vector<Vec2>& outline,
                                                         const std::vector<std::vector<Vec2>>& holes) {
  std::vector<Vec2> pts(outline);
  std::vector<uint32_t> loop(outline.size());
  std::iota(loop.begin(), loop.end(), 0u);
  std::vector<std::vector<uint32_t>> hole_loops;
  for (const auto& h : holes) {
    std::vector<uint32_t> ids;
    for (const Vec2& p : h) {
      ids.push_back(uint32_t(pts.size()));
      pts.push_back(p);
    }
    if (ids.size() >= 3) hole_loops.push_back(std::move(ids));
  }
  // Rightmost holes first, so that each bridge goes to the outline or a hole already joined.
  auto max_x = [&](const std::vector<uint32_t>& h) {
    double x = -std::numeric_limits<double>::infinity();
    for (uint32_t i : h) x = std::max(x, pts[i].x);
    return x;
  };
  std::sort(hole_loops.begin(), hole_loops.end(), [&](const auto& a, const auto& b) { return max_x(a) > max_x(b); });
  for (const auto& h : hole_loops) bridge_hole(loop, h, pts);

  std::vector<std::array<uint32_t, 3>> triangles;
  while (loop.size() > 3) {
    const size_t n = loop.size();
    size_t ear = n, fallback = n;
    for (size_t i = 0; i < n && ear == n; ++i) {
      const uint32_t a = loop[(i + n - 1) % n], b = loop[i], c = loop[(i + 1) % n];
      const double turn = cross(pts[a], pts[b], pts[c]);
      if (turn <= 0) continue;  // reflex or straight
      if (fallback == n) fallback = i;
      bool empty = true;
      for (size_t k = 0; k < n && empty; ++k) {
        const uint32_t q = loop[k];
        if (q == a || q == b || q == c) continue;
        const Vec2 p = pts[q];
        if (p == pts[a] || p == pts[b] || p == pts[c]) continue;  // a bridge's twin
        empty = !in_triangle(pts[a], pts[b], pts[c], p);
      }
      if (empty) ear = i;
    }
    if (ear == n) {
      // Rounding left no clean ear: cut a convex corner, or drop a straight one.
      if (fallback == n) {
        loop.erase(loop.begin());
        continue;
      }
      ear = fallback;
    }
    triangles.push_back({loop[(ear + n - 1) % n], loop[ear], loop[(ear + 1) % n]});
    loop.erase(loop.begin() + long(ear));
  }
  if (loop.size() == 3 && cross(pts[loop[0]], pts[loop[1]], pts[loop[2]]) > 0)
    triangles.push_back({loop[0], loop[1], loop[2]});
  return triangles;
}

}  // namespace glint
