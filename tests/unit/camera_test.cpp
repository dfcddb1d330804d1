// The cameras' rays against the geometry of their frames: an image plane given outright (oblique
// or mirrored, as POV-Ray's direction, right and up), the orthographic view and the thin lens's
// plane of focus on such a frame.
#include "test_util.h"

#include "glint/contract/camera.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

using test::scene_error;
using test::scene_from_json;

void expect_near(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

std::unique_ptr<Scene> with_camera(const std::string& camera) {
  return scene_from_json(R"({"film": {"width": 8, "height": 4}, "camera": )" + camera + R"(, "shapes": []})");
}

Ray ray_at(const Scene& scene, double x, double y, Vec2 lens = Vec2(0.5)) {
  CameraSample s;
  s.film = Vec2(x, y);
  s.lens = lens;
  return scene.camera().generate_ray(s);
}

// An oblique, mirrored image plane: right points to -x and up leans toward the view direction.
constexpr const char* kObliquePlane =
    R"("position": [1, 2, 3], "look_at": [1, 2, -1], "image_right": [-2, 0, 0], "image_up": [0, 1, 0.5])";

TEST(Cameras, AnImagePlaneGivenOutrightIsWhereRaysCross) {
  auto scene = with_camera(std::string(R"({"type": "pinhole", )") + kObliquePlane + "}");
  const Vec3 eye(1, 2, 3), centre(1, 2, -1), right(-2, 0, 0), up(0, 1, 0.5);
  for (const Vec2 f : {Vec2(0, 0), Vec2(1, 0), Vec2(0.25, 0.75), Vec2(0.5, 0.5)}) {
    const Vec3 on_plane = centre + (f.x - 0.5) * right + (0.5 - f.y) * up;
    const Ray r = ray_at(*scene, f.x, f.y);
    expect_near(r.origin, eye);
    expect_near(r.direction, glm::normalize(on_plane - eye));
  }
  // Mirrored: the left of the film looks to +x.
  EXPECT_GT(ray_at(*scene, 0, 0.5).direction.x, 0);
}

TEST(Cameras, OrthographicRaysAreParallelOverThePinholeView) {
  // The view is what a pinhole camera with a 90 degree field sees on the plane through look_at,
  // 4 units away: 8 by 8, stretched to the film's 2:1.
  auto scene = with_camera(R"({"type": "orthographic", "position": [0, 0, 4], "look_at": [0, 0, 0], "fov": 90})");
  const Ray centre = ray_at(*scene, 0.5, 0.5), corner = ray_at(*scene, 0, 0);
  expect_near(centre.origin, Vec3(0, 0, 4));
  expect_near(centre.direction, Vec3(0, 0, -1));
  expect_near(corner.direction, Vec3(0, 0, -1));
  expect_near(corner.origin, Vec3(-8, 4, 4), 1e-9);
  EXPECT_NEAR(scene->camera().pixel_footprint(Vec3(0, 0, -100)), 8.0 / 4, 1e-9);
  // With its own plane the view is image_right by image_up, whatever the distance.
  auto given = with_camera(std::string(R"({"type": "orthographic", )") + kObliquePlane + "}");
  const Ray g = ray_at(*given, 1, 1);
  expect_near(g.origin, Vec3(1, 2, 3) + 0.5 * Vec3(-2, 0, 0) - 0.5 * Vec3(0, 1, 0.5));
  expect_near(g.direction, Vec3(0, 0, -1));
}

TEST(Cameras, ThinLensFocusesOnAPlaneParallelToAnObliqueImage) {
  auto scene = with_camera(std::string(R"({"type": "thin_lens", "aperture_radius": 0.3, "focus_distance": 6, )") +
                           kObliquePlane + "}");
  // The image plane's normal: (right x up) on the view side.
  const Vec3 axis = glm::normalize(Vec3(0, 1, -2));
  for (const Vec2 f : {Vec2(0.1, 0.2), Vec2(0.9, 0.6)}) {
    const Ray a = ray_at(*scene, f.x, f.y, Vec2(0.1, 0.3)), b = ray_at(*scene, f.x, f.y, Vec2(0.8, 0.9));
    // Each ray meets the plane of focus at the same point.
    auto on_focus = [&](const Ray& r) {
      const double t = (6 - glm::dot(r.origin - Vec3(1, 2, 3), axis)) / glm::dot(r.direction, axis);
      return r.origin + t * r.direction;
    };
    expect_near(on_focus(a), on_focus(b), 1e-9);
    EXPECT_GT(glm::length(a.origin - b.origin), 0.05);
  }
}

TEST(Cameras, AnImagePlaneNeedsBothVectorsApart) {
  EXPECT_NE(scene_error(R"({"camera": {"type": "pinhole", "image_right": [1, 0, 0]}})").find("image_up"),
            std::string::npos);
  EXPECT_NE(scene_error(R"({"camera": {"type": "pinhole", "image_right": [1, 0, 0], "image_up": [2, 0, 0]}})")
                .find("parallel"),
            std::string::npos);
}

}  // namespace
}  // namespace glint
