// Improved Perlin noise and the solid textures on it: range, zeros on the lattice, continuity and
// a bounded gradient, octave statistics, determinism, and the POV-Ray pattern definitions.
#include "test_util.h"

#include "glint/math/color_map.h"
#include "glint/math/noise.h"
#include "glint/math/sampling.h"

#include <cmath>
#include <random>

namespace glint::test {
namespace {

struct Moments {
  double min = kInfinity, max = -kInfinity, mean = 0, variance = 0;
};

template <class F>
Moments moments(F f, int n, double extent, uint32_t seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-extent, extent);
  Moments m;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double v = f(Vec3(x(rng), x(rng), x(rng)));
    m.min = std::min(m.min, v), m.max = std::max(m.max, v);
    sum += v, sum2 += v * v;
  }
  m.mean = sum / n;
  m.variance = sum2 / n - m.mean * m.mean;
  return m;
}

TEST(Noise, StaysInMinusOneToOneOverAMillionPoints) {
  const Moments m = moments(perlin_noise, 1000000, 100);
  std::printf("perlin noise over 1e6 points: min %.4f max %.4f mean %.5f variance %.5f\n", m.min, m.max, m.mean,
              m.variance);
  EXPECT_GE(m.min, -1.0);
  EXPECT_LE(m.max, 1.0);
  EXPECT_LT(m.min, -0.7);  // it does use its range
  EXPECT_GT(m.max, 0.7);
  EXPECT_NEAR(m.mean, 0.0, 0.01);  // odd-symmetric gradients: zero mean
}

TEST(Noise, IsZeroAtEveryLatticePoint) {
  for (int x = -40; x <= 40; x += 3)
    for (int y = -40; y <= 40; y += 5)
      for (int z = -300; z <= 300; z += 7) ASSERT_EQ(perlin_noise(Vec3(x, y, z)), 0.0);
}

TEST(Noise, IsContinuousWithABoundedGradient) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> x(-50, 50), d(-1, 1);
  double steepest = 0;
  for (int i = 0; i < 100000; ++i) {
    const Vec3 p(x(rng), x(rng), x(rng));
    const Vec3 dir = glm::normalize(Vec3(d(rng), d(rng), d(rng)) + 1e-9);
    for (double e : {1e-2, 1e-4, 1e-6, 1e-8}) {
      const double change = std::abs(perlin_noise(p + e * dir) - perlin_noise(p));
      ASSERT_LE(change, 4.0 * e);  // Lipschitz: the gradient is bounded, so the change goes to 0 with e
      steepest = std::max(steepest, change / e);
    }
  }
  std::printf("largest |dn/ds| seen over 1e5 points: %.3f\n", steepest);
}

TEST(Noise, IsDeterministicAndLatticeCrossingsAreSmooth) {
  EXPECT_EQ(perlin_noise(Vec3(1.3, -2.7, 8.1)), perlin_noise(Vec3(1.3, -2.7, 8.1)));
  // Across a cell face the quintic fade makes value, slope and curvature continuous.
  for (double y : {0.2, 0.7}) {
    const double e = 1e-5;
    const Vec3 p(3.0, y, 0.4);
    const double left = perlin_noise(p - Vec3(e, 0, 0)), mid = perlin_noise(p), right = perlin_noise(p + Vec3(e, 0, 0));
    const double slope_l = (mid - left) / e, slope_r = (right - mid) / e;
    EXPECT_NEAR(slope_l, slope_r, 1e-3);
  }
}

TEST(Noise, FbmOctavesAddVarianceAsTheirAmplitudesSay) {
  // Octaves at frequency ratio 2 are nearly uncorrelated, so Var(fbm) ~ Var(n) sum omega^{2i}.
  const Moments one = moments(perlin_noise, 200000, 100, 4);
  const Octaves o{6, 0.5, 2.0};
  const Moments six = moments([&](const Vec3& p) { return fbm(p, o); }, 200000, 100, 4);
  double expected = 0;
  for (int i = 0; i < 6; ++i) expected += std::pow(0.25, i);
  std::printf("fbm 6 octaves: mean %.4f variance %.5f, one octave %.5f (ratio %.3f, uncorrelated %.3f)\n", six.mean,
              six.variance, one.variance, six.variance / one.variance, expected);
  EXPECT_NEAR(six.mean, 0.0, 0.02);
  EXPECT_NEAR(six.variance / one.variance, expected, 0.1 * expected);
  // Turbulence is a sum of absolute values: never negative, bounded by the sum of amplitudes.
  const Moments t = moments([&](const Vec3& p) { return perlin_turbulence(p, o); }, 200000, 100, 4);
  EXPECT_GE(t.min, 0.0);
  EXPECT_LE(t.max, 2.0);
}

TEST(Noise, PovRayTurbulenceAndNoiseConventions) {
  const Octaves o{6, 0.5, 2.0};
  const Vec3 p(0.3, 1.7, -2.2);
  EXPECT_DOUBLE_EQ(pov_noise(p), 0.5 * (perlin_noise(p) + 1));
  double want = std::clamp(2 * pov_noise(p) - 0.5, 0.0, 1.0);
  for (int i = 1; i < 6; ++i) want += std::pow(0.5, i) * (2 * pov_noise(std::pow(2.0, i) * p) - 0.5);
  EXPECT_DOUBLE_EQ(pov_turbulence(p, o), want);
  const Moments n = moments(pov_noise, 200000, 50);
  EXPECT_GE(n.min, 0.0);
  EXPECT_LE(n.max, 1.0);
}

TEST(ColorMap, InterpolatesClampsAndStepsLikePovRay) {
  const ColorMap map({{0.2, Color(1, 0, 0)}, {0.6, Color(0, 1, 0)}, {0.6, Color(0, 0, 1)}, {0.9, Color(1, 1, 1)}});
  EXPECT_EQ(map(0.0), Color(1, 0, 0));
  EXPECT_EQ(map(1.0), Color(1, 1, 1));
  EXPECT_NEAR(map(0.4).x, 0.5, 1e-12);
  EXPECT_NEAR(map(0.4).y, 0.5, 1e-12);
  EXPECT_EQ(map(0.6), Color(0, 0, 1));  // equal keys: a hard step to the later colour
  EXPECT_NEAR(map(0.75).x, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(shape_wave(0.3, Wave::Triangle, 1, 0), 0.6);
  EXPECT_DOUBLE_EQ(shape_wave(0.8, Wave::Triangle, 1, 0), 2 * (1 - 0.8));
  EXPECT_NEAR(shape_wave(2.25, Wave::Ramp, 1, 0), std::fmod(2.25, 1.00001), 1e-12);
  EXPECT_NEAR(shape_wave(-0.25, Wave::Ramp, 1, 0), 0.75, 1e-12);
}

// The solid texture plugins through a scene: each is a function of the object-space point, so a
// moved or scaled object carries its pattern; marble with no turbulence is a triangle wave in x.

TEST(SolidTexture, PatternsFollowPovRaysDefinitions) {
  Hit hit;
  hit.p_object = Vec3(0.3, 0.4, -2.0);
  const auto marble = make_texture(R"({"type": "marble"})");
  EXPECT_NEAR(marble->evaluate(hit).x, 0.6, 1e-9);  // triangle(0.3)
  const auto wood = make_texture(R"({"type": "wood", "wave": "ramp", "frequency": 0})");
  EXPECT_NEAR(wood->evaluate(hit).x, std::hypot(0.3, 0.4), 1e-12);  // rings about z
  // gradient: the point along the unit direction (its length ignored), repeating every unit.
  const auto gradient = make_texture(R"({"type": "gradient", "direction": [0, 5, 0]})");
  EXPECT_NEAR(gradient->evaluate(hit).x, 0.4, 1e-9);
  const auto diagonal = make_texture(R"({"type": "gradient", "direction": [3, 4, 0]})");
  EXPECT_NEAR(diagonal->evaluate(hit).x, 0.6 * 0.3 + 0.8 * 0.4, 1e-9);
  const auto noise = make_texture(R"({"type": "noise", "scale": 2})");
  EXPECT_NEAR(noise->evaluate(hit).x, pov_noise(hit.p_object / 2.0), 1e-12);
  const auto granite = make_texture(R"({"type": "granite", "frequency": 0})");
  double g = 0;
  for (int i = 0; i < 6; ++i) g += std::min(0.5, std::abs(perlin_noise(4 * std::pow(2.0, i) * hit.p_object))) / std::pow(2.0, i);
  EXPECT_NEAR(granite->evaluate(hit).x, g, 1e-9);
  // Granite's range: each term at most 1/2^(i+1).
  const Moments m = moments([&](const Vec3& p) { Hit h; h.p_object = p; return granite->evaluate(h).x; }, 100000, 20);
  EXPECT_GE(m.min, 0.0);
  EXPECT_LE(m.max, 1.0);
  const auto turbulent = make_texture(R"({"type": "marble", "turbulence": 1.5, "color_map": [[0, [1, 0, 0]], [1, [0, 0, 1]]]})");
  const Color c = turbulent->evaluate(hit);
  EXPECT_NEAR(c.x + c.z, 1.0, 1e-12);  // on the map's segment
  EXPECT_EQ(c.y, 0.0);
}

TEST(SolidTexture, TurbulenceByAxisMovesOnlyAlongItsAxes) {
  // POV-Ray's turbulence <x, y, z>: P + DTurb(P) scaled per axis. A gradient along x with
  // turbulence only in y and z never moves; along y it does, by exactly DTurb's y times the amount
  // (the values stay inside the colour map's [0, 1]).
  const Octaves octaves{6, 0.5, 2.0};
  const auto across = make_texture(R"({"type": "gradient", "direction": [1, 0, 0], "wave": "ramp", "frequency": 0,
                                       "turbulence": 0.1, "turbulence_axes": [0, 1, 0.5]})");
  const auto along = make_texture(R"({"type": "gradient", "direction": [0, 1, 0], "wave": "ramp", "frequency": 0,
                                      "turbulence": 0.1, "turbulence_axes": [0, 1, 0.5]})");
  Pcg32 rng(4);
  for (int i = 0; i < 100; ++i) {
    Hit hit;
    hit.p_object = Vec3(0.3) + 0.4 * Vec3(rng.next_double(), rng.next_double(), rng.next_double());
    EXPECT_NEAR(across->evaluate(hit).x, hit.p_object.x, 1e-12);
    EXPECT_NEAR(along->evaluate(hit).x, hit.p_object.y + 0.1 * pov_vector_turbulence(hit.p_object, octaves).y, 1e-12);
  }
  // The same warp moves the point bozo (glint's noise) reads.
  const auto bozo = make_texture(R"({"type": "noise", "turbulence": 0.4, "octaves": 3})");
  Hit hit;
  hit.p_object = Vec3(0.2, 1.7, -0.6);
  const Vec3 moved = hit.p_object + 0.4 * pov_vector_turbulence(hit.p_object, Octaves{3, 0.5, 2.0});
  EXPECT_NEAR(bozo->evaluate(hit).x, pov_noise(moved), 1e-12);
}

}  // namespace
}  // namespace glint::test
