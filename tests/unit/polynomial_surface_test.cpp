// The algebraic surface (POV-Ray's poly, cubic, quartic) against analytic answers: a torus and a
// sphere written as polynomials, their normals, no self-hits, and CSG over the solid F < 0 (and
// over a quadric's).
#include "test_util.h"

#include "glint/math/sampling.h"

namespace glint::test {
namespace {

// POV-Ray's own example: a torus of major radius sqrt(40) and minor radius sqrt(12) about y,
// (x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) = 0, in POV-Ray's order of 35 terms.
const char* const kTorus =
    R"({"type": "polynomial", "degree": 4, "bounds_min": [-20, -20, -20], "bounds_max": [20, 20, 20],
        "coefficients": [1, 0, 0, 0, 2, 0, 0, 2, 0, -104, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
                         1, 0, 0, 2, 0, 56, 0, 0, 0, 0, 1, 0, -104, 0, 784]})";

TEST(PolynomialSurface, AQuarticTorusIsHitWhereTheTorusIs) {
  auto scene = single_shape(kTorus);
  const double R = std::sqrt(40.0), r = std::sqrt(12.0);
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(20, 0, 0), Vec3(-1, 0, 0)), h));
  EXPECT_NEAR(h.p.x, R + r, 1e-12);
  EXPECT_NEAR(glm::length(h.ng - Vec3(1, 0, 0)), 0, 1e-12);
  ASSERT_TRUE(scene->intersect(ray(Vec3(0, 0.5, 0), Vec3(0, 0, 1)), h));  // from the hole
  EXPECT_NEAR(h.p.z, R - std::sqrt(r * r - 0.25), 1e-12);
  EXPECT_FALSE(scene->intersect(ray(Vec3(0, 19, 0), Vec3(0, -1, 0)), h));  // down the axis
  Pcg32 rng(3);
  int hits = 0, self = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 o(rng.next_double() * 30 - 15, rng.next_double() * 10 - 5, 19);
    const Vec3 aim(rng.next_double() * 20 - 10, rng.next_double() * 4 - 2, rng.next_double() * 20 - 10);
    if (!scene->intersect(ray(o, glm::normalize(aim - o)), h)) continue;
    ++hits;
    const double ring = std::hypot(h.p.x, h.p.z) - R;
    EXPECT_NEAR(std::sqrt(ring * ring + h.p.y * h.p.y), r, 1e-11);
    const Vec3 centre = R * glm::normalize(Vec3(h.p.x, 0, h.p.z));
    EXPECT_NEAR(glm::length(h.ng - glm::normalize(h.p - centre)), 0, 1e-9);
    Hit again;
    if (scene->intersect(h.spawn(h.ng), again) && again.t < 1e-6) ++self;
  }
  EXPECT_GT(hits, 400);
  EXPECT_EQ(self, 0);
}

TEST(PolynomialSurface, ASphereOfDegreeTwoAndItsClipBox) {
  // x^2 + y^2 + z^2 - 4 = 0; POV-Ray's degree 2 order: x2 xy xz x y2 yz y z2 z 1.
  auto scene = single_shape(R"({"type": "polynomial", "degree": 2, "bounds_min": [-3, -3, -3], "bounds_max": [3, 1, 3],
                                "coefficients": [1, 0, 0, 0, 1, 0, 0, 1, 0, -4]})");
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(0.5, 0, 10), Vec3(0, 0, -1)), h));
  EXPECT_NEAR(h.p.z, std::sqrt(4 - 0.25), 1e-14);
  EXPECT_NEAR(glm::length(h.ng - glm::normalize(h.p)), 0, 1e-14);
  // Above y = 1 the box cuts the sphere away.
  EXPECT_FALSE(scene->intersect(ray(Vec3(0, 1.5, 10), Vec3(0, 0, -1)), h));
}

TEST(PolynomialSurface, CsgSeesTheSolidInsideItsBox) {
  // The quartic torus minus a slab: the ray along x through the ring crosses its solid twice on
  // each side; with the part z > 0 cut away nothing changes on the x axis, but a ray along z from
  // +z first meets the cut face.
  auto scene = single_shape(std::string(R"({"type": "csg", "operation": "difference", "shapes": [)") + kTorus +
                            R"(, {"type": "box", "min": [-20, -20, 0], "max": [20, 20, 20]}]})");
  const double R = std::sqrt(40.0), r = std::sqrt(12.0);
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(20, 0, -0.001), Vec3(-1, 0, 0)), h));
  EXPECT_NEAR(h.p.x, std::sqrt((R + r) * (R + r) - 1e-6), 1e-9);
  ASSERT_TRUE(scene->intersect(ray(Vec3(0, 0, 19), Vec3(0, 0, -1)), h));
  EXPECT_NEAR(h.p.z, -(R - r), 1e-9);  // through the hole, cut or not, to the inner wall at -z
  ASSERT_TRUE(scene->intersect(ray(Vec3(R, 0, 19), Vec3(0, 0, -1)), h));
  EXPECT_NEAR(h.p.z, 0, 1e-9);  // the cut face of the ring
  EXPECT_NEAR(glm::length(h.ng - Vec3(0, 0, 1)), 0, 1e-12);
}

TEST(PolynomialSurface, AQuadricSolidIsACsgOperandToo) {
  // The infinite cylinder x^2 + y^2 < 1 (POV-Ray's order A..J), in a box, intersected with a
  // sphere of radius 2: along z the ray meets the sphere's cap inside the cylinder; along x, the
  // cylinder's wall.
  auto scene = single_shape(R"({"type": "csg", "operation": "intersection", "shapes": [
      {"type": "quadric", "coefficients": [1, 1, 0, 0, 0, 0, 0, 0, 0, -1],
       "bounds_min": [-100, -100, -100], "bounds_max": [100, 100, 100]},
      {"type": "sphere", "radius": 2}]})");
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(0.5, 0, 10), Vec3(0, 0, -1)), h));
  EXPECT_NEAR(h.p.z, std::sqrt(4 - 0.25), 1e-12);
  ASSERT_TRUE(scene->intersect(ray(Vec3(10, 0, 0.5), Vec3(-1, 0, 0)), h));
  EXPECT_NEAR(h.p.x, 1, 1e-12);
  EXPECT_NEAR(glm::length(h.ng - Vec3(1, 0, 0)), 0, 1e-12);
  EXPECT_FALSE(scene->intersect(ray(Vec3(10, 1.5, 0), Vec3(-1, 0, 0)), h));  // outside the cylinder
}

TEST(PolynomialSurface, CoefficientsMustFitTheDegree) {
  EXPECT_NE(scene_error(R"({"camera": {"type": "pinhole"}, "shapes": [{"type": "polynomial", "degree": 3,
             "coefficients": [1, 2, 3]}]})").find("must hold 20 numbers for degree 3"),
            std::string::npos);
  EXPECT_NE(scene_error(R"({"camera": {"type": "pinhole"}, "shapes": [{"type": "polynomial", "degree": 1,
             "coefficients": [0, 0, 0, 5]}]})").find("no surface"),
            std::string::npos);
}

}  // namespace
}  // namespace glint::test
