// The isosurface against analytic answers: a sphere and a torus written as expressions (hit
// points to the accuracy asked, normals from the gradient), the container's faces where the solid
// reaches them and none when open, a container sphere, CSG over the solid f < threshold, and the
// errors of a bad expression or container.
#include "test_util.h"

#include "glint/math/sampling.h"

namespace glint::test {
namespace {

TEST(Isosurface, ASphereIsHitWithinItsAccuracy) {
  auto scene = single_shape(R"({"type": "isosurface", "expression": "sqrt(x*x + y*y + z*z) - 1",
                                "bounds_min": [-2, -2, -2], "bounds_max": [2, 2, 2], "accuracy": 1e-6})");
  Pcg32 rng(5);
  int hits = 0, self = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec3 o = 5.0 * sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double()));
    const Vec3 aim(rng.next_double() - 0.5, rng.next_double() - 0.5, rng.next_double() - 0.5);
    Hit h;
    if (!scene->intersect(ray(o, glm::normalize(aim - o)), h)) continue;
    ++hits;
    EXPECT_NEAR(glm::length(h.p), 1, 2e-6);
    EXPECT_NEAR(glm::length(h.ng - glm::normalize(h.p)), 0, 1e-5);
    Hit again;
    if (scene->intersect(h.spawn(h.ng), again) && again.t < 1e-4) ++self;
  }
  EXPECT_GT(hits, 400);
  EXPECT_EQ(self, 0);
  // From inside, the ray finds the surface on its way out.
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(0.2, 0, 0), Vec3(0, 0, 1)), h));
  EXPECT_NEAR(h.p.z, std::sqrt(1 - 0.04), 2e-6);
}

TEST(Isosurface, TheContainerShowsWhereTheSolidReachesItUnlessOpen) {
  const std::string sphere = R"("expression": "x*x + y*y + z*z - 1", "max_gradient": 4,
                                "bounds_min": [-2, -2, -2], "bounds_max": [2, 0.5, 2])";
  auto closed = single_shape("{\"type\": \"isosurface\", " + sphere + "}");
  auto open = single_shape("{\"type\": \"isosurface\", \"open\": true, " + sphere + "}");
  Hit h;
  // Down onto the cut: the container's top face, facing up.
  ASSERT_TRUE(closed->intersect(ray(Vec3(0.3, 5, 0), Vec3(0, -1, 0)), h));
  EXPECT_NEAR(h.p.y, 0.5, 1e-12);
  EXPECT_NEAR(glm::length(h.ng - Vec3(0, 1, 0)), 0, 1e-12);
  // Open: through the cut to the sphere's inside below.
  ASSERT_TRUE(open->intersect(ray(Vec3(0.3, 5, 0), Vec3(0, -1, 0)), h));
  EXPECT_NEAR(h.p.y, -std::sqrt(1 - 0.09), 1e-3);
  // A threshold makes the sphere x^2 + y^2 + z^2 = 1 + 0.44.
  auto bigger = single_shape(R"({"type": "isosurface", "expression": "x*x + y*y + z*z - 1", "threshold": 0.44,
                                 "max_gradient": 5, "bounds_min": [-2, -2, -2], "bounds_max": [2, 2, 2]})");
  ASSERT_TRUE(bigger->intersect(ray(Vec3(0, 0, 5), Vec3(0, 0, -1)), h));
  EXPECT_NEAR(h.p.z, 1.2, 1e-3);
}

TEST(Isosurface, AContainerSphereAndATorus) {
  // (sqrt(x^2 + z^2) - 1)^2 + y^2 = 0.3^2 in a sphere of radius 1.2, which cuts the ring's outside.
  auto scene = single_shape(R"({"type": "isosurface", "expression": "pow(sqrt(x*x + z*z) - 1, 2) + y*y - 0.09",
                                "max_gradient": 3, "sphere_center": [0, 0, 0], "sphere_radius": 1.2})");
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(0, 5, 1), Vec3(0, -1, 0)), h));
  EXPECT_NEAR(h.p.y, 0.3, 1e-3);  // the top of the ring
  ASSERT_TRUE(scene->intersect(ray(Vec3(5, 0, 0), Vec3(-1, 0, 0)), h));
  EXPECT_NEAR(h.p.x, 1.2, 1e-9);  // the container sphere, where the ring reaches past it
  EXPECT_NEAR(glm::length(h.ng - Vec3(1, 0, 0)), 0, 1e-9);
  EXPECT_FALSE(scene->intersect(ray(Vec3(0, 5, 0), Vec3(0, -1, 0)), h));  // down the hole
}

TEST(Isosurface, CsgSeesTheSolid) {
  // A box minus the isosurface cylinder x^2 + z^2 < 0.25: down the axis the ray passes the hole.
  auto scene = single_shape(R"({"type": "csg", "operation": "difference", "shapes": [
      {"type": "box", "min": [-1, -1, -1], "max": [1, 1, 1]},
      {"type": "isosurface", "expression": "x*x + z*z - 0.25", "max_gradient": 4,
       "bounds_min": [-2, -2, -2], "bounds_max": [2, 2, 2]}]})");
  Hit h;
  EXPECT_FALSE(scene->intersect(ray(Vec3(0, 5, 0), Vec3(0, -1, 0)), h));
  ASSERT_TRUE(scene->intersect(ray(Vec3(0.8, 5, 0), Vec3(0, -1, 0)), h));
  EXPECT_NEAR(h.p.y, 1, 1e-12);
  ASSERT_TRUE(scene->intersect(ray(Vec3(0, 0, 0), Vec3(1, 0, 0)), h));  // from the hole to its wall
  EXPECT_NEAR(h.p.x, 0.5, 1e-3);
}

TEST(Isosurface, BadExpressionsAndContainersAreRefused) {
  EXPECT_NE(scene_error(R"({"camera": {"type": "pinhole"}, "shapes": [{"type": "isosurface",
             "expression": "x + (y"}]})").find("\"expression\": expected \")\""),
            std::string::npos);
  EXPECT_NE(scene_error(R"({"camera": {"type": "pinhole"}, "shapes": [{"type": "isosurface",
             "expression": "x", "sphere_radius": 2}]})").find("needs both sphere_center and sphere_radius"),
            std::string::npos);
  EXPECT_NE(scene_error(R"({"camera": {"type": "pinhole"}, "shapes": [{"type": "isosurface",
             "expression": "x", "bounds_min": [0, 0, 0], "bounds_max": [1, 0, 1]}]})").find("must be greater"),
            std::string::npos);
}

}  // namespace
}  // namespace glint::test
