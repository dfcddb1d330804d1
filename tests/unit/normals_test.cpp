// Normals under non-uniform scale and shear: for every shape, the normal at a hit must be
// perpendicular to the surface around it, found numerically by tracing neighbouring parallel
// rays (a finite difference of the surface itself, not of the formula under test), and the
// tangents dp/du, dp/dv must lie in the surface.
#include "test_util.h"

#include "glint/math/sampling.h"

#include <cstdio>

namespace glint::test {
namespace {

// Rotation, shear and a 1:3:0.5 scale, then a translation: a normal transformed like a vector
// would visibly tilt off the surface.
constexpr const char* kSheared = R"([{"rotate": {"axis": [1, 2, 0.5], "angle": 35}},
    {"matrix": [1, 0.6, -0.3, 0,  0.2, 1, 0.4, 0,  0, -0.5, 1, 0,  0, 0, 0, 1]},
    {"scale": [1, 3, 0.5]}, {"translate": [0.3, -0.2, 0.1]}])";

struct Stats {
  int samples = 0;
  double worst_normal = 0, worst_tangent = 0;
};

Stats check_normals(const std::string& shape) {
  auto scene = single_shape(shape);
  const Bounds3 b = scene->bounds();
  const Vec3 centre = 0.5 * (b.lo + b.hi);
  const double size = glm::length(b.hi - b.lo);
  const double delta = 1e-8 * size;
  Pcg32 rng(3);
  Stats s;
  for (int i = 0; i < 4000 && s.samples < 300; ++i) {
    const Vec3 dir = sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double()));
    const Vec3 aim = centre + 0.35 * size * (Vec3(rng.next_double(), rng.next_double(), rng.next_double()) - 0.5);
    const Vec3 o = aim - 2 * size * dir;
    Hit h;
    if (!scene->intersect(ray(o, dir), h)) continue;
    Vec3 a, c;
    orthonormal_basis(dir, a, c);
    Hit h1, h2;
    if (!scene->intersect(ray(o + delta * a, dir), h1) || !scene->intersect(ray(o + delta * c, dir), h2)) continue;
    // Near an edge the neighbours may land on another face: only smooth neighbourhoods count.
    if (glm::dot(h1.ng, h.ng) < 0.999999 || glm::dot(h2.ng, h.ng) < 0.999999) continue;
    if (std::abs(glm::dot(dir, h.ng)) < 0.05) continue;  // grazing: the differences degenerate
    ++s.samples;
    for (const Vec3& q : {h1.p, h2.p})
      s.worst_normal = std::max(s.worst_normal, std::abs(glm::dot(h.ng, glm::normalize(q - h.p))));
    for (const Vec3& t : {h.dpdu, h.dpdv})
      if (glm::length(t) > 0) s.worst_tangent = std::max(s.worst_tangent, std::abs(glm::dot(h.ng, glm::normalize(t))));
  }
  return s;
}

std::string sheared(const std::string& body) { return "{" + body + R"(, "transform": )" + kSheared + "}"; }

void expect_perpendicular(const std::string& shape, double tangent_tolerance = 1e-9) {
  const Stats s = check_normals(sheared(shape));
  std::printf("  %d hits: |n . finite-difference tangent| <= %.2e, |n . dp/du| <= %.2e\n", s.samples, s.worst_normal,
              s.worst_tangent);
  EXPECT_GE(s.samples, 100) << shape;
  EXPECT_LT(s.worst_normal, 1e-5) << shape;  // curvature over 1e-8 of the size, and rounding
  EXPECT_LT(s.worst_tangent, tangent_tolerance) << shape;
}

TEST(NormalsUnderShear, Sphere) { expect_perpendicular(R"("type": "sphere", "radius": 0.8)"); }
TEST(NormalsUnderShear, Torus) {
  expect_perpendicular(R"("type": "torus", "major_radius": 1, "minor_radius": 0.35)");
}
TEST(NormalsUnderShear, Quadric) {  // an ellipsoid x^2 + 2y^2 + 3z^2 = 1
  expect_perpendicular(
      R"("type": "quadric", "coefficients": [1, 2, 3, 0, 0, 0, 0, 0, 0, -1], "bounds_min": [-1, -1, -1], "bounds_max": [1, 1, 1])");
}
TEST(NormalsUnderShear, Box) { expect_perpendicular(R"("type": "box", "min": [-1, -0.5, -0.3], "max": [1, 0.5, 0.3])"); }
TEST(NormalsUnderShear, Disc) { expect_perpendicular(R"("type": "disc", "radius": 1, "inner_radius": 0.3)"); }
TEST(NormalsUnderShear, Polygon) {
  expect_perpendicular(R"("type": "polygon", "points": [-1, 0, -1, 1, 0, -1, 0.2, 0, 0, 1, 0, 1, -1, 0, 1])");
}
TEST(NormalsUnderShear, Mesh) {  // a tetrahedron: flat faces, the geometric normal must follow
  expect_perpendicular(R"("type": "mesh", "positions": [0, 1, 0, -1, -0.5, -0.6, 1, -0.5, -0.6, 0, -0.5, 1],
      "indices": [0, 2, 1, 0, 3, 2, 0, 1, 3, 1, 2, 3])");
}
TEST(NormalsUnderShear, InstanceOfASphereAndATorus) {
  expect_perpendicular(R"("type": "instance", "transforms": [[{"translate": [0.5, 0, 0]}]],
      "shapes": [{"type": "sphere", "radius": 0.4}, {"type": "torus", "major_radius": 1, "minor_radius": 0.2}])");
}

TEST(NormalsUnderShear, PlaneAndItsTangents) {
  // A plane is unbounded: aim at a patch of it by hand.
  auto scene = single_shape(sheared(R"("type": "plane", "normal": [0, 1, 0.2])"));
  Pcg32 rng(5);
  int samples = 0;
  for (int i = 0; i < 200; ++i) {
    const Vec3 o(rng.next_double() * 4 - 2, 6, rng.next_double() * 4 - 2);
    const Vec3 dir = glm::normalize(Vec3(rng.next_double() - 0.5, -1, rng.next_double() - 0.5));
    Hit h, h1, h2;
    if (!scene->intersect(ray(o, dir), h)) continue;
    Vec3 a, c;
    orthonormal_basis(dir, a, c);
    ASSERT_TRUE(scene->intersect(ray(o + 1e-3 * a, dir), h1));
    ASSERT_TRUE(scene->intersect(ray(o + 1e-3 * c, dir), h2));
    EXPECT_LT(std::abs(glm::dot(h.ng, glm::normalize(h1.p - h.p))), 1e-9);
    EXPECT_LT(std::abs(glm::dot(h.ng, glm::normalize(h2.p - h.p))), 1e-9);
    EXPECT_LT(std::abs(glm::dot(h.ng, glm::normalize(h.dpdu))), 1e-9);
    ++samples;
  }
  EXPECT_GT(samples, 100);
}

}  // namespace
}  // namespace glint::test
