// Motion blur: shapes placed by transform at shutter open and transform_end at close. Pixel
// coverage against the analytic box-filtered motion, rotation by slerp (not matrix blending),
// moving meshes, still scenes untouched, shapes that cannot move.
#include "integrator_test_util.h"

#include "glint/math/transform_motion.h"

#include <functional>

namespace glint::test {
namespace {

// A black shape against a white background, seen nearly orthographically: a camera 100 units
// away whose 30 x 2 pixels cover x in [-1, 2], y in [-0.1, 0.1] of the plane z = 0.
std::string motion_scene(const std::string& shape) {
  return R"({"film": {"width": 30, "height": 2, "filter": "box"},
    "camera": {"type": "pinhole", "position": [0.5, 0, 100], "look_at": [0.5, 0, 0], "fov": 0.114591559},
    "integrator": {"type": "whitted"},
    "background": 1,
    "materials": {"black": {"type": "phong", "color": 0, "ambient": 0, "diffuse": 0}},
    "shapes": [)" + shape + R"(]})";
}

// The fraction of pixel (px, py) and of the shutter during which `inside(x, y, t)` holds: a
// midpoint rule over the pixel (x, y) and time, fine enough to be exact to about 1e-4.
double expected_coverage(int px, int py, const std::function<bool(double, double, double)>& inside) {
  const double x0 = -1 + 0.1 * px, y0 = 0.1 - 0.1 * (py + 1);
  const int n = 60, nt = 400;
  int hits = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < nt; ++k)
        hits += inside(x0 + 0.1 * (i + 0.5) / n, y0 + 0.1 * (j + 0.5) / n, (k + 0.5) / nt);
  return double(hits) / (double(n) * n * nt);
}

double profile_error(const std::string& shape, const std::function<bool(double, double, double)>& inside) {
  auto scene = scene_from_json(motion_scene(shape));
  const Film f = render_film(*scene, 1024);
  double worst = 0;
  for (int py = 0; py < 2; ++py)
    for (int px = 0; px < 30; ++px) {
      const double coverage = 1 - f.at(px, py).rgb.x;
      worst = std::max(worst, std::abs(coverage - expected_coverage(px, py, inside)));
    }
  return worst;
}

TEST(MotionBlur, MovingSphereCoversPixelsAsTheBoxFilteredMotion) {
  // A sphere of radius 0.25 moving from x = 0 to x = 1. 1024 samples of a coverage c have a
  // standard deviation of at most 0.5 / 32 = 0.016 unstratified; the tolerance is 0.02.
  const double worst = profile_error(
      R"({"type": "sphere", "center": [0, 0, 0], "radius": 0.25, "material": "black",
          "transform": [{"translate": [0, 0, 0]}], "transform_end": [{"translate": [1, 0, 0]}]})",
      [](double x, double y, double t) { return (x - t) * (x - t) + y * y < 0.0625; });
  std::printf("moving sphere: largest pixel coverage error %.4f\n", worst);
  EXPECT_LT(worst, 0.02);
}

TEST(MotionBlur, MovingMeshCoversPixelsAsTheBoxFilteredMotion) {
  const double worst = profile_error(
      R"({"type": "mesh", "material": "black",
          "positions": [-0.25, -0.25, 0, 0.25, -0.25, 0, 0.25, 0.25, 0, -0.25, 0.25, 0], "indices": [0, 1, 2, 0, 2, 3],
          "transform_end": [{"translate": [1, 0, 0]}]})",
      [](double x, double y, double t) { return std::abs(x - t) < 0.25 && std::abs(y) < 0.25; });
  std::printf("moving mesh: largest pixel coverage error %.4f\n", worst);
  EXPECT_LT(worst, 0.02);
}

// Whether a ray along -z through (x, y) at this time hits the scene.
bool hits_at(const Scene& scene, double x, double y, double time) {
  Ray r = ray(Vec3(x, y, 10), Vec3(0, 0, -1));
  r.time = time;
  Hit hit;
  return scene.intersect(r, hit);
}

TEST(MotionBlur, TurningShapesKeepTheirShape) {
  // A square of half-size 0.5 turning 90 degrees about z: at the start and end it reaches
  // x = 0.5, half way (45 degrees) its corner reaches 0.707. Blending the matrices instead would
  // shrink it to reach only 0.5 there. Both for an analytic box and for a mesh.
  for (const std::string shape :
       {std::string(R"({"type": "box", "min": [-0.5, -0.5, -0.1], "max": [0.5, 0.5, 0.1]})"),
        std::string(R"({"type": "mesh", "positions": [-0.5, -0.5, 0, 0.5, -0.5, 0, 0.5, 0.5, 0, -0.5, 0.5, 0],
                        "indices": [0, 1, 2, 0, 2, 3]})")}) {
    const std::string moving =
        shape.substr(0, shape.size() - 1) + R"(, "transform_end": [{"rotate": {"axis": [0, 0, 1], "angle": 90}}]})";
    auto scene = single_shape(moving);
    EXPECT_FALSE(hits_at(*scene, 0.6, 0, 0)) << shape;
    EXPECT_FALSE(hits_at(*scene, 0.6, 0, 1)) << shape;
    EXPECT_TRUE(hits_at(*scene, 0.6, 0, 0.5)) << shape;
    EXPECT_TRUE(hits_at(*scene, 0.69, 0, 0.5)) << shape;
    EXPECT_FALSE(hits_at(*scene, 0.72, 0, 0.5)) << shape;
    // And the hit reports the surface at that time: the normal of the face the ray meets.
    Ray r = ray(Vec3(0.0, 0.0, 10), Vec3(0, 0, -1));
    r.time = 0.5;
    Hit hit;
    ASSERT_TRUE(scene->intersect(r, hit));
    EXPECT_NEAR(std::abs(hit.ng.z), 1.0, 1e-9);
  }
}

TEST(MotionBlur, InterpolationSplitsTranslationRotationAndStretch) {
  // Translate, turn 90 degrees and stretch by 3 along x: half way, translated half, turned 45
  // degrees and stretched by 2.
  const Transform start;
  const Transform end = Transform::translate(Vec3(2, 0, 0)) * Transform::rotate(Vec3(0, 0, 1), 90) *
                        Transform::scale(Vec3(3, 1, 1));
  const TransformMotion motion(start, end);
  const Transform half = motion.at(0.5);
  const Transform want =
      Transform::translate(Vec3(1, 0, 0)) * Transform::rotate(Vec3(0, 0, 1), 45) * Transform::scale(Vec3(2, 1, 1));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(half.matrix()[c][r], want.matrix()[c][r], 1e-12);
  EXPECT_NEAR(motion.rotation_angle(), kPi / 2, 1e-12);
  // The swept box holds the object at every time.
  const Bounds3 object{Vec3(-1), Vec3(1)};
  const Bounds3 swept = motion.swept_bounds(object);
  for (int k = 0; k <= 100; ++k) {
    const Bounds3 b = motion.at(k / 100.0).bounds(object);
    for (int a = 0; a < 3; ++a) {
      EXPECT_LE(swept.lo[a], b.lo[a]);
      EXPECT_GE(swept.hi[a], b.hi[a]);
    }
  }
}

TEST(MotionBlur, PolarDecompositionOfAReflection) {
  Mat3 r, s;
  const Mat3 m = Mat3(Transform::rotate(Vec3(1, 2, 3), 30).matrix()) * Mat3(Transform::scale(Vec3(-2, 1, 0.5)).matrix());
  polar_decompose(m, r, s);
  EXPECT_NEAR(glm::determinant(r), 1.0, 1e-12);
  const Mat3 back = r * s;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[c][k], m[c][k], 1e-12);
}

TEST(MotionBlur, StillScenesAreUntouched) {
  // A moving shape behind the camera, in no ray's way: the render loop now draws shutter times,
  // after the pixel and lens samples, and the image stays the same to the bit.
  const std::string still = R"({"type": "sphere", "center": [0.3, 0, 0], "radius": 0.2, "material": "black"})";
  const std::string hidden = R"(, {"type": "sphere", "center": [0, 0, 200], "radius": 1,
      "transform_end": [{"translate": [1, 0, 0]}]})";
  auto a = scene_from_json(motion_scene(still));
  auto b = scene_from_json(motion_scene(still + hidden));
  EXPECT_EQ(red_channel(render_film(*a, 16)), red_channel(render_film(*b, 16)));
}

TEST(MotionBlur, ShapesThatCannotMoveSaySo) {
  const std::string instance = scene_error(motion_scene(R"({"type": "instance", "transforms": [[]],
      "shapes": [{"type": "sphere", "radius": 0.1}], "transform_end": [{"translate": [1, 0, 0]}]})"));
  EXPECT_NE(instance.find("cannot move"), std::string::npos) << instance;
  EXPECT_NE(instance.find("test.json:"), std::string::npos) << instance;
  EXPECT_NE(scene_error(motion_scene(R"({"type": "sphere", "transform": [{"scale": 1}],
                                        "transform_end": [{"scale": [-1, 1, 1]}]})"))
                .find("through zero"),
            std::string::npos);
}

}  // namespace
}  // namespace glint::test
