// The cameras' rays against the geometry of their frames: an image plane given outright (oblique
// or mirrored, as POV-Ray's direction, right and up), the orthographic view and the thin lens's
// plane of focus on such a frame, and the wide-angle projections' closed forms.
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


// The wide-angle cameras below look from the origin down -z with +x to the right and +y up, on an
// 8x4 film (a plane 2 wide and 1 high): film position (x, y) is u = x - 1/2, v = 1/2 - y.
std::unique_ptr<Scene> wide(const std::string& type, const std::string& extra = "") {
  return with_camera(R"({"type": ")" + type + R"(", "position": [0, 0, 0], "look_at": [0, 0, -1])" + extra + "}");
}
Vec3 spherical_direction(double azimuth, double elevation) {  // azimuth from -z toward +x
  return {std::sin(azimuth) * std::cos(elevation), std::sin(elevation), -std::cos(azimuth) * std::cos(elevation)};
}

TEST(Cameras, FisheyeAngleGrowsWithDistanceFromTheCentre) {
  auto scene = wide("fisheye", R"(, "angle": 180)");
  expect_near(ray_at(*scene, 0.5, 0.5).direction, Vec3(0, 0, -1));
  // On the plane 2 wide and 1 high, u = 0.125 lies 0.25 from the centre, half the circle's radius: 45 degrees.
  expect_near(ray_at(*scene, 0.625, 0.5).direction, spherical_direction(kPi / 4, 0), 1e-12);
  expect_near(ray_at(*scene, 0.5, 0.25).direction, spherical_direction(0, kPi / 4), 1e-12);
  // The circle is as wide as the plane is high: its edge looks sideways, and past it there is no image.
  expect_near(ray_at(*scene, 0.75, 0.5).direction, Vec3(1, 0, 0), 1e-12);
  EXPECT_TRUE(scene->camera().sees(Vec2(0.74, 0.5)));
  EXPECT_FALSE(scene->camera().sees(Vec2(0.76, 0.5)));
  EXPECT_FALSE(scene->camera().sees(Vec2(0.72, 0.05)));
  // 360 degrees sees straight back at the rim.
  expect_near(ray_at(*wide("fisheye", R"(, "angle": 360)"), 0.5, 0).direction, Vec3(0, 0, 1), 1e-12);
}

TEST(Cameras, UltraWideAngleMapsTheRectangleOntoItsQuartic) {
  auto scene = wide("ultra_wide_angle", R"(, "angle": 240)");
  // Horizontal angle u * 240, vertical v * 240 * (1 / 2) (height over width).
  const double a = -0.375 * radians(240.0), b = 0.25 * radians(120.0);
  const Ray r = ray_at(*scene, 0.125, 0.25);
  const Vec3 m(std::sin(a), std::sin(b), -std::cos(a) * std::cos(b));
  expect_near(r.direction, glm::normalize(m), 1e-12);
  // The unnormalised point lies on x^2 + y^2 + z^2 = x^2 y^2 + 1.
  EXPECT_NEAR(glm::dot(m, m), m.x * m.x * m.y * m.y + 1, 1e-12);
  EXPECT_TRUE(scene->camera().sees(Vec2(0, 0)));
}

TEST(Cameras, PanoramicAndSphericalAreLongitudeAndLatitude) {
  // Panoramic: 180 degrees each way on the ellipsoid of the frame's lengths (here 2, 1 and 1).
  const Ray p = ray_at(*wide("panoramic"), 0.75, 0.375);
  const double a = kPi / 4, e = kPi / 8;
  expect_near(p.direction, glm::normalize(Vec3(2 * std::sin(a) * std::cos(e), std::sin(e), -std::cos(a) * std::cos(e))),
              1e-12);
  // Spherical: the angles as given; the vertical one defaults to half the horizontal.
  auto sphere = wide("spherical", R"(, "angle": 300)");
  expect_near(ray_at(*sphere, 0.9, 0.1).direction, spherical_direction(0.4 * radians(300.0), 0.4 * radians(150.0)),
              1e-12);
  expect_near(ray_at(*sphere, 0, 0.5).direction, spherical_direction(-radians(150.0), 0), 1e-12);
}

TEST(Cameras, CylindersSweepAroundTheirAxisAndRunAlongIt) {
  // Vertical axis, fixed eye: around by u * angle, up by the plane's length v.
  const Ray v1 = ray_at(*wide("cylinder", R"(, "angle": 120)"), 0.25, 0.25);
  const double a = -0.25 * radians(120.0);
  expect_near(v1.origin, Vec3(0.0));
  expect_near(v1.direction, glm::normalize(Vec3(std::sin(a), 0.25, -std::cos(a))), 1e-12);
  // Horizontal axis, moving eye: the eye slides by u times the width; the rays turn by v * angle.
  const Ray h4 = ray_at(*wide("cylinder", R"(, "angle": 120, "axis": "horizontal", "eye": "moving")"), 0.25, 0.25);
  const double e = 0.25 * radians(120.0);
  expect_near(h4.origin, Vec3(-0.5, 0, 0), 1e-12);
  expect_near(h4.direction, Vec3(0, std::sin(e), -std::cos(e)), 1e-12);
  // Ray differentials follow the neighbouring pixel's eye as well.
  expect_near(h4.rx_origin, Vec3(-0.25, 0, 0), 1e-12);
}

}  // namespace
}  // namespace glint
