// The polynomial root finder and the torus against analytic answers.
#include "test_util.h"

#include "glint/math/polynomial.h"
#include "glint/math/sampling.h"

namespace glint::test {
namespace {

TEST(Polynomial, FindsEveryRootOfAKnownQuartic) {
  // (t - 1)(t - 2)(t - 3.5)(t + 0.25), expanded.
  const double r[4] = {1, 2, 3.5, -0.25};
  std::vector<double> c{1};
  for (double root : r) {
    std::vector<double> next(c.size() + 1, 0.0);
    for (size_t i = 0; i < c.size(); ++i) {
      next[i + 1] += c[i];
      next[i] -= root * c[i];
    }
    c = next;
  }
  const auto roots = polynomial_roots(c, -10, 10);
  ASSERT_EQ(roots.size(), 4u);
  EXPECT_NEAR(roots[0], -0.25, 1e-13);
  EXPECT_NEAR(roots[1], 1, 1e-13);
  EXPECT_NEAR(roots[2], 2, 1e-13);
  EXPECT_NEAR(roots[3], 3.5, 1e-13);
  EXPECT_EQ(polynomial_roots(c, 1.5, 1.9).size(), 0u);
  EXPECT_EQ(polynomial_roots({1, 0, 1}, -5, 5).size(), 0u);  // t^2 + 1
  ASSERT_EQ(polynomial_roots({-2, 0, 1}, 0, 5).size(), 1u);   // t^2 - 2
  EXPECT_NEAR(polynomial_roots({-2, 0, 1}, 0, 5)[0], std::sqrt(2.0), 1e-15);
}

TEST(Torus, HitsLieOnTheSurfaceWithGradientNormals) {
  auto scene = single_shape(R"({"type": "torus", "major_radius": 1.5, "minor_radius": 0.4})");
  Pcg32 rng(12);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 o(rng.next_double() * 6 - 3, rng.next_double() * 4 - 2, 6);
    const Vec3 aim(rng.next_double() * 4 - 2, rng.next_double() - 0.5, rng.next_double() * 4 - 2);
    Hit h;
    if (!scene->intersect(ray(o, glm::normalize(aim - o)), h)) continue;
    ++hits;
    const double ring = std::hypot(h.p.x, h.p.z) - 1.5;
    EXPECT_NEAR(ring * ring + h.p.y * h.p.y, 0.16, 1e-12);
    const Vec3 centre = 1.5 * glm::normalize(Vec3(h.p.x, 0, h.p.z));  // nearest point of the ring
    EXPECT_NEAR(glm::length(h.ng - glm::normalize(h.p - centre)), 0, 1e-9);
  }
  EXPECT_GT(hits, 500);
  // Through the hole along the axis: no hit; across the ring: the first of four roots.
  Hit h;
  EXPECT_FALSE(scene->intersect(ray(Vec3(0, 5, 0), Vec3(0, -1, 0)), h));
  ASSERT_TRUE(scene->intersect(ray(Vec3(-5, 0, 0), Vec3(1, 0, 0)), h));
  EXPECT_NEAR(h.p.x, -1.9, 1e-13);
  ASSERT_TRUE(scene->intersect(ray(Vec3(0, 0, 0), Vec3(1, 0, 0)), h));  // from the hole
  EXPECT_NEAR(h.p.x, 1.1, 1e-13);
}

TEST(Torus, FarFromTheOriginItKeepsDoublePrecisionAndNoSelfHits) {
  for (const double offset : {0.0, 1e3, 1e6}) {
    auto scene = single_shape(R"({"type": "torus", "major_radius": 1, "minor_radius": 0.3, "transform": [{"translate": [)" +
                              std::to_string(offset) + ", 0, 0]}]}");
    Pcg32 rng(5);
    double worst = 0;
    int self = 0, hits = 0;
    for (int i = 0; i < 2000; ++i) {
      const Vec3 eye(offset + 0.2, 3, 8);
      const Vec3 aim(offset + rng.next_double() * 2.6 - 1.3, 0, rng.next_double() * 2.6 - 1.3);
      Hit h;
      if (!scene->intersect(ray(eye, glm::normalize(aim - eye)), h)) continue;
      ++hits;
      const long double x = (long double)h.p.x - offset, y = h.p.y, z = h.p.z;
      const long double ring = std::sqrt(x * x + z * z) - 1.0L;
      worst = std::max(worst, double(std::fabs(std::sqrt(ring * ring + y * y) - 0.3L)));
      // Leaving along the normal may cross the hole and meet the far side of the ring; a hit
      // within a hair of the start would be the surface itself.
      Hit again;
      if (scene->intersect(h.spawn(h.ng), again) && again.t < 1e-3) ++self;
    }
    ASSERT_GT(hits, 300);
    std::printf("torus at %g: max |distance to surface| %.3g, self-hits %d of %d\n", offset, worst, self, hits);
    EXPECT_LE(worst, 1e-14 * std::max(1.0, offset) * 8);
    EXPECT_EQ(self, 0);
  }
}

}  // namespace
}  // namespace glint::test
