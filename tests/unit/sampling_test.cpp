// Sample warps against their densities (chi-square), and stratification of pixel samples.
#include "glint/math/sampling.h"
#include "glint/render/film.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

// Pearson's chi-square statistic of counts in equal-probability bins.
double chi_square(const std::vector<int>& counts, double expected) {
  double x2 = 0;
  for (int c : counts) x2 += sqr(c - expected) / expected;
  return x2;
}

TEST(Sampling, CosineHemisphereMatchesItsDensity) {
  // Bins equal in probability under p = cos(theta)/pi: cos^2(theta) uniform, phi uniform.
  const int nt = 9, np = 13, n = 200000;
  std::vector<int> counts(nt * np, 0);
  Pcg32 rng(1);
  for (int i = 0; i < n; ++i) {
    const Vec3 w = sample_cosine_hemisphere(Vec2(rng.next_double(), rng.next_double()));
    ASSERT_GE(w.z, 0);
    ASSERT_NEAR(glm::length(w), 1.0, 1e-12);
    const int it = std::min(nt - 1, int((1 - w.z * w.z) * nt));
    double phi = std::atan2(w.y, w.x);
    if (phi < 0) phi += 2 * kPi;
    const int ip = std::min(np - 1, int(phi / (2 * kPi) * np));
    ++counts[it * np + ip];
  }
  // 116 degrees of freedom: the 0.999 quantile is about 168.
  EXPECT_LT(chi_square(counts, double(n) / (nt * np)), 168);
}

TEST(Sampling, UniformDiskIsUniform) {
  const int nr = 7, np = 11, n = 100000;
  std::vector<int> counts(nr * np, 0);
  Pcg32 rng(2);
  for (int i = 0; i < n; ++i) {
    const Vec2 p = sample_uniform_disk(Vec2(rng.next_double(), rng.next_double()));
    const double r2 = glm::dot(p, p);
    ASSERT_LE(r2, 1 + 1e-12);
    double phi = std::atan2(p.y, p.x);
    if (phi < 0) phi += 2 * kPi;
    ++counts[std::min(nr - 1, int(r2 * nr)) * np + std::min(np - 1, int(phi / (2 * kPi) * np))];
  }
  EXPECT_LT(chi_square(counts, double(n) / (nr * np)), 120);  // 76 dof, 0.999 quantile ~ 117
}

TEST(Sampling, PixelSamplesAreStratified) {
  // 16 samples of one pixel: each of the 4x4 strata holds exactly one (a (0,2)-sequence).
  for (int px = 0; px < 5; ++px) {
    std::vector<int> strata(16, 0);
    for (uint32_t s = 0; s < 16; ++s) {
      Sampler sampler(9, px, 3, s, 16);
      const Vec2 u = sampler.get_2d();
      ++strata[int(u.y * 4) * 4 + int(u.x * 4)];
    }
    for (int c : strata) EXPECT_EQ(c, 1);
  }
}

TEST(Sampling, SamplerIsAPureFunctionOfItsInputs) {
  Sampler a(1, 2, 3, 4, 8), b(1, 2, 3, 4, 8), c(1, 2, 3, 5, 8);
  for (int i = 0; i < 10; ++i) {
    const Vec2 x = a.get_2d(), y = b.get_2d(), z = c.get_2d();
    EXPECT_EQ(x, y);
    EXPECT_NE(x, z);
  }
}

TEST(Sampling, GaussianFilterOffsetsHaveTheRightSpread) {
  // Truncated at 1.5 pixels with sigma 0.5: per-axis variance sigma^2 (1 - r^2 e^(-r^2/2s^2) / (2s^2 (1 - e^(...)))).
  Pcg32 rng(4);
  double sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const Vec2 o = sample_filter_offset(PixelFilter::Gaussian, Vec2(rng.next_double(), rng.next_double()));
    ASSERT_LE(glm::length(o), 1.5 + 1e-12);
    sum2 += o.x * o.x;
  }
  const double s2 = 0.25, r2 = 2.25, e = std::exp(-r2 / (2 * s2));
  const double expected = s2 * (1 - r2 * e / (2 * s2 * (1 - e)));
  EXPECT_NEAR(sum2 / n, expected, 0.005);
}

}  // namespace
}  // namespace glint
