// Where intersection methods fail: grazing rays, rays that start on a surface, zero-thickness
// walls and degenerate triangles. Each is counted over many rays; the target is zero failures.
#include "test_util.h"

#include "glint/math/sampling.h"
#include "glint/render/render.h"

namespace glint::test {
namespace {

bool finite_hit(const Hit& h) {
  return std::isfinite(h.t) && is_finite(h.p) && is_finite(h.ng) && is_finite(h.ns) && glm::length(h.ng) > 0.5;
}

TEST(Grazing, TangentAndNearlyTangentRaysGiveFiniteHitsOrMisses) {
  // Each shape's top silhouette is at height 1 (the torus is raised by 0.7).
  for (const char* shape : {R"({"type": "sphere", "radius": 1})",
                            R"({"type": "torus", "major_radius": 1, "minor_radius": 0.3, "transform": [{"translate": [0, 0.7, 0]}]})",
                            R"({"type": "box", "min": [-1, -1, -1], "max": [1, 1, 1]})"}) {
    auto scene = single_shape(shape);
    int hits = 0, bad = 0;
    for (int i = 0; i <= 2000; ++i) {
      // Rays along x whose height runs across the silhouette at y = 1, in steps down to 1e-15.
      const double y = 1.0 + (i - 1000) * (i % 2 ? 1e-15 : 1e-9);
      Hit h;
      if (!scene->intersect(ray(Vec3(-5, y, 0.0), Vec3(1, 0, 0)), h)) continue;
      ++hits;
      if (!finite_hit(h)) ++bad;
    }
    EXPECT_EQ(bad, 0) << shape;
    EXPECT_GT(hits, 0) << shape;
  }
}

TEST(Grazing, AFloorSeenEdgeOnRendersNoNaN) {
  // A camera just above an infinite floor and a mesh floor looking at the horizon.
  auto scene = scene_from_json(R"({
    "film": {"width": 64, "height": 48, "spp": 2},
    "camera": {"type": "pinhole", "position": [0, 1e-6, 0], "look_at": [0, 0, -100], "fov": 30},
    "materials": {"m": {"type": "phong", "color": 0.8, "phong": 0.5},
                  "mirror": {"type": "mirror"}},
    "shapes": [{"type": "plane", "material": "m"},
               {"type": "mesh", "material": "mirror", "positions": [-1e4, 1e-7, -1e4, 1e4, 1e-7, -1e4, 0, 1e-7, 1e4],
                "indices": [0, 1, 2]}],
    "lights": [{"type": "point", "position": [0, 1e-5, -50], "color": 1}]})");
  FilmSettings settings = scene->film;
  settings.spp = 2;
  const Film film = render_image(*scene, settings, Film::whole(settings));
  EXPECT_EQ(film.nonfinite_samples(), 0u) << film.nonfinite_summary();
  int non_finite = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x)
      if (!is_finite(film.at(x, y).rgb)) ++non_finite;
  EXPECT_EQ(non_finite, 0);
}

// Rays spawned from a hit, over 10^5 hits on convex shapes: reflected rays from outside must miss
// the shape, and rays sent towards the shape's centre (inside it, whatever the hit: a direction
// "inwards" of one face can leave through the next one at an edge) must not find the face they
// left.
TEST(SpawnedRays, NeverHitTheSurfaceTheyLeave) {
  for (const char* shape : {R"({"type": "sphere", "radius": 1e-2, "center": [3e3, -2e3, 1e3]})",
                            R"({"type": "box", "min": [-1, -2, -3], "max": [4, 1e-3, 2]})",
                            R"({"type": "mesh", "positions": [0, 1, 0, -1, -0.5, -0.6, 1, -0.5, -0.6, 0, -0.5, 1],
                                "indices": [0, 2, 1, 0, 3, 2, 0, 1, 3, 1, 2, 3]})"}) {
    auto scene = single_shape(shape);
    const Bounds3 b = scene->bounds();
    const Vec3 c = 0.5 * (b.lo + b.hi);
    const double size = glm::length(b.hi - b.lo);
    Pcg32 rng(9);
    int hits = 0, self_hits = 0;
    for (int i = 0; i < 100000; ++i) {
      const Vec3 dir = sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double()));
      const Vec3 aim = c + 0.3 * size * (Vec3(rng.next_double(), rng.next_double(), rng.next_double()) - 0.5);
      Hit h;
      if (!scene->intersect(ray(aim - 3 * size * dir, dir), h)) continue;
      ++hits;
      const Vec3 n = h.facing_normal();
      if (glm::dot(n, c - h.p) >= 0) continue;  // a hit from inside: not this test's case
      Hit next;
      if (scene->intersect(h.spawn(glm::reflect(dir, n)), next)) ++self_hits;  // convex: must escape
      const Vec3 inward = glm::normalize(c - h.p);
      if (!scene->intersect(h.spawn(inward), next) ||
          (next.t < 1e-6 * size && glm::dot(next.ng, h.ng) > 0.9999))
        ++self_hits;
    }
    EXPECT_GT(hits, 30000) << shape;
    EXPECT_EQ(self_hits, 0) << shape;
  }
}

TEST(ZeroThickness, ASingleQuadWallCastsAShadowRightUpToIt) {
  // A wall of zero thickness (one quad at x = 0); points just behind it, from 1e-9 to 1 away,
  // must all be shadowed from a light in front, and points in front of it lit.
  auto scene = single_shape(R"({"type": "mesh", "positions": [0, -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1],
                                "indices": [0, 1, 2, 0, 2, 3]})");
  Pcg32 rng(4);
  int leaks = 0, blocked_in_front = 0;
  for (int i = 0; i < 20000; ++i) {
    const double d = std::pow(10.0, -9 * rng.next_double());
    Hit at;
    at.p = Vec3(d, rng.next_double() - 0.5, rng.next_double() - 0.5);
    at.ng = Vec3(1, 0, 0);
    LightSample light;
    light.position = Vec3(-2, 0.1, 0.2);
    light.wi = glm::normalize(light.position - at.p);
    if (scene->transmittance(at, light).x != 0) ++leaks;
    at.p.x = -d;
    if (scene->transmittance(at, light).x == 0) ++blocked_in_front;
  }
  EXPECT_EQ(leaks, 0);
  EXPECT_EQ(blocked_in_front, 0);
}

TEST(ZeroThickness, AThinSlabIsEnteredAndLeftAtBothFaces) {
  // A box 1e-9 thick: a ray through it finds the top face, then the bottom face, then nothing.
  auto scene = single_shape(R"({"type": "box", "min": [-1, 0, -1], "max": [1, 1e-9, 1]})");
  Pcg32 rng(2);
  int wrong = 0;
  for (int i = 0; i < 10000; ++i) {
    const Vec3 o(rng.next_double() - 0.5, 3, rng.next_double() - 0.5);
    const Vec3 dir = glm::normalize(Vec3(rng.next_double() - 0.5, -3, rng.next_double() - 0.5));
    Hit top, bottom, beyond;
    if (!scene->intersect(ray(o, dir), top) || top.ng.y != 1) { ++wrong; continue; }
    if (!scene->intersect(top.spawn(dir), bottom) || bottom.ng.y != -1) { ++wrong; continue; }
    if (scene->intersect(bottom.spawn(dir), beyond)) ++wrong;
  }
  EXPECT_EQ(wrong, 0);
}

TEST(DegenerateTriangles, AreSkippedWithAWarningAndNeverHit) {
  std::vector<std::string> warnings;
  // Triangle 0 is fine; 1 repeats an index; 2 has zero area (collinear); 3 is fine.
  auto scene = scene_from_json(R"({
    "camera": {"type": "pinhole"},
    "shapes": [{"type": "mesh", "material": {"type": "phong"},
                "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 3, 0, 0, 5, 5, 0, 6, 5, 0, 5, 6, 0],
                "indices": [0, 1, 2, 0, 0, 1, 1, 3, 4, 5, 6, 7]}],
    "lights": [{"type": "point", "position": [0, 0, 5]}]})", &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("skipped 2 degenerate triangles"), std::string::npos) << warnings[0];
  EXPECT_EQ(scene->shapes()[0]->triangle_count(), 2u);
  Hit h;
  EXPECT_FALSE(scene->intersect(ray(Vec3(2.5, 0, 1), Vec3(0, 0, -1)), h));  // along the collinear one
  ASSERT_TRUE(scene->intersect(ray(Vec3(0.2, 0.2, 1), Vec3(0, 0, -1)), h));
  EXPECT_TRUE(finite_hit(h));
}

TEST(DegenerateTriangles, AMeshOfOnlyDegenerateTrianglesIsAnError) {
  EXPECT_NE(scene_error(R"({"camera": {"type": "pinhole"}, "shapes": [{"type": "mesh",
      "positions": [0, 0, 0, 1, 1, 1, 2, 2, 2], "indices": [0, 1, 2]}]})")
                .find("no triangle with a non-zero area"),
            std::string::npos);
}

}  // namespace
}  // namespace glint::test
