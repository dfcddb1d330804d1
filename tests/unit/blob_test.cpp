// The blob against its field's closed forms: one sphere component's surface at
// R sqrt(1 - sqrt(t / s)), two components meeting where their fields sum to the threshold, a
// cylinder component's side and caps, a scaled component (an ellipsoid), a negative component's
// dent, normals from the field's gradient, CSG crossings, and bad parameters.
#include "test_util.h"

#include "glint/math/sampling.h"

namespace glint::test {
namespace {

TEST(Blob, OneSphereComponentIsASphere) {
  auto scene = single_shape(R"({"type": "blob", "threshold": 0.5, "spheres": [0, 0, 0, 2, 2]})");
  const double r = 2 * std::sqrt(1 - std::sqrt(0.25));
  Pcg32 rng(9);
  int hits = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec3 o = 6.0 * sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double()));
    Hit h;
    if (!scene->intersect(ray(o, glm::normalize(Vec3(rng.next_double() - 0.5, 0, 0.2) - o)), h)) continue;
    ++hits;
    EXPECT_NEAR(glm::length(h.p), r, 1e-9);
    EXPECT_NEAR(glm::length(h.ng - glm::normalize(h.p)), 0, 1e-9);
  }
  EXPECT_GT(hits, 250);
}

TEST(Blob, ComponentsAddAndSubtract) {
  // Two unit-strength spheres of radius 1 at x = -0.5 and 0.5, threshold 0.6: on the x axis
  // between them each adds (1 - d^2)^2, at x = 0 twice (1 - 0.25)^2 = 1.125 > 0.6: joined.
  auto joined = single_shape(R"({"type": "blob", "threshold": 0.6, "spheres": [-0.5, 0, 0, 1, 1, 0.5, 0, 0, 1, 1]})");
  Hit h;
  ASSERT_TRUE(joined->intersect(ray(Vec3(0, 5, 0), Vec3(0, -1, 0)), h));
  // Above the middle: 2 (1 - 0.25 - y^2)^2 = 0.6.
  EXPECT_NEAR(h.p.y, std::sqrt(0.75 - std::sqrt(0.3)), 1e-9);
  // A negative component over the middle pushes the surface down, to where
  // 2 (0.75 - y^2)^2 - 0.3 (1 - y^2)^2 = 0.6.
  auto dented = single_shape(R"({"type": "blob", "threshold": 0.6,
                                 "spheres": [-0.5, 0, 0, 1, 1, 0.5, 0, 0, 1, 1, 0, 0, 0, 1, -0.3]})");
  ASSERT_TRUE(dented->intersect(ray(Vec3(0, 5, 0), Vec3(0, -1, 0)), h));
  const double y = h.p.y, u = 0.75 - y * y, v = 1 - y * y;
  EXPECT_NEAR(2 * u * u - 0.3 * v * v, 0.6, 1e-9);
  EXPECT_LT(y, std::sqrt(0.75 - std::sqrt(0.3)));
}

TEST(Blob, ACylinderComponentHasHemisphericalCaps) {
  auto scene = single_shape(R"({"type": "blob", "threshold": 0.5, "cylinders": [-2, 0, 0, 2, 0, 0, 1, 2]})");
  const double r = std::sqrt(1 - std::sqrt(0.25));
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(1, 5, 0), Vec3(0, -1, 0)), h));  // the side
  EXPECT_NEAR(h.p.y, r, 1e-9);
  ASSERT_TRUE(scene->intersect(ray(Vec3(9, 0, 0), Vec3(-1, 0, 0)), h));  // the cap
  EXPECT_NEAR(h.p.x, 2 + r, 1e-9);
  ASSERT_TRUE(scene->intersect(ray(Vec3(2.3, 5, 0), Vec3(0, -1, 0)), h));  // over the cap
  EXPECT_NEAR(h.p.y, std::sqrt(r * r - 0.09), 1e-9);
}

TEST(Blob, AFramedComponentIsStretched) {
  auto scene = single_shape(R"({"type": "blob", "threshold": 0.5, "spheres": [0, 0, 0, 1, 2],
                                "frames": [[{"scale": [3, 1, 1]}]]})");
  const double r = std::sqrt(1 - std::sqrt(0.25));
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(9, 0, 0), Vec3(-1, 0, 0)), h));
  EXPECT_NEAR(h.p.x, 3 * r, 1e-9);
  ASSERT_TRUE(scene->intersect(ray(Vec3(0, 9, 0), Vec3(0, -1, 0)), h));
  EXPECT_NEAR(h.p.y, r, 1e-9);
}

TEST(Blob, CsgSeesTheSolid) {
  auto scene = single_shape(R"({"type": "csg", "operation": "difference", "shapes": [
      {"type": "blob", "threshold": 0.5, "spheres": [0, 0, 0, 2, 2]},
      {"type": "box", "min": [-5, -5, 0], "max": [5, 5, 5]}]})");
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(0.2, 0, 9), Vec3(0, 0, -1)), h));
  EXPECT_NEAR(h.p.z, 0, 1e-9);  // the cut face
  EXPECT_NEAR(glm::length(h.ng - Vec3(0, 0, 1)), 0, 1e-12);
}

TEST(Blob, BadParametersAreRefused) {
  auto error = [](const std::string& blob) {
    return scene_error(R"({"camera": {"type": "pinhole"}, "shapes": [)" + blob + "]}");
  };
  EXPECT_NE(error(R"({"type": "blob", "spheres": [0, 0, 0, 1]})").find("5 numbers per sphere"), std::string::npos);
  EXPECT_NE(error(R"({"type": "blob"})").find("at least one sphere or cylinder"), std::string::npos);
  EXPECT_NE(error(R"({"type": "blob", "cylinders": [0, 0, 0, 0, 0, 0, 1, 1]})").find("must differ"), std::string::npos);
  EXPECT_NE(error(R"({"type": "blob", "spheres": [0, 0, 0, 1, 1], "frames": []})").find("one transform per component"),
            std::string::npos);
}

}  // namespace
}  // namespace glint::test
