// Ray differentials through reflection and refraction (Igehy 1999) against the neighbouring rays
// themselves: a ray one small step over is traced exactly, reflected or refracted at its own
// hit, and must agree with the spawned ray's differential to first order. This checks the
// normal derivatives dn/du, dn/dv of every curved shape as well as the formulas.
#include "test_util.h"

#include "glint/contract/differentials.h"
#include "glint/math/optics.h"
#include "glint/math/sampling.h"

namespace glint::test {
namespace {

// The neighbour's offset, in direction and in origin. What the first-order differential leaves
// out is second order, so |differential - exact| / kStep shrinks in proportion to kStep.
double kStep = 1e-8;

// A ray from o along d whose x neighbour turns by kStep along a and whose y neighbour is moved
// by kStep along b, as a camera's pixel neighbours are.
Ray ray_with_neighbours(const Vec3& o, const Vec3& d) {
  Vec3 a, b;
  orthonormal_basis(glm::normalize(d), a, b);
  Ray r = ray(o, glm::normalize(d));
  r.has_differentials = true;
  r.rx_origin = o;
  r.rx_direction = glm::normalize(r.direction + kStep * a);
  r.ry_origin = o + kStep * b;
  r.ry_direction = r.direction;
  return r;
}

// The exact scattered ray of a neighbour: its own hit, its own normal.
bool exact_neighbour(const Scene& scene, const Ray& neighbour, const Hit& centre, bool refracted, double eta,
                     Ray& out) {
  Hit h;
  if (!scene.intersect(ray(neighbour.origin, neighbour.direction), h)) return false;
  if (h.front_face != centre.front_face || glm::dot(h.ng, centre.ng) < 0.99) return false;  // another face
  const Vec3 d = glm::normalize(neighbour.direction), n = h.facing_normal();
  if (refracted) {
    const auto t = refract(d, n, eta);
    if (!t) return false;
    out = ray(h.p, glm::normalize(*t));
  } else {
    out = ray(h.p, reflect(d, n));
  }
  return true;
}

struct Errors {
  int samples = 0;
  double direction = 0, origin = 0;  // worst |analytic - exact| / kStep
};

// Rays from `eye` at random points of the shape's bounds; `inside` starts them at the centre.
Errors check(const std::string& shape, bool refracted, double ior, bool zero_dndu = false, bool inside = false) {
  auto scene = single_shape(shape);
  Bounds3 b = scene->bounds();
  if (max_component(b.hi - b.lo) > 1e6) b = {Vec3(-2.0), Vec3(2.0)};  // a plane: aim at its middle
  const Vec3 centre = 0.5 * (b.lo + b.hi), size = b.hi - b.lo;
  Pcg32 rng(11);
  Errors e;
  for (int i = 0; i < 3000 && e.samples < 200; ++i) {
    const Vec3 aim = centre + 0.8 * size * (Vec3(rng.next_double(), rng.next_double(), rng.next_double()) - 0.5);
    const Vec3 eye = inside ? centre + Vec3(0.01, 0.02, 0.03) : centre + Vec3(0.7, 1.1, 2.5) * glm::length(size);
    const Ray r = ray_with_neighbours(eye, aim - eye);
    Hit h;
    if (!scene->intersect(r, h)) continue;
    if (std::abs(glm::dot(h.ng, r.direction)) < 0.2) continue;  // grazing: second order terms grow
    if (zero_dndu) h.dndu = h.dndv = Vec3(0.0);
    const double eta = h.front_face ? 1.0 / ior : ior;
    const Vec3 d = glm::normalize(r.direction), n = h.facing_normal();
    Ray spawned;
    if (refracted) {
      const auto t = refract(d, n, eta);
      if (!t) continue;
      spawned = spawn_refracted(h, r, glm::normalize(*t), eta);
    } else {
      spawned = spawn_reflected(h, r, reflect(d, n));
    }
    if (!spawned.has_differentials) continue;
    Ray ex, ey;
    if (!exact_neighbour(*scene, Ray{r.rx_origin, r.rx_direction}, h, refracted, eta, ex)) continue;
    if (!exact_neighbour(*scene, Ray{r.ry_origin, r.ry_direction}, h, refracted, eta, ey)) continue;
    ++e.samples;
    e.direction = std::max({e.direction, glm::length(spawned.rx_direction - ex.direction) / kStep,
                            glm::length(spawned.ry_direction - ey.direction) / kStep});
    e.origin = std::max({e.origin, glm::length(spawned.rx_origin - ex.origin) / kStep,
                         glm::length(spawned.ry_origin - ey.origin) / kStep});
  }
  return e;
}

// First order agreement: the neighbours differ by about kStep times O(1) to O(10); what is left
// is second order (kStep times curvature, times the distances) and rounding, under 3e-3 of the step
// (2.04e-3 is the worst seen, with clang's code).
void expect_first_order(const std::string& shape, bool refracted, double ior = 1.5, bool inside = false) {
  const Errors e = check(shape, refracted, ior, false, inside);
  EXPECT_GE(e.samples, 100) << shape;
  EXPECT_LT(e.direction, 3e-3) << shape;
  EXPECT_LT(e.origin, 3e-3) << shape;
}

TEST(Differentials, ReflectionOffSpheresOfEveryRadius) {
  for (const char* radius : {"0.25", "1", "7"})
    expect_first_order(std::string(R"({"type": "sphere", "radius": )") + radius + "}", false);
}

TEST(Differentials, WhatIsLeftIsSecondOrder) {
  // A tenth of the step leaves a tenth of the relative error: the first-order terms are exact.
  for (const bool refracted : {false, true}) {
    kStep = 1e-6;
    const Errors coarse = check(R"({"type": "sphere", "radius": 1})", refracted, 1.5);
    kStep = 1e-7;
    const Errors fine = check(R"({"type": "sphere", "radius": 1})", refracted, 1.5);
    kStep = 1e-8;
    EXPECT_NEAR(coarse.direction / fine.direction, 10, 0.5);
    EXPECT_NEAR(coarse.origin / fine.origin, 10, 0.5);
  }
}

TEST(Differentials, TheSphereTestFailsWithoutNormalDerivatives) {
  // The curvature term is most of the spread of a curved mirror's reflected rays.
  const Errors e = check(R"({"type": "sphere", "radius": 1})", false, 1.5, true);
  EXPECT_GE(e.samples, 100);
  EXPECT_GT(e.direction, 0.5);
}

TEST(Differentials, RefractionThroughAPlaneAndASphere) {
  expect_first_order(R"({"type": "plane", "normal": [0.2, 1, 0.1]})", true);
  expect_first_order(R"({"type": "sphere", "radius": 2})", true);
  expect_first_order(R"({"type": "sphere", "radius": 2})", true, 1.5, true);  // leaving it
  expect_first_order(R"({"type": "sphere", "radius": 1})", true, 0.7);
}

TEST(Differentials, NormalDerivativesOfEveryCurvedShape) {
  const std::string sheared = R"(, "transform": [{"matrix": [1, 0.4, 0, 0, 0, 1, 0.3, 0, 0.2, 0, 1, 0, 0, 0, 0, 1]},
      {"scale": [1, 2, 0.7]}])";
  for (const std::string& s : {
           std::string(R"({"type": "sphere", "radius": 1)") + sheared + "}",
           std::string(R"({"type": "torus", "major_radius": 1, "minor_radius": 0.4)") + sheared + "}",
           std::string(R"({"type": "cylinder", "base": [0, -1, 0], "cap": [0, 1, 0], "radius": 0.8})"),
           std::string(R"({"type": "cone", "base": [0, -1, 0], "base_radius": 1, "cap": [0, 1, 0], "cap_radius": 0.3})"),
           std::string(R"({"type": "quadric", "coefficients": [1, -1, 1, 0, 0, 0, 0, 0, 0, -0.5]})"),
           std::string(R"({"type": "csg", "operation": "difference", "shapes": [{"type": "sphere", "radius": 1},
               {"type": "sphere", "radius": 0.7, "center": [0.6, 0.3, 0.9]}]})"),
           std::string(R"({"type": "mesh", "positions": [-3, -3, 0, 3, -3, 0, 0, 3, 0], "indices": [0, 1, 2],
               "normals": [-0.5, -0.5, 1, 0.5, -0.5, 1, 0, 0.5, 1]})"),
       }) {
    expect_first_order(s, false);
    expect_first_order(s, true);
  }
}

TEST(Differentials, NoDifferentialsInNoneOut) {
  auto scene = single_shape(R"({"type": "sphere", "radius": 1})");
  Hit h;
  const Ray r = ray(Vec3(0, 0, 5), Vec3(0.1, 0, -1));
  ASSERT_TRUE(scene->intersect(r, h));
  EXPECT_FALSE(spawn_reflected(h, r, reflect(glm::normalize(r.direction), h.ns)).has_differentials);
}

}  // namespace
}  // namespace glint::test
