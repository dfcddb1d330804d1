#include "bezier_tessellation.h"

#include <map>
#include <numeric>

namespace glint::bezier {
namespace {

using Curve = std::array<Vec3, 4>;

// a + t (b - a): exact at t = 0 and wherever a == b, so a collapsed boundary stays one point.
Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return a + t * (b - a); }

Vec3 de_casteljau(const Curve& c, double t) {
  const Vec3 a = lerp(c[0], c[1], t), b = lerp(c[1], c[2], t), d = lerp(c[2], c[3], t);
  return lerp(lerp(a, b, t), lerp(b, d, t), t);
}

void bernstein3(double t, double b[4]) {
  const double s = 1 - t;
  b[0] = s * s * s, b[1] = 3 * t * s * s, b[2] = 3 * t * t * s, b[3] = t * t * t;
}

void bernstein2(double t, double b[3]) {
  const double s = 1 - t;
  b[0] = s * s, b[1] = 2 * t * s, b[2] = t * t;
}

bool lexicographic_less(const Curve& a, const Curve& b) {
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k)
      if (a[i][k] != b[i][k]) return a[i][k] < b[i][k];
  return false;
}

Curve reversed(const Curve& c) { return {c[3], c[2], c[1], c[0]}; }

// The four boundary curves: u = 0 and u = 1 (rows, parameter v), v = 0 and v = 1 (columns, u).
Curve row(const Patch& p, int i) { return {p.at(i, 0), p.at(i, 1), p.at(i, 2), p.at(i, 3)}; }
Curve column(const Patch& p, int j) { return {p.at(0, j), p.at(1, j), p.at(2, j), p.at(3, j)}; }

bool collapsed(const Curve& c) { return c[0] == c[1] && c[1] == c[2] && c[2] == c[3]; }

// Point k of n along a boundary curve, evaluated on whichever direction of the curve sorts first,
// so that the two patches sharing the curve compute the same bits.
Vec3 boundary_point(const Curve& c, int k, int n) {
  if (k == 0) return c[0];
  if (k == n) return c[3];
  const Curve r = reversed(c);
  return lexicographic_less(r, c) ? de_casteljau(r, double(n - k) / n) : de_casteljau(c, double(k) / n);
}

bool usable(const Vec3& n, double scale) {
  const double len = glm::length(n);
  return std::isfinite(len) && len > 1e-10 * scale && len > 0;
}

}  // namespace

Vec3 evaluate(const Patch& patch, double u, double v) {
  Curve across;
  for (int i = 0; i < 4; ++i) across[size_t(i)] = de_casteljau(row(patch, i), v);
  return de_casteljau(across, u);
}

Derivatives derivatives(const Patch& patch, double u, double v) {
  // Differences of the net first, so that a collapsed row gives an exactly zero derivative.
  double bu3[4], bv3[4], bu2[3], bv2[3];
  bernstein3(u, bu3), bernstein3(v, bv3), bernstein2(u, bu2), bernstein2(v, bv2);
  Derivatives d{evaluate(patch, u, v), Vec3(0.0), Vec3(0.0), Vec3(0.0)};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      if (i < 3) d.du += 3 * bu2[i] * bv3[j] * (patch.at(i + 1, j) - patch.at(i, j));
      if (j < 3) d.dv += 3 * bu3[i] * bv2[j] * (patch.at(i, j + 1) - patch.at(i, j));
      if (i < 3 && j < 3)
        d.duv += 9 * bu2[i] * bv2[j] *
                 ((patch.at(i + 1, j + 1) - patch.at(i + 1, j)) - (patch.at(i, j + 1) - patch.at(i, j)));
    }
  return d;
}

Vec3 normal(const Patch& patch, double u, double v) {
  const Derivatives d = derivatives(patch, u, v);
  const double lu = glm::length(d.du), lv = glm::length(d.dv);
  Vec3 n = glm::cross(d.du, d.dv);
  if (usable(n, lu * lv)) return glm::normalize(n);
  // A boundary collapsed to a point: near u = 0, dP/dv ~ u d2P/dudv, so du x dv turns toward
  // du x duv (and the other way near u = 1); likewise for a vanishing dP/du.
  if (lv <= 1e-9 * lu) {
    n = (u < 0.5 ? 1.0 : -1.0) * glm::cross(d.du, d.duv);
    if (usable(n, lu * glm::length(d.duv))) return glm::normalize(n);
  } else if (lu <= 1e-9 * lv) {
    n = (v < 0.5 ? 1.0 : -1.0) * glm::cross(d.duv, d.dv);
    if (usable(n, lv * glm::length(d.duv))) return glm::normalize(n);
  }
  // Anything else (a cusp, a fold): the normal a hair inside the patch.
  const double du = 1e-4 * (0.5 - u), dv = 1e-4 * (0.5 - v);
  const Derivatives inside = derivatives(patch, u + du, v + dv);
  n = glm::cross(inside.du, inside.dv);
  if (usable(n, glm::length(inside.du) * glm::length(inside.dv))) return glm::normalize(n);
  return Vec3(0.0);
}

CurvatureBound curvature_bound(const Patch& p) {
  CurvatureBound c;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      if (i < 2) c.uu = std::max(c.uu, glm::length(p.at(i + 2, j) - 2.0 * p.at(i + 1, j) + p.at(i, j)));
      if (j < 2) c.vv = std::max(c.vv, glm::length(p.at(i, j + 2) - 2.0 * p.at(i, j + 1) + p.at(i, j)));
      if (i < 3 && j < 3)
        c.uv = std::max(c.uv, glm::length(p.at(i + 1, j + 1) - p.at(i + 1, j) - p.at(i, j + 1) + p.at(i, j)));
    }
  c.uu *= 6, c.vv *= 6, c.uv *= 9;
  return c;
}

double chord_error_bound(const CurvatureBound& c, int nu, int nv) {
  const double h = 1.0 / nu, k = 1.0 / nv;
  return c.uu * h * h / 8 + c.vv * k * k / 8 + c.uv * h * k / 4;
}

Steps steps_for_tolerance(const CurvatureBound& c, double tolerance, int max_steps) {
  // Start where each direction alone would meet half the tolerance, then add a step where it
  // lowers the bound most until the whole bound fits.
  auto alone = [&](double second) {
    const double n = std::ceil(std::sqrt(second / (4 * tolerance)));
    return int(std::clamp(std::isfinite(n) ? n : double(max_steps), 1.0, double(max_steps)));
  };
  Steps s{alone(c.uu), alone(c.vv)};
  while (chord_error_bound(c, s.u, s.v) > tolerance && (s.u < max_steps || s.v < max_steps)) {
    const double more_u = s.u < max_steps ? chord_error_bound(c, s.u + 1, s.v) : kInfinity;
    const double more_v = s.v < max_steps ? chord_error_bound(c, s.u, s.v + 1) : kInfinity;
    (more_u <= more_v ? s.u : s.v) += 1;
  }
  return s;
}

void match_shared_edges(const std::vector<Patch>& patches, std::vector<Steps>& steps) {
  // Union-find over (patch, direction): node 2p counts steps in u, 2p + 1 in v.
  std::vector<size_t> parent(2 * patches.size());
  std::iota(parent.begin(), parent.end(), size_t(0));
  auto find = [&](size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::map<std::array<double, 12>, size_t> first_with_edge;
  auto tie = [&](const Curve& c, size_t node) {
    if (collapsed(c)) return;  // a point: nothing to match
    const Curve r = reversed(c), key_curve = lexicographic_less(r, c) ? r : c;
    std::array<double, 12> key;
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 3; ++k) key[size_t(3 * i + k)] = key_curve[size_t(i)][k];
    const auto [it, inserted] = first_with_edge.emplace(key, node);
    if (!inserted) parent[find(node)] = find(it->second);
  };
  for (size_t p = 0; p < patches.size(); ++p) {
    tie(row(patches[p], 0), 2 * p + 1), tie(row(patches[p], 3), 2 * p + 1);
    tie(column(patches[p], 0), 2 * p), tie(column(patches[p], 3), 2 * p);
  }
  std::vector<int> largest(parent.size(), 1);
  auto count = [&](size_t node) -> int& { return node % 2 ? steps[node / 2].v : steps[node / 2].u; };
  for (size_t n = 0; n < parent.size(); ++n) largest[find(n)] = std::max(largest[find(n)], count(n));
  for (size_t n = 0; n < parent.size(); ++n) count(n) = largest[find(n)];
}

MeshData tessellate(const std::vector<Patch>& patches, const std::vector<Steps>& steps) {
  MeshData mesh;
  for (size_t p = 0; p < patches.size(); ++p) {
    const Patch& patch = patches[p];
    const int nu = steps[p].u, nv = steps[p].v;
    const uint32_t base = uint32_t(mesh.positions.size());
    const Curve u0 = row(patch, 0), u1 = row(patch, 3), v0 = column(patch, 0), v1 = column(patch, 3);
    for (int a = 0; a <= nu; ++a)
      for (int b = 0; b <= nv; ++b) {
        const double u = double(a) / nu, v = double(b) / nv;
        Vec3 position;
        if (a == 0) position = boundary_point(u0, b, nv);
        else if (a == nu) position = boundary_point(u1, b, nv);
        else if (b == 0) position = boundary_point(v0, a, nu);
        else if (b == nv) position = boundary_point(v1, a, nu);
        else position = evaluate(patch, u, v);
        mesh.positions.push_back(position);
        mesh.normals.push_back(normal(patch, u, v));
        mesh.uvs.emplace_back(u, v);
      }
    auto index = [&](int a, int b) { return base + uint32_t(a * (nv + 1) + b); };
    auto add = [&](uint32_t i, uint32_t j, uint32_t k) {
      const Vec3 &x = mesh.positions[i], &y = mesh.positions[j], &z = mesh.positions[k];
      if (x == y || y == z || z == x) return;  // on a collapsed boundary
      mesh.indices.insert(mesh.indices.end(), {i, j, k});
    };
    for (int a = 0; a < nu; ++a)
      for (int b = 0; b < nv; ++b) {
        add(index(a, b), index(a + 1, b + 1), index(a, b + 1));
        add(index(a, b), index(a + 1, b), index(a + 1, b + 1));
      }
  }
  return mesh;
}

}  // namespace glint::bezier
