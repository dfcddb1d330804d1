// POV-Ray's prism (docs/povray_import.md): closed curves in the x-z plane swept along y, as flat
// pieces glint already has. The caps are polygons of all the loops, filled by the even-odd rule
// as POV-Ray fills its sub-prisms;
// the walls are a mesh; every face looks out of the solid, so that a clear prism refracts.
// Linear splines give exactly flat walls, swept straight or conically (toward the origin);
// Bezier splines are cut into kBezierSteps pieces a segment, with the curve's own normals.
#include "glint/frontend/pov/pov_parser.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace glint::pov {

namespace {

using Loop = std::vector<Vec2>;  // (x, z)
constexpr int kBezierSteps = 32;

bool inside_loop(const Loop& loop, const Vec2& q) {
  bool in = false;
  for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const Vec2 a = loop[i], b = loop[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

double area(const Loop& loop) {
  double s = 0;
  for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) s += loop[j].x * loop[i].y - loop[i].x * loop[j].y;
  return 0.5 * s;
}

// Inside the prism's cross-section: inside an odd number of its loops.
bool inside_region(const std::vector<Loop>& loops, const Vec2& q) {
  int count = 0;
  for (const Loop& l : loops) count += inside_loop(l, q);
  return count % 2 == 1;
}

}  // namespace

// At the token after `prism {`, up to its modifiers.
void Parser::prism_body(Object& o) {
  std::string sweep = "linear";
  bool bezier = false;
  for (;;) {
    const Token& t = peek();
    if (t.is_word("linear_spline") || t.is_word("bezier_spline")) {
      bezier = next().text == "bezier_spline";
    } else if (t.is_word("quadratic_spline") || t.is_word("cubic_spline")) {
      unsupported("a prism of " + t.text + "s");
    } else if (t.is_word("linear_sweep") || t.is_word("conic_sweep")) {
      sweep = next().text == "conic_sweep" ? "conic" : "linear";
    } else {
      break;
    }
  }
  const double h1 = float_expr();
  comma();
  const double h2 = float_expr();
  comma();
  const double n = float_expr();
  if (n < 3 || n > 1e6 || n != std::floor(n)) fail("a prism needs a whole number of points, at least 3");
  std::vector<Vec2> points;
  for (int i = 0; i < int(n); ++i) {
    comma();
    const auto v = vector_n(2);
    points.emplace_back(v[0], v[1]);
  }
  bool open = false;
  if (peek().is_word("open")) next(), open = true;
  if (peek().is_word("sturm")) next();
  // Sub-prisms close where their first point comes again; a last one left open is closed. A
  // Bezier loop keeps each point's tangent, for the walls' normals.
  std::vector<Loop> loops, tangents;
  Loop cur, cur_tangents;
  if (!bezier) {
    for (const Vec2& q : points) {
      if (cur.size() >= 3 && q == cur.front()) {
        loops.push_back(cur);
        cur.clear();
        continue;
      }
      if (cur.empty() || q != cur.back()) cur.push_back(q);
    }
  } else {
    if (points.size() % 4) fail("a bezier_spline prism needs four points a segment, not " + std::to_string(points.size()));
    Vec2 start(0.0);
    for (size_t i = 0; i < points.size(); i += 4) {
      const Vec2 p0 = points[i], p1 = points[i + 1], p2 = points[i + 2], p3 = points[i + 3];
      if (cur.empty()) start = p0;
      for (int k = 0; k < kBezierSteps; ++k) {
        const double t = double(k) / kBezierSteps, u = 1 - t;
        cur.push_back(u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3);
        Vec2 d = 3 * u * u * (p1 - p0) + 6 * u * t * (p2 - p1) + 3 * t * t * (p3 - p2);
        if (glm::length(d) == 0) d = p3 - p0;  // a control point on its end point
        cur_tangents.push_back(d);
      }
      if (p3 == start) {
        loops.push_back(cur);
        tangents.push_back(cur_tangents);
        cur.clear();
        cur_tangents.clear();
      }
    }
  }
  if (cur.size() >= 3) loops.push_back(cur), tangents.push_back(cur_tangents);
  for (size_t i = loops.size(); i-- > 0;)
    if (std::abs(area(loops[i])) == 0) {
      loops.erase(loops.begin() + long(i));
      if (bezier) tangents.erase(tangents.begin() + long(i));
    }
  if (loops.empty()) fail("the prism's points enclose no area");

  // A point of the cross-section at height h: the curve itself, or scaled by h toward the axis.
  auto at = [&](const Vec2& q, double h) {
    const double s = sweep == "conic" ? h : 1.0;
    return Vec3(q.x * s, h, q.y * s);
  };
  o.type = "union";
  o.where = here();
  // Walls: each edge a quad, its two triangles wound to face out of the solid (the side of the
  // edge whose nearby points lie outside the cross-section).
  auto walls = std::make_shared<Object>();
  walls->type = "mesh";
  walls->where = o.where;
  Json positions = Json::array(), indices = Json::array(), normals = Json::array();
  for (size_t li = 0; li < loops.size(); ++li) {
    const Loop& l = loops[li];
    for (size_t i = 0; i < l.size(); ++i) {
      const size_t next_i = (i + 1) % l.size();
      const Vec2 a = l[i], b = l[next_i];
      const Vec2 mid = 0.5 * (a + b), left(-(b - a).y, (b - a).x);
      const double step = 1e-6 * std::max(1.0, glm::length(b - a));
      const bool left_out = !inside_region(loops, mid + step * glm::normalize(left));
      if (bezier) {
        // The surface's normal at a curve point q with tangent d: d x up for a straight sweep,
        // tilted by the cone for a conic one (the cross product of its two tangents, over h);
        // turned to the outside of the solid.
        auto normal = [&](const Vec2& q, const Vec2& d) {
          Vec3 n(-d.y, sweep == "conic" ? d.y * q.x - d.x * q.y : 0.0, d.x);
          if ((n.x * left.x + n.z * left.y > 0) != left_out) n = -n;
          return glm::normalize(n);
        };
        const Vec3 na = normal(a, tangents[li][i]), nb = normal(b, tangents[li][next_i]);
        for (const Vec3& v : {na, nb, nb, na}) normals.push_back(v.x), normals.push_back(v.y), normals.push_back(v.z);
      }
      const Vec3 quad[4] = {at(a, h1), at(b, h1), at(b, h2), at(a, h2)};
      // The triangles a1 b1 b2 and a1 b2 a2 face the edge's left, (-dz, dx), when h2 > h1. They
      // are wound to face into the solid here: the mirror into glint's space (z -> -z) turns
      // every winding round, so they face out there.
      const bool flip = left_out == (h2 > h1);
      const size_t base = positions.size() / 3;
      for (const Vec3& v : quad) positions.push_back(v.x), positions.push_back(v.y), positions.push_back(v.z);
      for (const std::array<size_t, 3>& t : {std::array<size_t, 3>{0, 1, 2}, std::array<size_t, 3>{0, 2, 3}}) {
        if (quad[t[0]] == quad[t[1]] || quad[t[1]] == quad[t[2]] || quad[t[0]] == quad[t[2]]) continue;  // a conic apex
        for (const size_t k : {t[0], flip ? t[2] : t[1], flip ? t[1] : t[2]}) indices.push_back(base + k);
      }
    }
  }
  walls->params["positions"] = positions;
  walls->params["indices"] = indices;
  if (bezier) {
    walls->params["normals"] = normals;
    walls->params["smooth"] = true;
  }
  o.children.push_back(walls);
  if (open) return;
  // Caps: one polygon of every loop, which glint's polygon fills by the even-odd rule, as POV-Ray
  // fills its sub-prisms (overlapping ones included); the first loop gives its facing.
  for (const double h : {h1, h2}) {
    if (sweep == "conic" && h == 0) continue;  // the apex: no cap
    // A polygon faces the way its points turn: a loop counter-clockwise in (x, z) faces -y.
    // In glint's space (after the mirror, which turns windings round) the upper cap must face
    // up and the lower down, or light passing through would enter where it leaves.
    const bool upper = h == std::max(h1, h2);
    auto add = [&](const Loop& loop, Json& out) {
      Loop l = loop;
      if ((area(l) > 0) != upper) std::reverse(l.begin(), l.end());
      for (const Vec2& q : l) {
        const Vec3 v = at(q, h);
        out.push_back(v.x), out.push_back(v.y), out.push_back(v.z);
      }
    };
    auto cap = std::make_shared<Object>();
    cap->type = "polygon";
    cap->where = o.where;
    Json outline = Json::array(), holes = Json::array(), sizes = Json::array();
    add(loops[0], outline);
    for (size_t j = 1; j < loops.size(); ++j) {
      add(loops[j], holes);
      sizes.push_back(loops[j].size());
    }
    cap->params["points"] = outline;
    if (!sizes.empty()) {
      cap->params["holes"] = holes;
      cap->params["hole_sizes"] = sizes;
    }
    o.children.push_back(cap);
  }
}

}  // namespace glint::pov
