// Shapes that hide from some kinds of ray (POV-Ray's no_image and no_reflection): which rays see
// them, and the kind Hit::spawn gives a ray by the side it leaves to.
#include "test_util.h"

#include <gtest/gtest.h>

namespace glint::test {
namespace {

std::unique_ptr<Scene> two_spheres() {
  return scene_from_json(R"({"camera": {"type": "pinhole"}, "shapes": [
    {"type": "sphere", "center": [0, 0, 0], "radius": 1, "seen_by_camera": false},
    {"type": "sphere", "center": [5, 0, 0], "radius": 1, "seen_in_reflections": false}]})");
}

bool hits(const Scene& scene, Vec3 origin, RayKind kind) {
  Ray r = ray(origin, Vec3(0, 0, -1));
  r.kind = kind;
  Hit hit;
  return scene.intersect(r, hit);
}

TEST(RayKinds, EachShapeHidesFromItsKindOfRayOnly) {
  const auto scene = two_spheres();
  const Vec3 first(0, 0, 5), second(5, 0, 5);
  EXPECT_FALSE(hits(*scene, first, RayKind::Camera));
  EXPECT_TRUE(hits(*scene, first, RayKind::Reflected));
  EXPECT_TRUE(hits(*scene, first, RayKind::Other));
  EXPECT_TRUE(hits(*scene, second, RayKind::Camera));
  EXPECT_FALSE(hits(*scene, second, RayKind::Reflected));
  EXPECT_TRUE(hits(*scene, second, RayKind::Other));
  // Both still cast shadows.
  EXPECT_TRUE(scene->occluded(ray(first, Vec3(0, 0, -1))));
  EXPECT_TRUE(scene->occluded(ray(second, Vec3(0, 0, -1))));
}

TEST(RayKinds, SpawnedRaysAreReflectedOnTheSideTheyCameFrom) {
  Hit hit;
  hit.p = Vec3(0.0);
  hit.ng = Vec3(0, 0, 1);
  hit.wo = glm::normalize(Vec3(1, 0, 1));
  EXPECT_EQ(hit.spawn(Vec3(-1, 0, 1)).kind, RayKind::Reflected);
  EXPECT_EQ(hit.spawn(Vec3(-1, 0, -1)).kind, RayKind::Other);  // through the surface
  hit.ng = -hit.ng;  // the geometric normal's side does not matter
  EXPECT_EQ(hit.spawn(Vec3(-1, 0, 1)).kind, RayKind::Reflected);
  EXPECT_EQ(hit.spawn_to(Vec3(0, 0, 3)).kind, RayKind::Other);
}

}  // namespace
}  // namespace glint::test
