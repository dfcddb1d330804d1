// CSG and the closed primitives it takes (cylinder, cone and the crossings of sphere, box, torus and
// plane), against analytic answers.
#include "test_util.h"

#include "glint/math/optics.h"
#include "glint/math/sampling.h"

namespace glint::test {
namespace {

// The world-space crossings of the one shape in a scene.
std::vector<Crossing> crossings_of(const Scene& scene, const Ray& r) {
  const auto* s = dynamic_cast<const AnalyticShape*>(scene.shapes().at(0).get());
  EXPECT_NE(s, nullptr);
  std::vector<Crossing> out;
  if (s) s->crossings(r, out);
  return out;
}

// Every hit along a ray, following it through surface after surface by spawned rays.
std::vector<Hit> all_hits(const Scene& scene, Ray r, int limit = 16) {
  std::vector<Hit> hits;
  Hit h;
  while (int(hits.size()) < limit && scene.intersect(r, h)) {
    hits.push_back(h);
    r = h.spawn(r.direction);
  }
  return hits;
}

std::string two_spheres(const std::string& op) {
  return R"({"type": "csg", "operation": ")" + op + R"(", "shapes": [
      {"type": "sphere", "center": [-0.5, 0, 0]}, {"type": "sphere", "center": [0.5, 0, 0]}]})";
}

TEST(CsgPrimitives, ClosedShapesListEveryCrossingOfTheWholeLine) {
  // A ray starting between the roots still lists both, with the entering one first.
  auto sphere = single_shape(R"({"type": "sphere", "radius": 2})");
  auto c = crossings_of(*sphere, ray(Vec3(0, 0, 0), Vec3(1, 0, 0)));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c[0].t, -2);
  EXPECT_TRUE(c[0].entering);
  EXPECT_DOUBLE_EQ(c[1].t, 2);
  EXPECT_FALSE(c[1].entering);
  auto box = single_shape(R"({"type": "box", "min": [-1, -2, -3], "max": [1, 2, 3]})");
  c = crossings_of(*box, ray(Vec3(0, 10, 0), Vec3(0, -2, 0)));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c[0].t, 4);
  EXPECT_DOUBLE_EQ(c[1].t, 6);
  // The torus across its ring: four crossings, alternating; through the hole: none.
  auto torus = single_shape(R"({"type": "torus", "major_radius": 1.5, "minor_radius": 0.4})");
  c = crossings_of(*torus, ray(Vec3(0, 0, 0), Vec3(1, 0, 0)));
  ASSERT_EQ(c.size(), 4u);
  const double expect[4] = {-1.9, -1.1, 1.1, 1.9};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(c[i].t, expect[i], 1e-12);
    EXPECT_EQ(c[i].entering, i % 2 == 0);
  }
  EXPECT_TRUE(crossings_of(*torus, ray(Vec3(0, 5, 0), Vec3(0, -1, 0))).empty());
  // A plane is a half-space below its normal: one crossing, leaving it when going along the normal.
  auto plane = single_shape(R"({"type": "plane", "normal": [0, 1, 0], "offset": 1})");
  c = crossings_of(*plane, ray(Vec3(0, -1, 0), Vec3(0, 1, 0)));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_DOUBLE_EQ(c[0].t, 2);
  EXPECT_FALSE(c[0].entering);
  c = crossings_of(*plane, ray(Vec3(0, 0, 0), Vec3(1, 0, 0)));  // parallel, inside: from -infinity
  ASSERT_EQ(c.size(), 1u);
  EXPECT_TRUE(c[0].entering);
  EXPECT_EQ(c[0].t, -kInfinity);
  EXPECT_TRUE(crossings_of(*plane, ray(Vec3(0, 2, 0), Vec3(1, 0, 0))).empty());
}

TEST(Csg, SphereSphereLensEntersAndLeavesWhereComputedByHand) {
  // Unit spheres at x = -0.5 and x = 0.5 overlap in a lens; at height y the lens spans
  // |x| <= sqrt(1 - y^2) - 0.5, its left face on the right sphere.
  auto scene = single_shape(two_spheres("intersection"));
  for (const double y : {0.0, 0.3, 0.8}) {
    const double half = std::sqrt(1 - y * y) - 0.5;
    const auto hits = all_hits(*scene, ray(Vec3(-5, y, 0), Vec3(1, 0, 0)));
    ASSERT_EQ(hits.size(), 2u) << y;
    EXPECT_NEAR(hits[0].p.x, -half, 1e-14);
    EXPECT_NEAR(hits[1].p.x, half, 1e-14);
    EXPECT_NEAR(glm::length(hits[0].ng - Vec3(-half - 0.5, y, 0)), 0, 1e-13);  // the right sphere's normal
    EXPECT_NEAR(glm::length(hits[1].ng - Vec3(half + 0.5, y, 0)), 0, 1e-13);
    EXPECT_TRUE(hits[0].front_face);
    EXPECT_FALSE(hits[1].front_face);
  }
  Hit h;  // above the lens (its rim is at y = sqrt(0.75)) but inside both spheres' bounds
  EXPECT_FALSE(scene->intersect(ray(Vec3(-5, 0.9, 0), Vec3(1, 0, 0)), h));
}

TEST(Csg, UnionKeepsInnerSurfacesAndMergeDropsThem) {
  const Ray along = ray(Vec3(-5, 0, 0), Vec3(1, 0, 0));
  const auto u = all_hits(*single_shape(two_spheres("union")), along);
  ASSERT_EQ(u.size(), 4u);
  const double expect[4] = {-1.5, -0.5, 0.5, 1.5};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(u[i].p.x, expect[i], 1e-14);
  const auto m = all_hits(*single_shape(two_spheres("merge")), along);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(m[0].p.x, -1.5, 1e-14);
  EXPECT_NEAR(m[1].p.x, 1.5, 1e-14);
  // Starting inside both: union meets the left sphere's far side, merge only the outer skin.
  Hit h;
  ASSERT_TRUE(single_shape(two_spheres("union"))->intersect(ray(Vec3(0, 0, 0), Vec3(1, 0, 0)), h));
  EXPECT_NEAR(h.p.x, 0.5, 1e-14);
  ASSERT_TRUE(single_shape(two_spheres("merge"))->intersect(ray(Vec3(0, 0, 0), Vec3(1, 0, 0)), h));
  EXPECT_NEAR(h.p.x, 1.5, 1e-14);
}

TEST(Csg, BoxMinusSphereExposesTheSphereWithAnInwardNormal) {
  auto scene = single_shape(R"({"type": "csg", "operation": "difference", "shapes": [
      {"type": "box"}, {"type": "sphere", "radius": 1.2}]})");
  // Along y = 0.8: solid for |x| in [sqrt(1.44 - 0.64), 1], a cavity between.
  const double x = std::sqrt(0.8);
  const auto hits = all_hits(*scene, ray(Vec3(-5, 0.8, 0), Vec3(1, 0, 0)));
  ASSERT_EQ(hits.size(), 4u);
  const double expect[4] = {-1, -x, x, 1};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(hits[i].p.x, expect[i], 1e-14);
  // The sphere's outward normal at (-x, 0.8, 0) is (-x, 0.8, 0) / 1.2; the cavity wall faces into it.
  EXPECT_NEAR(glm::length(hits[1].ng - Vec3(x, -0.8, 0) / 1.2), 0, 1e-13);
  EXPECT_FALSE(hits[1].front_face);  // the ray leaves the solid there
  EXPECT_NEAR(glm::length(hits[2].ng - Vec3(-x, -0.8, 0) / 1.2), 0, 1e-13);
  EXPECT_TRUE(hits[2].front_face);
  // Through the centre the sphere removes everything; from inside the cavity the wall faces the ray.
  Hit h;
  EXPECT_FALSE(scene->intersect(ray(Vec3(-5, 0, 0), Vec3(1, 0, 0)), h));
  auto hollow = single_shape(R"({"type": "csg", "operation": "difference", "shapes": [
      {"type": "box", "min": [-2, -2, -2], "max": [2, 2, 2]}, {"type": "sphere"}]})");
  ASSERT_TRUE(hollow->intersect(ray(Vec3(0, 0, 0), Vec3(1, 0, 0)), h));
  EXPECT_NEAR(h.p.x, 1, 1e-15);
  EXPECT_NEAR(glm::length(h.ng - Vec3(-1, 0, 0)), 0, 1e-15);
  EXPECT_TRUE(h.front_face);
}

// The first hit of two scenes agrees for random rays at the box: same t and normal (or both miss).
void expect_same_shape(const Scene& a, const Scene& b, int seed) {
  Pcg32 rng(seed);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 o = 4.0 * glm::normalize(Vec3(rng.next_double() - 0.5, rng.next_double() - 0.5, rng.next_double() - 0.5));
    const Vec3 aim(rng.next_double() * 2 - 1, rng.next_double() * 2 - 1, rng.next_double() * 2 - 1);
    Hit ha, hb;
    const bool in_a = a.intersect(ray(o, aim - o), ha), in_b = b.intersect(ray(o, aim - o), hb);
    ASSERT_EQ(in_a, in_b) << i;
    if (!in_a) continue;
    ++hits;
    EXPECT_NEAR(ha.t, hb.t, 1e-12) << "seed " << seed << " ray " << i;
    EXPECT_NEAR(glm::length(ha.ng - hb.ng), 0, 1e-12);
  }
  EXPECT_GT(hits, 1000);
}

TEST(Csg, NestedAndInverseObeyDeMorgan) {
  // A - B = A and not B.
  auto difference = single_shape(R"({"type": "csg", "operation": "difference", "shapes": [
      {"type": "box"}, {"type": "sphere", "radius": 1.3}, {"type": "cylinder", "base": [0, 0, -2], "cap": [0, 0, 2], "radius": 0.4}]})");
  auto with_inverse = single_shape(R"({"type": "csg", "operation": "intersection", "shapes": [
      {"type": "box"},
      {"type": "csg", "operation": "merge", "inverse": true, "shapes": [
          {"type": "sphere", "radius": 1.3}, {"type": "cylinder", "base": [0, 0, -2], "cap": [0, 0, 2], "radius": 0.4}]}]})");
  expect_same_shape(*difference, *with_inverse, 3);
  // Not (not A and not B) = A or B, three levels deep and transformed.
  auto merged = single_shape(R"({"type": "csg", "operation": "merge", "transform": [{"rotate": {"axis": [1, 1, 0], "angle": 30}}], "shapes": [
      {"type": "box", "min": [-1, -1, -0.2], "max": [1, 1, 0.2]}, {"type": "sphere", "center": [0.5, 0.5, 0], "radius": 0.6}]})");
  auto de_morgan = single_shape(R"({"type": "csg", "operation": "intersection", "inverse": true, "transform": [{"rotate": {"axis": [1, 1, 0], "angle": 30}}], "shapes": [
      {"type": "csg", "operation": "union", "inverse": true, "shapes": [{"type": "box", "min": [-1, -1, -0.2], "max": [1, 1, 0.2]}]},
      {"type": "csg", "operation": "intersection", "inverse": true, "shapes": [
          {"type": "csg", "operation": "union", "shapes": [{"type": "sphere", "center": [0.5, 0.5, 0], "radius": 0.6}]}]}]})");
  expect_same_shape(*merged, *de_morgan, 4);
}

TEST(Csg, CoplanarFacesGiveOneAnswerWithoutSpeckle) {
  // A pocket cut from the top of a box, sharing the top face. The cutter is placed once by its
  // corners and once by a transform, so its face's t differs from the box's by rounding.
  for (const char* cutter :
       {R"({"type": "box", "min": [-0.5, -0.5, 0], "max": [0.5, 0.5, 1]})",
        R"({"type": "box", "min": [-0.25, -0.25, -0.25], "max": [0.25, 0.25, 0.25], "transform": [{"scale": [2, 2, 2]}, {"rotate": {"axis": [0, 0, 1], "angle": 90}}, {"translate": [1e-17, 0.1, 0.5]}]})"}) {
    auto scene = single_shape(R"({"type": "csg", "operation": "difference", "shapes": [{"type": "box"}, )" +
                              std::string(cutter) + "]}");
    const double y_shift = std::string(cutter).find("translate") != std::string::npos ? 0.1 : 0.0;
    Pcg32 rng(9);
    for (int i = 0; i < 2000; ++i) {
      const Vec3 target(rng.next_double() * 1.8 - 0.9, rng.next_double() * 1.8 - 0.9, 1);
      const Vec3 o = target + Vec3(rng.next_double() - 0.5, rng.next_double() - 0.5, 3);
      Hit h;
      ASSERT_TRUE(scene->intersect(ray(o, target - o), h));
      const bool in_pocket = std::abs(target.x) < 0.499 && std::abs(target.y - y_shift) < 0.499;
      const bool near_edge = !in_pocket && std::abs(target.x) < 0.501 && std::abs(target.y - y_shift) < 0.501;
      if (near_edge) continue;
      if (in_pocket) {  // the pocket's floor or walls, never a skin across its mouth
        EXPECT_LT(h.p.z, 1 - 1e-6) << i;
      } else {
        EXPECT_NEAR(h.p.z, 1, 1e-12) << i;
        EXPECT_NEAR(h.ng.z, 1, 1e-12);
      }
    }
    Hit h;  // straight down the middle: the floor at z = 0, facing up
    ASSERT_TRUE(scene->intersect(ray(Vec3(0, y_shift, 5), Vec3(0, 0, -1)), h));
    EXPECT_NEAR(h.p.z, 0, 1e-12);
    EXPECT_NEAR(h.ng.z, 1, 1e-12);
  }
  // A box minus itself is empty; two boxes sharing a face merge without a wall between them.
  auto empty = single_shape(R"({"type": "csg", "operation": "difference", "shapes": [{"type": "box"}, {"type": "box"}]})");
  Pcg32 rng(2);
  for (int i = 0; i < 500; ++i) {
    const Vec3 o(rng.next_double() * 4 - 2, rng.next_double() * 4 - 2, 5);
    Hit h;
    EXPECT_FALSE(empty->intersect(ray(o, Vec3(rng.next_double() - 0.5, rng.next_double() - 0.5, -1)), h));
  }
  auto merged = single_shape(R"({"type": "csg", "operation": "merge", "shapes": [
      {"type": "box", "min": [-1, -1, -1], "max": [0, 1, 1]}, {"type": "box", "min": [0, -1, -1], "max": [1, 1, 1]}]})");
  const auto hits = all_hits(*merged, ray(Vec3(-5, 0.3, 0.2), Vec3(1, 0, 0)));
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_DOUBLE_EQ(hits[0].p.x, -1);
  EXPECT_DOUBLE_EQ(hits[1].p.x, 1);
}

TEST(Csg, GrazingRaysHitOnlyRealSurfaces) {
  // The left sphere touches y = 1 at (-0.5, 1, 0), inside the small sphere; merge drops it.
  auto scene = single_shape(R"({"type": "csg", "operation": "merge", "shapes": [
      {"type": "sphere", "center": [-0.5, 0, 0]}, {"type": "sphere", "center": [-0.5, 1, 0], "radius": 0.5}]})");
  const auto hits = all_hits(*scene, ray(Vec3(-5, 1, 0), Vec3(1, 0, 0)));
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_NEAR(hits[0].p.x, -1, 1e-14);
  EXPECT_NEAR(hits[1].p.x, 0, 1e-14);
  // Rays skimming a lens's rim and a box's faces: whatever they hit lies on an operand's surface.
  auto lens = single_shape(two_spheres("intersection"));
  auto carved = single_shape(R"({"type": "csg", "operation": "difference", "shapes": [{"type": "box"}, {"type": "sphere", "center": [1, 1, 0]}]})");
  const double rim = std::sqrt(0.75);
  for (int i = -50; i <= 50; ++i) {
    const double y = rim + i * 1e-13;
    Hit h;
    if (lens->intersect(ray(Vec3(-5, y, 0), Vec3(1, 0, 0)), h)) {
      EXPECT_TRUE(is_finite(h.p) && is_finite(h.ng));
      EXPECT_NEAR(std::min(glm::length(h.p - Vec3(-0.5, 0, 0)), glm::length(h.p - Vec3(0.5, 0, 0))), 1, 1e-12);
    }
    for (const double z : {1.0, std::nextafter(1.0, 2.0), std::nextafter(1.0, 0.0)})
      if (carved->intersect(ray(Vec3(-5, 0.2 + i * 1e-3, z), Vec3(1, 0, 0)), h)) {
        EXPECT_TRUE(is_finite(h.p) && is_finite(h.ng));
        const bool on_box = std::abs(max_component(glm::abs(h.p)) - 1) < 1e-12;
        const bool on_sphere = std::abs(glm::length(h.p - Vec3(1, 1, 0)) - 1) < 1e-12;
        EXPECT_TRUE(on_box || on_sphere) << h.p.x << " " << h.p.y << " " << h.p.z;
      }
  }
}

TEST(Csg, RaysLeavingTheSurfaceDoNotMeetItAgain) {
  const std::string shapes[] = {
      two_spheres("intersection"), two_spheres("union"), two_spheres("merge"),
      R"({"type": "csg", "operation": "difference", "transform": [{"translate": [1000, 0, 0]}], "shapes": [{"type": "box"}, {"type": "sphere", "radius": 1.2}]})",
      R"({"type": "csg", "operation": "difference", "shapes": [{"type": "cylinder", "radius": 0.8}, {"type": "cone", "base": [0, 0.2, 0], "base_radius": 0.6, "cap": [0, 1.5, 0]}]})"};
  for (const auto& text : shapes) {
    auto scene = single_shape(text);
    const double x0 = text.find("1000") != std::string::npos ? 1000 : 0;
    Pcg32 rng(21);
    int hits = 0, self = 0;
    for (int i = 0; i < 3000; ++i) {
      const Vec3 o = Vec3(x0, 0.3, 0) + 4.0 * glm::normalize(Vec3(rng.next_double() - 0.5, rng.next_double() - 0.5, rng.next_double() - 0.5));
      const Vec3 aim = Vec3(x0, 0.3, 0) + Vec3(rng.next_double() * 2 - 1, rng.next_double() * 2 - 1, rng.next_double() * 2 - 1);
      Hit h;
      if (!scene->intersect(ray(o, glm::normalize(aim - o)), h)) continue;
      ++hits;
      // Onwards (refraction without bending), back (reflection) and along the normal.
      for (const Vec3& d : {-h.wo, h.wo, h.ng, -h.ng}) {
        Hit again;
        if (scene->intersect(h.spawn(d), again) && again.t < 1e-7) ++self;
      }
    }
    EXPECT_GT(hits, 500) << text;
    EXPECT_EQ(self, 0) << text;
  }
}

TEST(Csg, GlassLensFocusesAtTheThickLensFocalLength) {
  // A biconvex lens, the intersection of two spheres of radius R whose vertices are d apart.
  const double R = 2, d = 0.5, n = 1.5;
  auto scene = single_shape(R"({"type": "csg", "operation": "intersection", "shapes": [
      {"type": "sphere", "center": [0, 0, 1.75], "radius": 2}, {"type": "sphere", "center": [0, 0, -1.75], "radius": 2}]})");
  // Lensmaker's equation with R1 = R, R2 = -R; the back focal distance is measured from the rear vertex.
  const double power = (n - 1) * (2 / R - (n - 1) * d / (n * R * R));
  const double f = 1 / power, back_focus = f * (1 - (n - 1) * d / (n * R));
  for (const double height : {1e-3, 2e-3}) {
    Ray r = ray(Vec3(height, 0, -5), Vec3(0, 0, 1));
    for (int surface = 0; surface < 2; ++surface) {
      Hit h;
      ASSERT_TRUE(scene->intersect(r, h));
      const auto bent = refract(glm::normalize(r.direction), h.facing_normal(), h.front_face ? 1 / n : n);
      ASSERT_TRUE(bent.has_value());
      r = h.spawn(*bent);
    }
    const double focus_z = r.origin.z - r.origin.x * r.direction.z / r.direction.x;  // where it crosses the axis
    EXPECT_NEAR(focus_z, d / 2 + back_focus, 2e-5) << height;
  }
  EXPECT_NEAR(back_focus, 1.913043478, 1e-9);  // 44/23
}

TEST(Csg, PartsKeepTheirMaterialsAndGlassCastsFilteredShadows) {
  auto scene = scene_from_json(R"({"film": {"width": 8, "height": 8},
    "camera": {"type": "pinhole", "position": [0, 0, 10], "look_at": [0, 0, 0]},
    "materials": {"red": {"type": "phong", "color": [1, 0, 0]}, "glass": {"type": "glass"}},
    "shapes": [{"type": "csg", "operation": "union", "material": "red", "shapes": [
        {"type": "sphere", "center": [-2, 0, 0], "material": "glass"}, {"type": "sphere", "center": [2, 0, 0]}]}]})");
  const Shape& csg = *scene->shapes().at(0);
  EXPECT_TRUE(csg.transparent());
  EXPECT_FALSE(csg.has_part_materials());  // the right sphere uses the csg's
  Hit left, right;
  ASSERT_TRUE(scene->intersect(ray(Vec3(-2, 0, 5), Vec3(0, 0, -1)), left));
  ASSERT_TRUE(scene->intersect(ray(Vec3(2, 0, 5), Vec3(0, 0, -1)), right));
  EXPECT_EQ(left.material->lobes() & kLobeTransmission, kLobeTransmission);
  EXPECT_EQ(right.material, csg.material());
  // A shadow ray through the glass sphere is filtered, not blocked; through the red one, blocked.
  LightSample light;
  light.position = Vec3(-2, 0, 5);
  light.infinite = false;
  Hit floor;
  floor.p = Vec3(-2, 0, -5);
  floor.ng = floor.ns = Vec3(0, 0, 1);
  EXPECT_GT(max_component(scene->transmittance(floor, light)), 0.5);
  floor.p = light.position = Vec3(2, 0, -5);
  light.position = Vec3(2, 0, 5);
  EXPECT_EQ(max_component(scene->transmittance(floor, light)), 0);
}

// Finite differences: the surface derivatives and the normal of any closed analytic hit.
void expect_consistent_surface(const Scene& scene, const Hit& h, std::function<double(const Vec3&)> implicit) {
  const double step = 1e-6;
  const Vec3 grad(
      (implicit(h.p + Vec3(step, 0, 0)) - implicit(h.p - Vec3(step, 0, 0))) / (2 * step),
      (implicit(h.p + Vec3(0, step, 0)) - implicit(h.p - Vec3(0, step, 0))) / (2 * step),
      (implicit(h.p + Vec3(0, 0, step)) - implicit(h.p - Vec3(0, 0, step))) / (2 * step));
  EXPECT_NEAR(glm::length(h.ng - glm::normalize(grad)), 0, 1e-6);
  // Nearby surface points, found by rays along the normal, move by dp/du du and dp/dv dv.
  const double du = 1e-5;
  for (int axis = 0; axis < 2; ++axis) {
    const Vec3 dp = axis == 0 ? h.dpdu : h.dpdv;
    if (glm::length(dp) < 1e-9) continue;
    const Vec3 guess = h.p + du * dp;
    Hit next;
    ASSERT_TRUE(scene.intersect(ray(guess + 1e-3 * h.ng, -h.ng), next));
    const Vec2 duv = (next.uv - h.uv) / du;
    EXPECT_NEAR(duv[axis], 1, 2e-3) << axis;
    EXPECT_NEAR(duv[1 - axis], 0, 2e-3) << axis;
    EXPECT_NEAR(glm::length(next.p - guess), 0, 1e-8 * (1 + glm::length(dp)));
  }
}

TEST(CylinderCone, HitsNormalsAndDerivativesAgreeWithTheirEquations) {
  // A tilted cylinder from (1, 0, 0) to (1, 2, 1), radius 0.5, and a frustum along the same axis.
  const Vec3 base(1, 0, 0), cap(1, 2, 1), axis = glm::normalize(cap - base);
  const double height = glm::length(cap - base);
  auto radial = [&](const Vec3& p) { const Vec3 q = p - base; return glm::length(q - glm::dot(q, axis) * axis); };
  auto along = [&](const Vec3& p) { return glm::dot(p - base, axis); };
  auto cylinder = single_shape(R"({"type": "cylinder", "base": [1, 0, 0], "cap": [1, 2, 1], "radius": 0.5})");
  auto cone = single_shape(R"({"type": "cone", "base": [1, 0, 0], "base_radius": 0.8, "cap": [1, 2, 1], "cap_radius": 0.3})");
  auto cone_radius = [&](double s) { return 0.8 + (0.3 - 0.8) * s / height; };
  Pcg32 rng(17);
  int sides = 0, caps = 0;
  for (int i = 0; i < 800; ++i) {
    const Vec3 o = Vec3(1, 1, 0.5) + 5.0 * glm::normalize(Vec3(rng.next_double() - 0.5, rng.next_double() - 0.5, rng.next_double() - 0.5));
    const Vec3 aim = base + (rng.next_double() * 1.2 - 0.1) * (cap - base) + Vec3(rng.next_double() - 0.5, 0, rng.next_double() - 0.5);
    for (int which = 0; which < 2; ++which) {
      const Scene& scene = which == 0 ? *cylinder : *cone;
      Hit h;
      if (!scene.intersect(ray(o, glm::normalize(aim - o)), h)) continue;
      const double s = along(h.p), r = radial(h.p);
      const double r_side = which == 0 ? 0.5 : cone_radius(s);
      const bool on_side = std::abs(r - r_side) < 1e-12 && s > -1e-12 && s < height + 1e-12;
      const bool on_cap = (std::abs(s) < 1e-12 || std::abs(s - height) < 1e-12) && r <= r_side + 1e-12;
      ASSERT_TRUE(on_side || on_cap) << which << " s " << s << " r " << r;
      // Stay clear of the rims, where the finite differences would step onto the other face.
      if (std::abs(r - r_side) < 1e-3 && (s < 1e-3 || s > height - 1e-3)) continue;
      if (on_side && (s < 1e-3 || s > height - 1e-3)) continue;
      if (on_cap && (r > r_side - 1e-3 || r < 1e-3)) continue;
      (on_side ? sides : caps) += 1;
      if (on_side)
        expect_consistent_surface(scene, h, [&](const Vec3& p) {
          return radial(p) - (which == 0 ? 0.5 : cone_radius(along(p)));
        });
      else
        expect_consistent_surface(scene, h, [&](const Vec3& p) { return std::abs(along(p) - height / 2); });
    }
  }
  EXPECT_GT(sides, 400);
  EXPECT_GT(caps, 50);
  // Down the axis of a vertical cylinder: the caps; an open one lets the ray through to the inside.
  auto upright = single_shape(R"({"type": "cylinder", "base": [0, -1, 0], "cap": [0, 1, 0], "radius": 0.5})");
  auto open = single_shape(R"({"type": "cylinder", "base": [0, -1, 0], "cap": [0, 1, 0], "radius": 0.5, "open": true})");
  const auto c = crossings_of(*upright, ray(Vec3(0.1, 5, 0), Vec3(0, -1, 0)));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c[0].t, 4);
  EXPECT_DOUBLE_EQ(c[1].t, 6);
  Hit h;
  EXPECT_FALSE(open->intersect(ray(Vec3(0.1, 5, 0), Vec3(0, -1, 0)), h));
  ASSERT_TRUE(open->intersect(ray(Vec3(0, 0, 0), Vec3(1, 0, 0)), h));
  EXPECT_DOUBLE_EQ(h.p.x, 0.5);
  // A cone to a point: the ray across its middle meets it at radius 0.5.
  auto pointed = single_shape(R"({"type": "cone", "base": [0, 0, 0], "base_radius": 1, "cap": [0, 2, 0]})");
  ASSERT_TRUE(pointed->intersect(ray(Vec3(-5, 1, 0), Vec3(1, 0, 0)), h));
  EXPECT_NEAR(h.p.x, -0.5, 1e-14);
  EXPECT_NEAR(glm::length(h.ng - glm::normalize(Vec3(-1, 0.5, 0))), 0, 1e-14);
}

TEST(CylinderCone, FarFromTheOriginTheyKeepDoublePrecision) {
  for (const double offset : {0.0, 1e4, 1e7}) {
    const std::string at = std::to_string(offset);
    auto scene = single_shape(R"({"type": "cylinder", "base": [)" + at + R"(, 0, 0], "cap": [)" + at +
                              R"(, 0, 3], "radius": 0.25})");
    Pcg32 rng(6);
    double worst = 0;
    int hits = 0;
    for (int i = 0; i < 1000; ++i) {
      const Vec3 o(offset + 0.1, 4, 1.5);
      const Vec3 aim(offset + rng.next_double() * 0.6 - 0.3, 0, rng.next_double() * 3);
      Hit h;
      if (!scene->intersect(ray(o, glm::normalize(aim - o)), h)) continue;
      ++hits;
      if (h.p.z > 1e-9 && h.p.z < 3 - 1e-9) worst = std::max(worst, std::abs(std::hypot(h.p.x - offset, h.p.y) - 0.25));
    }
    EXPECT_GT(hits, 300);
    EXPECT_LT(worst, 1e-15 * (1 + offset)) << offset;
  }
}

TEST(Csg, BadOperandsAreErrorsThatNameTheirLine) {
  const std::string e = scene_error(R"({"camera": {"type": "pinhole"}, "shapes": [
    {"type": "csg", "operation": "union", "shapes": [
      {"type": "sphere"},
      {"type": "disc"}]}]})");
  EXPECT_NE(e.find("test.json:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("is an open surface"), std::string::npos) << e;
  EXPECT_NE(scene_error(R"({"camera": {"type": "pinhole"}, "shapes": [{"type": "csg", "operation": "xor", "shapes": [{"type": "sphere"}]}]})")
                .find("must be one of"),
            std::string::npos);
}

}  // namespace
}  // namespace glint::test

namespace glint::test {
namespace {

// clip (POV-Ray's clipped_by): the first operand's surface where it lies inside the others, and
// nothing of theirs, so a cut sphere is hollow to look into.
TEST(CsgClip, KeepsTheFirstSurfaceInsideTheOthersAndNoneOfTheirs) {
  auto scene = single_shape(R"({"type": "csg", "operation": "clip", "shapes": [
      {"type": "sphere", "radius": 1}, {"type": "plane", "normal": [1, 0, 0]}]})");
  // Inside the half-space x < 0 the front of the sphere is there...
  auto hits = all_hits(*scene, ray(Vec3(-0.5, 0, 5), Vec3(0, 0, -1)));
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_NEAR(hits[0].t, 5 - std::sqrt(0.75), 1e-9);
  EXPECT_NEAR(hits[1].p.z, -std::sqrt(0.75), 1e-9);
  // ...outside it nothing, and along x the cut has no cap: the ray meets the far inside.
  EXPECT_TRUE(all_hits(*scene, ray(Vec3(0.5, 0, 5), Vec3(0, 0, -1))).empty());
  hits = all_hits(*scene, ray(Vec3(5, 0, 0), Vec3(-1, 0, 0)));
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].p.x, -1, 1e-9);
  EXPECT_FALSE(hits[0].front_face);  // its inside, seen through the cut
  // Several clippers: the surface must lie inside all of them.
  auto two = single_shape(R"({"type": "csg", "operation": "clip", "shapes": [
      {"type": "sphere", "radius": 1}, {"type": "plane", "normal": [1, 0, 0]},
      {"type": "plane", "normal": [0, 1, 0], "offset": -0.5}]})");
  EXPECT_EQ(all_hits(*two, ray(Vec3(-0.5, 0, 5), Vec3(0, 0, -1))).size(), 0u);
  EXPECT_EQ(all_hits(*two, ray(Vec3(-0.5, -0.6, 5), Vec3(0, 0, -1))).size(), 2u);
}

}  // namespace
}  // namespace glint::test
