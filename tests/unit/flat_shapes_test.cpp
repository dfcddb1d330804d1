// Planes, discs and boxes against analytic answers.
#include "test_util.h"

#include "glint/math/sampling.h"

namespace glint::test {
namespace {

TEST(Plane, HitsAtTheAnalyticDistanceAndIsOneSidedOnRequest) {
  auto two = single_shape(R"({"type": "plane", "normal": [0, 2, 0], "offset": -1})");
  Hit h;
  ASSERT_TRUE(two->intersect(ray(Vec3(3, 4, 5), glm::normalize(Vec3(1, -1, 0))), h));
  EXPECT_NEAR(h.t, 5 * std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(h.p.y, -1.0);
  EXPECT_EQ(h.ng, Vec3(0, 1, 0));
  EXPECT_TRUE(h.front_face);
  ASSERT_TRUE(two->intersect(ray(Vec3(0, -3, 0), Vec3(0, 1, 0)), h));
  EXPECT_FALSE(h.front_face);
  auto one = single_shape(R"({"type": "plane", "offset": -1, "two_sided": false})");
  EXPECT_FALSE(one->intersect(ray(Vec3(0, -3, 0), Vec3(0, 1, 0)), h));
  EXPECT_FALSE(one->intersect(ray(Vec3(0, 3, 0), Vec3(1, 0, 0)), h));  // parallel
}

TEST(Disc, HitsInsideTheRingOnly) {
  auto scene = single_shape(R"({"type": "disc", "center": [1, 0, 0], "normal": [0, 0, 1], "radius": 2, "inner_radius": 0.5})");
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(2, 0, 5), Vec3(0, 0, -1)), h));
  EXPECT_NEAR(h.t, 5, 1e-14);
  EXPECT_EQ(h.ng, Vec3(0, 0, 1));
  EXPECT_FALSE(scene->intersect(ray(Vec3(1.2, 0, 5), Vec3(0, 0, -1)), h));  // in the hole
  EXPECT_FALSE(scene->intersect(ray(Vec3(3.1, 0, 5), Vec3(0, 0, -1)), h));  // outside
  const Bounds3 b = scene->bounds();
  EXPECT_NEAR(b.lo.x, -1, 1e-12);
  EXPECT_NEAR(b.hi.y, 2, 1e-12);
  EXPECT_NEAR(b.hi.z - b.lo.z, 0, 1e-12);
}

TEST(Box, SlabsGiveEntryAndExitWithFaceNormals) {
  auto scene = single_shape(R"({"type": "box", "min": [-1, -2, -3], "max": [1, 2, 3]})");
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(5, 0.5, 0.5), Vec3(-1, 0, 0)), h));
  EXPECT_NEAR(h.t, 4, 1e-14);
  EXPECT_EQ(h.ng, Vec3(1, 0, 0));
  ASSERT_TRUE(scene->intersect(ray(Vec3(0, 0, 0), Vec3(0, 0, 1)), h));  // from inside
  EXPECT_NEAR(h.t, 3, 1e-14);
  EXPECT_EQ(h.ng, Vec3(0, 0, 1));
  EXPECT_FALSE(h.front_face);
  EXPECT_FALSE(scene->intersect(ray(Vec3(5, 2.5, 0), Vec3(-1, 0, 0)), h));
  // A rotated box: every hit lies on the rotated surface.
  auto rotated = single_shape(R"({"type": "box", "transform": [{"rotate": {"axis": [1, 1, 0], "angle": 35}}]})");
  Pcg32 rng(8);
  const Transform inv = Transform::rotate(Vec3(1, 1, 0), 35).inverse();
  for (int i = 0; i < 500; ++i) {
    const Vec3 o(rng.next_double() * 4 - 2, rng.next_double() * 4 - 2, 6);
    if (!rotated->intersect(ray(o, Vec3(0, 0, -1)), h)) continue;
    const Vec3 q = inv.point(h.p);
    EXPECT_NEAR(max_component(glm::abs(q)), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(glm::cross(inv.vector(h.ng), glm::round(inv.vector(h.ng)))), 0, 1e-12);
  }
}

TEST(Polygon, ConcaveOutlineWithAHoleFollowsTheEvenOddRule) {
  // An L-shaped outline in the z = 1 plane (the notch is x > 1, y > 1) with a square hole.
  auto scene = single_shape(R"({"type": "polygon", "points": [0,0,1, 2,0,1, 2,1,1, 1,1,1, 1,2,1, 0,2,1],
                                "holes": [0.2,0.2,1, 0.6,0.2,1, 0.6,0.6,1, 0.2,0.6,1]})");
  auto hits = [&](double x, double y) {
    Hit h;
    const bool hit = scene->intersect(ray(Vec3(x, y, 5), Vec3(0, 0, -1)), h);
    if (hit) {
      EXPECT_NEAR(h.t, 4, 1e-14);
      EXPECT_EQ(h.ng, Vec3(0, 0, 1));
    }
    return hit;
  };
  EXPECT_TRUE(hits(1.5, 0.5));   // the foot of the L
  EXPECT_TRUE(hits(0.5, 1.5));   // its stem
  EXPECT_FALSE(hits(1.5, 1.5));  // the notch
  EXPECT_FALSE(hits(0.4, 0.4));  // the hole
  EXPECT_TRUE(hits(0.8, 0.4));   // between hole and edge
  EXPECT_FALSE(hits(2.5, 0.5));  // outside
}

TEST(Polygon, RejectsPointsOutOfPlane) {
  EXPECT_EQ(scene_error(R"({"camera": {"type": "pinhole"},
    "shapes": [{"type": "polygon", "points": [0,0,0, 1,0,0, 1,1,0.5, 0,1,0]}]})"),
            "test.json:2: \"points\": the points are not in one plane");
}

}  // namespace
}  // namespace glint::test
