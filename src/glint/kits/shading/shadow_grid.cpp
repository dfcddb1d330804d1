#include "glint/kits/shading/shadow_grid.h"

#include "glint/math/sampling.h"

#include <vector>

namespace glint {

std::vector<ParamSpec> shadow_grid_params() {
  return {
      {"area_size", ParamType::Ints, Json::array({1, 1}),
       "POV-Ray area_light: points along area_axis1 and area_axis2; [1, 1] is a point light", Range::closed(1, 1024)},
      {"area_axis1", ParamType::Vec3, Default::vec(0, 0, 0), "First edge of the area light, centred on the position"},
      {"area_axis2", ParamType::Vec3, Default::vec(0, 0, 0), "Second edge of the area light"},
      {"adaptive", ParamType::Int, 100, "Quad-tree levels always split (POV-Ray adaptive)", Range::closed(0, 100)},
      {"jitter", ParamType::Bool, false, "Move each point within its cell (deterministic)"},
      {"circular", ParamType::Bool, false, "Stretch the grid onto the ellipse the two edges span"},
      {"orient", ParamType::Bool, false, "Turn the grid to face each shaded point (needs circular, equal edges)"},
      {"area_illumination", ParamType::Bool, false, "Shade from every point of the grid, not only its centre"},
  };
}

std::optional<ShadowGrid> shadow_grid_from(const Params& p) {
  const std::vector<int64_t> size = p.get_ints("area_size");
  if (size.size() != 2) p.fail("area_size", "must hold 2 counts, has " + std::to_string(size.size()));
  if (size[0] == 1 && size[1] == 1) {
    // A setting that would change an area light, on a point: most likely area_size forgotten.
    for (const char* name : {"area_axis1", "area_axis2"})
      if (p.get_vec3(name) != Vec3(0)) p.fail(name, "needs an area light: \"area_size\" above [1, 1]");
    for (const char* name : {"jitter", "circular", "orient", "area_illumination"})
      if (p.get_bool(name)) p.fail(name, "needs an area light: \"area_size\" above [1, 1]");
    return std::nullopt;
  }
  ShadowGrid g;
  g.size1 = int(size[0]);
  g.size2 = int(size[1]);
  g.axis1 = p.get_vec3("area_axis1");
  g.axis2 = p.get_vec3("area_axis2");
  g.adaptive = p.get_int("adaptive");
  g.jitter = p.get_bool("jitter");
  g.circular = p.get_bool("circular");
  g.orient = p.get_bool("orient");
  g.illumination = p.get_bool("area_illumination");
  if (g.orient && !g.circular) p.fail("orient", "needs \"circular\"");
  if (g.orient && std::abs(glm::length(g.axis1) - glm::length(g.axis2)) > 1e-9 * glm::length(g.axis1))
    p.fail("orient", "needs edges of equal length");
  return g;
}

namespace {

// The rotation that takes unit vector from to unit vector to (Rodrigues), applied to v; from and
// to are first put on the same side, as a grid has no front.
Vec3 turn(const Vec3& v, Vec3 from, const Vec3& to) {
  if (glm::dot(from, to) < 0) from = -from;
  const Vec3 k = glm::cross(from, to);
  const double s = glm::length(k), c = glm::dot(from, to);
  if (s < 1e-12) return v;
  const Vec3 axis = k / s;
  return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1 - c);
}

}  // namespace

Vec3 shadow_grid_point(const ShadowGrid& grid, const Vec3& center, const Vec3& p, double a, double b) {
  if (grid.circular && (a != 0 || b != 0)) {
    // Radially onto the ellipse: the square's boundary to its rim (measured on POV-Ray renders).
    const double s = std::max(std::abs(a), std::abs(b)) / std::sqrt(a * a + b * b);
    a *= s;
    b *= s;
  }
  Vec3 e1 = grid.axis1, e2 = grid.axis2;
  if (grid.orient) {
    const Vec3 normal = glm::cross(e1, e2), to_p = p - center;
    if (glm::length(normal) > 0 && glm::length(to_p) > 0) {
      e1 = turn(e1, glm::normalize(normal), glm::normalize(to_p));
      e2 = turn(e2, glm::normalize(normal), glm::normalize(to_p));
    }
  }
  return center + a * e1 + b * e2;
}

Vec3 shadow_grid_sample(const ShadowGrid& grid, const Vec3& center, const Vec3& p, const Vec2& u) {
  return shadow_grid_point(grid, center, p, grid.size1 > 1 ? u.x - 0.5 : 0.0, grid.size2 > 1 ? u.y - 0.5 : 0.0);
}

namespace {

class QuadTree {
 public:
  QuadTree(const ShadowGrid& grid, const Vec3& center, const Vec3& p, uint64_t seed,
           const std::function<Color(const Vec3&)>& transmittance)
      : grid_(grid), center_(center), p_(p), seed_(seed), transmittance_(transmittance),
        values_(size_t(grid.size1) * grid.size2), known_(values_.size(), false) {}

  Color region(int i0, int j0, int i1, int j1, int level) {
    const Color c00 = at(i0, j0), c10 = at(i1, j0), c01 = at(i0, j1), c11 = at(i1, j1);
    const bool cell = i1 - i0 <= 1 && j1 - j0 <= 1;
    if (!cell && (level < grid_.adaptive || differ(c00, c10) || differ(c01, c11) || differ(c00, c01) ||
                  differ(c10, c11))) {
      // Halves meet on the middle line when it is a grid line, and split the middle cell if not.
      const int ia = (i0 + i1) / 2, ib = (i0 + i1 + 1) / 2, ja = (j0 + j1) / 2, jb = (j0 + j1 + 1) / 2;
      return 0.25 * (region(i0, j0, ia, ja, level + 1) + region(ib, j0, i1, ja, level + 1) +
                     region(i0, jb, ia, j1, level + 1) + region(ib, jb, i1, j1, level + 1));
    }
    return 0.25 * (c00 + c10 + c01 + c11);
  }

 private:
  static bool differ(const Color& a, const Color& b) {
    return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) > 0.1;
  }

  Color at(int i, int j) {
    const size_t k = size_t(j) * grid_.size1 + i;
    if (!known_[k]) {
      values_[k] = transmittance_(point(i, j));
      known_[k] = true;
    }
    return values_[k];
  }

  // Grid point (i, j), a jittered one moved by up to half a cell along each axis.
  Vec3 point(int i, int j) const {
    double a = coordinate(i, grid_.size1), b = coordinate(j, grid_.size2);
    if (grid_.jitter) {
      const uint64_t h = hash_combine(seed_, uint64_t(j) * uint64_t(grid_.size1) + uint64_t(i));
      if (grid_.size1 > 1) a += (double(h & 0xffffffffu) * 0x1p-32 - 0.5) / (grid_.size1 - 1);
      if (grid_.size2 > 1) b += (double(h >> 32) * 0x1p-32 - 0.5) / (grid_.size2 - 1);
    }
    return shadow_grid_point(grid_, center_, p_, a, b);
  }
  static double coordinate(int i, int n) { return n > 1 ? double(i) / (n - 1) - 0.5 : 0.0; }

  const ShadowGrid& grid_;
  Vec3 center_, p_;
  uint64_t seed_;
  const std::function<Color(const Vec3&)>& transmittance_;
  std::vector<Color> values_;
  std::vector<bool> known_;
};

}  // namespace

Color shadow_grid_transmittance(const ShadowGrid& grid, const Vec3& center, const Vec3& p, uint64_t seed,
                                const std::function<Color(const Vec3&)>& transmittance) {
  QuadTree tree(grid, center, p, seed, transmittance);
  return tree.region(0, 0, grid.size1 - 1, grid.size2 - 1, 0);
}

}  // namespace glint
