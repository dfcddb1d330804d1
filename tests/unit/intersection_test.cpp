// Hits of every built-in shape against analytic answers, also under non-uniform scale.
#include "test_util.h"

#include "glint/math/sampling.h"

namespace glint::test {
namespace {

TEST(Sphere, HitPointDistanceAndNormalAreAnalytic) {
  auto scene = single_shape(R"({"type": "sphere", "center": [1, 2, 3], "radius": 2, "material": "white"})");
  Pcg32 rng(7);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 o(rng.next_double() * 20 - 10, rng.next_double() * 20 - 10, 12);
    const Vec3 target = Vec3(1, 2, 3) + 2.5 * (Vec3(rng.next_double(), rng.next_double(), rng.next_double()) - 0.5);
    const Vec3 d = glm::normalize(target - o);
    // Reference: the near root of |o + t d - c|^2 = r^2 in long double.
    const long double bx = o.x - 1, by = o.y - 2, bz = o.z - 3;
    const long double b = bx * d.x + by * d.y + bz * d.z;
    const long double c = bx * bx + by * by + bz * bz - 4;
    const long double disc = b * b - c;
    Hit h;
    const bool hit = scene->intersect(ray(o, d), h);
    ASSERT_EQ(hit, disc >= 0) << i;
    if (!hit) continue;
    ++hits;
    const long double t = -b - std::sqrt(disc);
    EXPECT_NEAR(h.t, double(t), 1e-12 * 20);
    EXPECT_NEAR(glm::length(h.p - Vec3(1, 2, 3)), 2.0, 1e-14 * 16);
    EXPECT_NEAR(glm::length(h.ng - (h.p - Vec3(1, 2, 3)) / 2.0), 0.0, 1e-12);
    EXPECT_TRUE(h.front_face);
    EXPECT_LE(max_component(h.p_error), 1e-13);
  }
  EXPECT_GT(hits, 500);
}

TEST(Sphere, NonUniformScaleGivesAnEllipsoidWithInverseTransposeNormals) {
  auto scene = single_shape(
      R"({"type": "sphere", "radius": 1, "transform": [{"scale": [3, 1, 0.5]}, {"translate": [0, 1, 0]}]})");
  Pcg32 rng(3);
  for (int i = 0; i < 500; ++i) {
    const Vec3 o(0, 1, 20);
    const Vec3 d = glm::normalize(Vec3(rng.next_double() * 4 - 2, rng.next_double() * 1.6 - 0.8, -20));
    Hit h;
    if (!scene->intersect(ray(o, d), h)) continue;
    const Vec3 q = h.p - Vec3(0, 1, 0);
    EXPECT_NEAR(sqr(q.x / 3) + sqr(q.y) + sqr(q.z / 0.5), 1.0, 1e-12);
    const Vec3 expected = glm::normalize(Vec3(q.x / 9, q.y, q.z / 0.25));  // gradient of the ellipsoid
    EXPECT_NEAR(glm::length(h.ng - expected), 0.0, 1e-10);
  }
}

TEST(Sphere, RayFromInsideHitsTheFarSideAsABackFace) {
  auto scene = single_shape(R"({"type": "sphere", "radius": 1})");
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(0.2, 0, 0), Vec3(1, 0, 0)), h));
  EXPECT_NEAR(h.t, 0.8, 1e-15);
  EXPECT_FALSE(h.front_face);
}

TEST(Quadric, CylinderIsClippedAndOpen) {
  // x^2 + z^2 - 1 = 0 for -1 <= y <= 1.
  auto scene = single_shape(
      R"({"type": "quadric", "coefficients": [1, 0, 1, 0, 0, 0, 0, 0, 0, -1], "bounds_min": [-1, -1, -1], "bounds_max": [1, 1, 1]})");
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(5, 0.5, 0), Vec3(-1, 0, 0)), h));
  EXPECT_NEAR(h.t, 4.0, 1e-14);
  EXPECT_NEAR(glm::length(h.ng - Vec3(1, 0, 0)), 0, 1e-14);
  EXPECT_FALSE(scene->intersect(ray(Vec3(5, 1.5, 0), Vec3(-1, 0, 0)), h));  // above the clip box
  // Down the open top: the ray meets the inside wall.
  ASSERT_TRUE(scene->intersect(ray(Vec3(0, 5, 0), glm::normalize(Vec3(0.2, -1, 0))), h));
  EXPECT_FALSE(h.front_face);
  EXPECT_NEAR(std::hypot(h.p.x, h.p.z), 1.0, 1e-12);
}

TEST(Quadric, MatrixFormMatchesCoefficientForm) {
  // Cone x^2 + z^2 - y^2 = 0 as a symmetric matrix, and a hyperboloid x^2 + z^2 - y^2 = 1.
  auto cone = single_shape(
      R"({"type": "quadric", "Q": [1,0,0,0, 0,-1,0,0, 0,0,1,0, 0,0,0,0], "bounds_min": [-2,0,-2], "bounds_max": [2,2,2]})");
  auto hyper = single_shape(
      R"({"type": "quadric", "coefficients": [1,-1,1, 0,0,0, 0,0,0, -1], "bounds_min": [-3,-2,-3], "bounds_max": [3,2,3]})");
  Pcg32 rng(11);
  for (int i = 0; i < 300; ++i) {
    const Vec3 o(rng.next_double() * 2 - 1, rng.next_double() * 2, 9);
    const Vec3 d = glm::normalize(Vec3(rng.next_double() - 0.5, rng.next_double() - 0.5, -1));
    Hit h;
    if (cone->intersect(ray(o, d), h)) {
      EXPECT_NEAR(sqr(h.p.x) + sqr(h.p.z) - sqr(h.p.y), 0.0, 1e-12);
      EXPECT_NEAR(glm::length(glm::cross(h.ng, glm::normalize(Vec3(h.p.x, -h.p.y, h.p.z)))), 0, 1e-9);
    }
    if (hyper->intersect(ray(o, d), h)) {
      EXPECT_NEAR(sqr(h.p.x) + sqr(h.p.z) - sqr(h.p.y), 1.0, 1e-12);
      EXPECT_NEAR(glm::dot(h.ng, glm::normalize(Vec3(h.p.x, -h.p.y, h.p.z))), 1.0, 1e-12);
    }
  }
}

TEST(Quadric, AsymptoticRayOnAParaboloidTakesTheLinearRoot) {
  // Paraboloid y = x^2 + z^2; a ray straight down the axis has a = 0 (one root).
  auto scene = single_shape(
      R"({"type": "quadric", "coefficients": [1, 0, 1, 0, 0, 0, 0, -1, 0, 0], "bounds_min": [-2,-1,-2], "bounds_max": [2,4,2]})");
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(0.5, 10, 0), Vec3(0, -1, 0)), h));
  EXPECT_NEAR(h.p.y, 0.25, 1e-14);
}

TEST(Mesh, TriangleHitsAreOnThePlaneAtTheBarycentricPoint) {
  auto scene = single_shape(R"({"type": "mesh", "positions": [0,0,0, 2,0,0, 0,2,0], "indices": [0, 1, 2],
                               "uvs": [0,0, 1,0, 0,1], "transform": [{"translate": [0, 0, -1]}]})");
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(0.5, 0.25, 5), Vec3(0, 0, -1)), h));
  EXPECT_NEAR(h.t, 6.0, 1e-6);
  EXPECT_NEAR(h.p.x, 0.5, 1e-6);
  EXPECT_NEAR(h.p.y, 0.25, 1e-6);
  EXPECT_DOUBLE_EQ(h.p.z, -1.0);
  EXPECT_NEAR(h.uv.x, 0.25, 1e-6);
  EXPECT_NEAR(h.uv.y, 0.125, 1e-6);
  EXPECT_EQ(h.ng, Vec3(0, 0, 1));
  EXPECT_FALSE(scene->intersect(ray(Vec3(1.5, 1.5, 5), Vec3(0, 0, -1)), h));  // outside the hypotenuse
}

TEST(Mesh, NonUniformScaleKeepsNormalsPerpendicular) {
  auto scene = single_shape(R"({"type": "mesh", "positions": [0,0,0, 1,0,0, 0,1,1], "indices": [0, 1, 2],
                               "normals": [0,-0.7071067811865476,0.7071067811865476, 0,-0.7071067811865476,0.7071067811865476, 0,-0.7071067811865476,0.7071067811865476],
                               "transform": [{"scale": [1, 4, 1]}]})");
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(0.2, 0.5, 5), Vec3(0, 0, -1)), h));
  const Vec3 edge = Vec3(0, 4, 1);  // the transformed edge from vertex 0 to 2
  EXPECT_NEAR(glm::dot(h.ns, edge), 0.0, 1e-6);
  EXPECT_NEAR(glm::dot(h.ns, Vec3(1, 0, 0)), 0.0, 1e-6);
}

}  // namespace
}  // namespace glint::test
