// POV-Ray's lathe (docs/povray_import.md): a curve in the x-y plane (x the radius) turned about
// the y axis, as a smooth triangle mesh. The splines, as POV-Ray's renders show them (a lathe's
// silhouette is its curve; each agrees with these to the pixel, 0.003 of a unit at 1200 pixels for
// 6):
// - linear: straight segments from point to point;
// - quadratic: from P[i] to P[i+1] the parabola through P[i-1], P[i] and P[i+1];
// - cubic: Catmull-Rom, from P[i] to P[i+1] with tangents (P[i+1] - P[i-1]) / 2, the first and
//   last points only steering;
// - bezier: four points a segment, as the prism's.
// Each segment keeps its own vertices, so a linear lathe's cones meet at a crease as POV-Ray's do.
#include "glint/frontend/pov/pov_parser.h"

#include <algorithm>
#include <cmath>

namespace glint::pov {
namespace {

constexpr int kCurveSteps = 32;   // along a curved segment
constexpr int kTurnSteps = 256;  // around the axis: a radial error of 7.5e-5 of the radius
constexpr size_t kMaxVertices = 20000000;  // past this a lathe is refused, not a memory exhaustion

struct Sample {
  Vec2 p, tangent;  // (radius, height) and d/dt
};

bool inside_curve(const std::vector<Vec2>& loop, const Vec2& q) {
  bool in = false;
  for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const Vec2 a = loop[i], b = loop[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

}  // namespace

// At the token after `lathe {`, up to its modifiers.
void Parser::lathe_body(Object& o) {
  std::string spline = "linear";
  for (const char* s : {"linear", "quadratic", "cubic", "bezier"})
    if (accept_word((std::string(s) + "_spline").c_str())) spline = s;
  const Token at = peek();
  const double n = float_expr();
  if (n != std::floor(n) || n < 2 || n > 1e6) fail_at(at, "a lathe needs a whole number of points, at least 2");
  std::vector<Vec2> p;
  for (int i = 0; i < int(n); ++i) {
    comma();
    const auto v = vector_n(2);
    p.emplace_back(v[0], v[1]);
  }
  if (peek().is_word("sturm")) next();
  const size_t need = spline == "linear" ? 2 : spline == "quadratic" ? 3 : 4;
  if (p.size() < need) fail_at(at, "a " + spline + "_spline lathe needs at least " + std::to_string(need) + " points");
  if (spline == "bezier" && p.size() % 4) fail_at(at, "a bezier_spline lathe needs four points a segment");

  // The curve as segments of samples.
  std::vector<std::vector<Sample>> segments;
  auto add_segment = [&](auto&& point, auto&& tangent, int steps) {
    std::vector<Sample> s;
    for (int k = 0; k <= steps; ++k) {
      const double t = double(k) / steps;
      s.push_back({point(t), tangent(t)});
    }
    segments.push_back(s);
  };
  if (spline == "linear") {
    for (size_t i = 0; i + 1 < p.size(); ++i) {
      const Vec2 a = p[i], d = p[i + 1] - p[i];
      if (d == Vec2(0.0)) continue;
      // Rows about as far apart as the columns: glint's shading of a long thin triangle shows a
      // crease across it.
      const double column = 2 * kPi * std::max({std::abs(a.x), std::abs(p[i + 1].x), 1e-9}) / kTurnSteps;
      const int steps = int(std::clamp(std::ceil(glm::length(d) / column), 1.0, 64.0));
      add_segment([&](double t) { return a + t * d; }, [&](double) { return d; }, steps);
    }
  } else if (spline == "quadratic") {
    for (size_t i = 1; i + 1 < p.size(); ++i) {
      const Vec2 b = 0.5 * (p[i + 1] - p[i - 1]), c = 0.5 * (p[i - 1] - 2.0 * p[i] + p[i + 1]), a = p[i];
      add_segment([&](double t) { return a + t * b + t * t * c; }, [&](double t) { return b + 2 * t * c; }, kCurveSteps);
    }
  } else if (spline == "cubic") {
    for (size_t i = 1; i + 2 < p.size(); ++i) {
      const Vec2 p1 = p[i], p2 = p[i + 1], m1 = 0.5 * (p[i + 1] - p[i - 1]), m2 = 0.5 * (p[i + 2] - p[i]);
      add_segment(
          [&](double t) {
            const double t2 = t * t, t3 = t2 * t;
            return (2 * t3 - 3 * t2 + 1) * p1 + (t3 - 2 * t2 + t) * m1 + (-2 * t3 + 3 * t2) * p2 + (t3 - t2) * m2;
          },
          [&](double t) {
            const double t2 = t * t;
            return (6 * t2 - 6 * t) * p1 + (3 * t2 - 4 * t + 1) * m1 + (-6 * t2 + 6 * t) * p2 + (3 * t2 - 2 * t) * m2;
          },
          kCurveSteps);
    }
  } else {
    for (size_t i = 0; i + 3 < p.size(); i += 4) {
      const Vec2 p0 = p[i], p1 = p[i + 1], p2 = p[i + 2], p3 = p[i + 3];
      add_segment(
          [&](double t) {
            const double u = 1 - t;
            return u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3;
          },
          [&](double t) {
            const double u = 1 - t;
            Vec2 d = 3 * u * u * (p1 - p0) + 6 * u * t * (p2 - p1) + 3 * t * t * (p3 - p2);
            return d == Vec2(0.0) ? p3 - p0 : d;  // a control point on its end point
          },
          kCurveSteps);
    }
  }
  if (segments.empty()) fail_at(at, "the lathe's points make no curve");
  size_t rows = 0;
  for (const auto& s : segments) rows += s.size();
  if (rows * kTurnSteps > kMaxVertices)
    fail_at(at, "the lathe would need more than " + std::to_string(kMaxVertices / 1000000) + " million vertices");

  // Which side of the curve is outside: away from the region the curve encloses, closed by the
  // chord from its end back to its start (on the axis for a curve that starts and ends there,
  // as a solid lathe's does).
  std::vector<Vec2> polyline;
  for (const auto& s : segments)
    for (const Sample& q : s) polyline.push_back(q.p);
  auto outward = [&](const Sample& q) {
    Vec2 left(-q.tangent.y, q.tangent.x);
    if (glm::length(left) == 0) return Vec2(1, 0);
    left = glm::normalize(left);
    const double step = 1e-6 * (1 + glm::length(q.p));
    return inside_curve(polyline, q.p + step * left) ? -left : left;
  };

  o.type = "mesh";
  Json positions = Json::array(), normals = Json::array(), indices = Json::array();
  for (const auto& s : segments) {
    const size_t base = positions.size() / 3;
    for (const Sample& q : s) {
      const Vec2 out = outward(q);
      for (int k = 0; k < kTurnSteps; ++k) {
        const double phi = 2 * kPi * k / kTurnSteps, c = std::cos(phi), sn = std::sin(phi);
        for (const double v : {q.p.x * c, q.p.y, q.p.x * sn}) positions.push_back(v);
        for (const double v : {out.x * c, out.y, out.x * sn}) normals.push_back(v);
      }
    }
    // Each quad between rows j and j + 1 and columns k and k + 1: a b c and a c d, with b a step
    // around the axis from a and c a step along the curve from b, face the curve's left
    // (-along.y, along.x) in the (radius, height) plane. They are wound to face into the solid
    // here: the mirror into glint's space turns every winding round, so they face out there (as
    // the prism's).
    for (size_t j = 0; j + 1 < s.size(); ++j) {
      const Vec2 out = outward(s[j]), along = s[j + 1].p - s[j].p;
      const bool flip = along.x * out.y - along.y * out.x > 0;  // the left is outside
      for (int k = 0; k < kTurnSteps; ++k) {
        const size_t k1 = size_t((k + 1) % kTurnSteps);
        const size_t a = base + j * kTurnSteps + size_t(k), b = base + j * kTurnSteps + k1,
                     c = base + (j + 1) * kTurnSteps + k1, d = base + (j + 1) * kTurnSteps + size_t(k);
        const bool axis_j = s[j].p.x == 0, axis_j1 = s[j + 1].p.x == 0;  // a row on the axis: one point
        if (!axis_j) for (const size_t v : {a, flip ? c : b, flip ? b : c}) indices.push_back(v);
        if (!axis_j1) for (const size_t v : {a, flip ? d : c, flip ? c : d}) indices.push_back(v);
      }
    }
  }
  o.params["positions"] = positions;
  o.params["normals"] = normals;
  o.params["indices"] = indices;
  o.params["smooth"] = true;
}

}  // namespace glint::pov
