// POV-Ray's cell patterns (cells, crackle), agate and average, against what their definitions
// imply: cells constant over a cube and uniform across cubes (chi-square), crackle a distance
// (1-Lipschitz, ordered by metric, offset a fourth coordinate), agate's bands without
// turbulence, and average's weighted mean.
#include "test_util.h"

#include <random>
#include <set>

namespace glint::test {
namespace {

// The pattern's value itself: a map from 0 to 1, no wrap.
std::function<double(const Vec3&)> pattern(const std::string& type, const std::string& more = "") {
  const auto t = make_texture(R"({"type": ")" + type + R"(", "frequency": 0, "color_map": [[0, 0], [1, 1]])" +
                              (more.empty() ? "" : ", " + more) + "}");
  return [t](const Vec3& q) {
    Hit hit;
    hit.p_object = q;
    return t->evaluate(hit).x;
  };
}

TEST(PovCellPattern, CellsAreConstantOverACubeAndUniformAcrossCubes) {
  const auto cells = pattern("cells");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.001, 0.999);
  const double inside = cells(Vec3(2.5, -2.5, 5.5));
  for (int i = 0; i < 50; ++i) EXPECT_EQ(cells(Vec3(2 + u(rng), -3 + u(rng), 5 + u(rng))), inside);
  // 20000 cubes into 20 bins: chi-square with 19 degrees of freedom, 43.8 at p = 0.001.
  constexpr int kBins = 20, kCubes = 20000;
  std::vector<int> count(kBins, 0);
  for (int i = 0; i < kCubes; ++i) {
    const double v = cells(Vec3(i % 40 + 0.5, (i / 40) % 25 - 12.5, i / 1000 - 9.5));
    ASSERT_GE(v, 0.0);
    ASSERT_LT(v, 1.0);
    ++count[int(v * kBins)];
  }
  double chi2 = 0;
  for (const int c : count) chi2 += (c - kCubes / double(kBins)) * (c - kCubes / double(kBins)) / (kCubes / double(kBins));
  EXPECT_LT(chi2, 43.8);
}

TEST(PovCellPattern, CrackleIsADistanceToTheNearestPoints) {
  const auto nearest = pattern("crackle", R"("form": [1, 0, 0])");
  const auto nearest_l1 = pattern("crackle", R"("form": [1, 0, 0], "metric": 1)");
  const auto nearest_l4 = pattern("crackle", R"("form": [1, 0, 0], "metric": 4)");
  const auto raised = pattern("crackle", R"("form": [1, 0, 0], "offset": 0.3)");
  const auto walls = pattern("crackle");
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-20, 20), step(-0.05, 0.05);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 a(u(rng), u(rng), u(rng)), b = a + Vec3(step(rng), step(rng), step(rng));
    const double d = nearest(a);
    // A distance to a set of points changes no faster than the point moves.
    EXPECT_LE(std::abs(d - nearest(b)), glm::length(a - b) + 1e-12);
    // |x|_1 >= |x|_2 >= |x|_4 for every point, so for the nearest too.
    EXPECT_GE(nearest_l1(a) + 1e-12, d);
    EXPECT_LE(nearest_l4(a), d + 1e-12);
    // The offset is a fourth coordinate: sqrt(d^2 + 0.3^2), saturating at 1.
    EXPECT_NEAR(raised(a), std::min(1.0, std::sqrt(d * d + 0.09)), 1e-12);
    // Second nearest less nearest: never negative.
    EXPECT_GE(walls(a), 0.0);
  }
  // A large form saturates at 1, where POV-Ray's does, instead of wrapping.
  const auto large = pattern("crackle", R"("form": [5, 0, 0])");
  int saturated = 0;
  for (int i = 0; i < 200; ++i) {
    const double v = large(Vec3(u(rng), u(rng), u(rng)));
    EXPECT_LE(v, 1.0);
    saturated += v == 1.0;
  }
  EXPECT_GT(saturated, 100);
}

TEST(PovCellPattern, SolidCrackleIsPiecewiseConstant) {
  const auto solid = pattern("crackle", R"("solid": true)");
  // Along 3 units a line crosses a few cells (one point per unit cube): a few values, each held.
  std::set<double> values;
  int changes = 0;
  double last = solid(Vec3(0.1, 0.2, 0.3));
  for (int i = 1; i <= 3000; ++i) {
    const double v = solid(Vec3(0.1 + i * 0.001, 0.2, 0.3));
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
    changes += v != last;
    values.insert(v);
    last = v;
  }
  EXPECT_GE(changes, 1);
  EXPECT_LE(changes, 12);
  EXPECT_GE(values.size(), 2u);
}

TEST(PovCellPattern, AgateWithoutTurbulenceIsBandsAlongZ) {
  // POV-Ray's measured bands: a sine of period 1/1.1 along z, raised to 0.77.
  const auto flat = pattern("agate", R"("agate_turb": 0)");
  for (const double z : {0.0, 0.1, 0.25, 0.6, 3.9})
    EXPECT_NEAR(flat(Vec3(2, -5, z)), std::pow(0.5 * (1 + std::sin(2 * kPi * 1.1 * z)), 0.77), 1e-12);
  const auto bent = pattern("agate");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int i = 0; i < 200; ++i) {
    const double v = bent(Vec3(u(rng), u(rng), u(rng)));
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
}

TEST(PovCellPattern, AverageIsTheWeightedMean) {
  Hit hit;
  const auto weighted = make_texture(R"({"type": "average", "textures": [[1, 0, 0], [0, 0, 1]], "weights": [1, 3]})");
  EXPECT_EQ(weighted->evaluate(hit), Color(0.25, 0, 0.75));
  const auto equal = make_texture(
      R"({"type": "average", "textures": [0.2, [0.8, 0.8, 0.8], {"type": "gradient", "color_map": [[0, 0.5], [1, 0.5]]}]})");
  EXPECT_NEAR(equal->evaluate(hit).y, 0.5, 1e-12);
  EXPECT_THROW(make_texture(R"({"type": "average", "textures": [1, 0], "weights": [1]})"), SceneError);
  EXPECT_THROW(make_texture(R"({"type": "average", "textures": [1, 0], "weights": [0, 0]})"), SceneError);
  EXPECT_THROW(make_texture(R"({"type": "average", "textures": []})"), SceneError);
  EXPECT_THROW(make_texture(R"({"type": "average", "textures": [-1]})"), SceneError);
}

// ripples reads its ring frequency inside the sine, so these evaluate it at frequency 1
// (where POV-Ray's wrap leaves a value below 1 as it is) rather than through pattern().
double ripples_at(const Vec3& q, const std::string& more) {
  const auto t = make_texture(R"({"type": "ripples", "wave": "ramp", "color_map": [[0, 0], [1, 1]])" + more + "}");
  Hit hit;
  hit.p_object = q;
  return t->evaluate(hit).x;
}

TEST(PovRipples, RingsAboutTheMeasuredSourcesWithFrequencyInside) {
  // One source, at (-0.60438, 0.49204, -0.62660): a point 1.3 from it reads 1/2 + 1/2 sin(2.6 pi).
  const Vec3 source(-0.60438, 0.49204, -0.62660);
  const Vec3 at = source + 1.3 * glm::normalize(Vec3(1, 2, 2));
  EXPECT_NEAR(ripples_at(at, R"(, "waves": 1)"), 0.5 + 0.5 * std::sin(2.6 * kPi), 1e-9);
  // ring_frequency and ring_phase act inside the sine; frequency and phase then wrap the value as
  // for every pattern (a POV-Ray pigment sets both pairs alike).
  const double inside = 0.5 + 0.5 * std::sin(2 * kPi * (2 * 1.3 + 0.1));
  EXPECT_NEAR(ripples_at(at, R"(, "waves": 1, "ring_frequency": 2, "ring_phase": 0.1, "frequency": 2, "phase": 0.1)"),
              std::fmod(inside * 2 + 0.1, 1.00001),
              1e-9);
  // waves: the same source with its own frequency 0.91912 and amplitude 0.2 / 0.91912.
  const auto w = make_texture(R"({"type": "waves", "waves": 1, "wave": "ramp", "color_map": [[0, 0], [1, 1]]})");
  Hit hit;
  hit.p_object = at;
  EXPECT_NEAR(w->evaluate(hit).x, 0.5 + 0.2 / 0.91912 * std::sin(2 * kPi * 0.91912 * 1.3), 1e-9);
  // Ten sources average: the value stays within [0, 1] and varies over space.
  double lo = 1, hi = 0;
  for (int i = 0; i < 200; ++i) {
    const double v = ripples_at(Vec3(0.013 * i, 0.5, -0.2), "");
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_GT(hi - lo, 0.3);
}

}  // namespace
}  // namespace glint::test
