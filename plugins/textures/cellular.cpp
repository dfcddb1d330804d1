// POV-Ray's cell patterns (its documentation, section 3.4.7.2). Both place one random value, and
// crackle one random point, in every unit cube, from a hash of the cube's integer corner:
// - cells: the cube's value, in [0, 1).
// - crackle: form . (d1, d2, d3), the distances to the three nearest points in the chosen
//   metric, (sum |dx|^m + |offset|^m)^(1/m), offset a fourth coordinate that keeps distances
//   from 0; form <-1, 1, 0> is 0 on the Voronoi walls. The value saturates at 0 and 1, where
//   POV-Ray's does (its renders show no wrap). With solid, the noise at the nearest point
//   instead, the same over its whole cell: POV-Ray's solid cells spread as its noise does
//   (standard deviation 0.12 where a uniform value's is 0.29), not uniformly.
// The points are glint's own, so the patterns match POV-Ray's in distribution, not point by point.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/solid_pattern.h"

#include <cstdint>

namespace glint {
namespace {

uint64_t mix(uint64_t h) {  // a 64-bit finaliser: every input bit moves every output bit
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  return h ^ (h >> 33);
}

uint64_t cube_hash(int64_t x, int64_t y, int64_t z) {
  return mix(uint64_t(x) * 0x9E3779B97F4A7C15ull ^ mix(uint64_t(y) * 0xC2B2AE3D27D4EB4Full ^ mix(uint64_t(z))));
}

double unit(uint64_t h) { return double(h >> 11) * 0x1.0p-53; }  // [0, 1)

// The cube's value and its point's place inside it, each from its own bits of the hash.
struct Cube {
  double value;
  Vec3 point;
};
Cube cube_at(int64_t x, int64_t y, int64_t z) {
  const uint64_t h = cube_hash(x, y, z);
  return {unit(h), Vec3(x, y, z) + Vec3(unit(mix(h + 1)), unit(mix(h + 2)), unit(mix(h + 3)))};
}

Vec3 floor_of(const Vec3& q) { return glm::floor(q); }

class Cells final : public SolidPattern {
 public:
  explicit Cells(const Params& p) : SolidPattern(p), warp_(get_turbulence_warp(p)) {}

 private:
  double value(const Vec3& q) const override {
    const Vec3 c = floor_of(warp_(q));
    return cube_at(int64_t(c.x), int64_t(c.y), int64_t(c.z)).value;
  }

  TurbulenceWarp warp_;
};

class Crackle final : public SolidPattern {
 public:
  explicit Crackle(const Params& p)
      : SolidPattern(p), form_(p.get_vec3("form")), metric_(p.get_float("metric")),
        offset_(std::abs(p.get_float("offset"))), solid_(p.get_bool("solid")), warp_(get_turbulence_warp(p)) {}

 private:
  double distance(const Vec3& d) const {
    if (metric_ == 2) return std::sqrt(glm::dot(d, d) + offset_ * offset_);
    if (metric_ == 1) return std::abs(d.x) + std::abs(d.y) + std::abs(d.z) + offset_;
    const Vec3 a = glm::abs(d);
    return std::pow(std::pow(a.x, metric_) + std::pow(a.y, metric_) + std::pow(a.z, metric_) +
                        std::pow(offset_, metric_),
                    1 / metric_);
  }

  double value(const Vec3& point) const override {
    const Vec3 q = warp_(point);
    const Vec3 c = floor_of(q);
    // The three nearest points among the 27 cubes around q's: a point farther away than a
    // neighbouring cube's is closer than any beyond it in all but vanishingly rare layouts.
    double d[3] = {kInfinity, kInfinity, kInfinity};
    Vec3 nearest{0.0};
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Cube cube = cube_at(int64_t(c.x) + dx, int64_t(c.y) + dy, int64_t(c.z) + dz);
          const double r = distance(cube.point - q);
          if (r < d[0]) {
            d[2] = d[1], d[1] = d[0], d[0] = r;
            nearest = cube.point;
          } else if (r < d[1]) {
            d[2] = d[1], d[1] = r;
          } else if (r < d[2]) {
            d[2] = r;
          }
        }
    if (solid_) return pov_noise(nearest);
    return std::clamp(form_.x * d[0] + form_.y * d[1] + form_.z * d[2], 0.0, 1.0);
  }

  Vec3 form_;
  double metric_, offset_;
  bool solid_;
  TurbulenceWarp warp_;
};

std::vector<ParamSpec> with_warp(std::vector<ParamSpec> own) {
  for (const ParamSpec& s : turbulence_warp_params("How far turbulence moves the point first (POV-Ray's turbulence)"))
    own.push_back(s);
  return own;
}

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(Schema{"texture", "cells", "POV-Ray's cells: a random value in [0, 1) for every unit cube.",
                               solid_pattern_params(with_warp({}), "ramp", 1.0, true)},
                        [](const Params& p) { return std::make_unique<Cells>(p); });
  registry.add<Texture>(
      Schema{"texture", "crackle",
             "POV-Ray's crackle: cells around random points, one in every unit cube (a Voronoi diagram).",
             solid_pattern_params(
                 with_warp({
                     {"form", ParamType::Vec3, Default::vec(-1, 1, 0),
                      "Weights of the distances to the nearest, second and third nearest points"},
                     {"metric", ParamType::Float, 2.0, "The distance's exponent m: (sum |d|^m)^(1/m); 2 is Euclidean",
                      Range::positive()},
                     {"offset", ParamType::Float, 0.0, "A fourth coordinate of the distance, keeping it from 0"},
                     {"solid", ParamType::Bool, false, "The nearest cell's own random value, the same over the cell"},
                 }),
                 "ramp", 1.0, true)},
      [](const Params& p) { return std::make_unique<Crackle>(p); });
}
