// Bump and normal maps: Blinn's perturbed normal against the closed form for a sine height field,
// POV-Ray's normal patterns in their own frame, shading normals that never face away from the
// viewer, and tangent-space normal maps.
#include "test_util.h"

#include "glint/kits/texturing/bump.h"
#include "glint/render/render.h"

#include <cmath>
#include <random>

namespace glint::test {
namespace {

// h = a sin(k u): a test height field in uv.
class SineHeight final : public Texture {
 public:
  SineHeight(double a, double k) : a_(a), k_(k) {}
  Color evaluate(const Hit& hit) const override { return Color(a_ * std::sin(k_ * hit.uv.x)); }

 private:
  double a_, k_;
};

Hit plane_hit(const Vec2& uv) {
  Hit hit;
  hit.uv = uv;
  hit.p = hit.p_object = Vec3(uv.x, 0, -uv.y);
  hit.dpdu = hit.dpdu_object = Vec3(1, 0, 0);
  hit.dpdv = hit.dpdv_object = Vec3(0, 0, -1);  // dpdu x dpdv = +y
  hit.ng = hit.ns = Vec3(0, 1, 0);
  hit.wo = Vec3(0, 1, 0);
  return hit;
}

TEST(Bump, SineHeightFieldGivesTheAnalyticNormal) {
  const double a = 0.05, k = 12, strength = 1.5;
  const SineHeight height(a, k);
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const Hit hit = plane_hit(Vec2(0.01 * i - 3, 0.3));
    const Vec3 got = bump_normal(hit, height, strength);
    // p' = p + s h n: dp'/du = dpdu + s a k cos(k u) n, so n' = normalize(n - s a k cos(k u) dpdu).
    const Vec3 want = glm::normalize(Vec3(0, 1, 0) - strength * a * k * std::cos(k * hit.uv.x) * Vec3(1, 0, 0));
    worst = std::max(worst, glm::length(got - want));
  }
  std::printf("bump normal of h = a sin(k u) against the closed form: largest error %.2e\n", worst);
  EXPECT_LT(worst, 1e-5);
}

TEST(Bump, StepFollowsTheFootprint) {
  // With a footprint the central difference spans it; the normal is then the slope averaged over
  // the step: sin(k du) / (k du) times the point slope, still exact to that factor.
  const double a = 0.05, k = 12;
  const SineHeight height(a, k);
  Hit hit = plane_hit(Vec2(0.4, 0));
  hit.dudx = 0.02;
  hit.dvdy = 0.02;
  const double du = 0.01, slope = a * k * std::cos(k * 0.4) * std::sin(k * du) / (k * du);
  const Vec3 want = glm::normalize(Vec3(-slope, 1, 0));
  EXPECT_LT(glm::length(bump_normal(hit, height, 1.0) - want), 1e-12);
}

TEST(Bump, AGivenStepInSceneUnitsOverridesTheFootprint) {
  // A step of 0.05 scene units on a surface where one unit of u is 2 scene units: du = 0.025,
  // whatever the footprint says.
  const double a = 0.05, k = 12;
  const SineHeight height(a, k);
  Hit hit = plane_hit(Vec2(0.4, 0));
  hit.dpdu = hit.dpdu_object = Vec3(2, 0, 0);
  hit.dudx = 0.3;
  hit.dvdy = 0.3;
  const double du = 0.025, slope = a * k * std::cos(k * 0.4) * std::sin(k * du) / (k * du) / 2;
  const Vec3 want = glm::normalize(Vec3(-slope, 1, 0));
  EXPECT_LT(glm::length(bump_normal(hit, height, 1.0, 0.05) - want), 1e-12);
}

// h = g . p_object: a linear height, in the object's frame.
class LinearHeight final : public Texture {
 public:
  explicit LinearHeight(const Vec3& g) : g_(g) {}
  Color evaluate(const Hit& hit) const override { return Color(glm::dot(g_, hit.p_object)); }

 private:
  Vec3 g_;
};

TEST(Bump, APatternFrameTiltsAsPovRaysNormalPatterns) {
  // POV-Ray (docs/povray_model.md section 6): N' = normalize(N - k grad v) in pattern space for a
  // linear v, whatever the tetrahedron's size, and the tilt does not change with the pattern's
  // scale (a render of `gradient x 0.5 scale S` shades alike for S = 1 and 0.1).
  const double k = 2.0 / 15 * 0.5;
  Hit hit = plane_hit(Vec2(0.3, 0.2));
  hit.front_face = true;
  for (double scale : {1.0, 0.1, 7.0}) {
    // The pattern v(q) = q.x in a frame scaled by `scale`: in the object, h = x / scale.
    const LinearHeight height(Vec3(1 / scale, 0, 0));
    const Transform frame = Transform::scale(Vec3(scale));
    for (double step : {0.02, 0.2}) {
      const Vec3 got = pattern_frame_bump_normal(hit, height, k, step * scale, frame);
      const Vec3 want = glm::normalize(Vec3(-k, 1, 0));
      EXPECT_LT(glm::length(got - want), 1e-12) << scale << " " << step;
    }
  }
  // Its slope along the normal counts too, unlike Blinn's: v = x + y tilts by k / (1 - k).
  const LinearHeight both(Vec3(1, 1, 0));
  const Vec3 got = pattern_frame_bump_normal(hit, both, k, 0.02, Transform());
  EXPECT_LT(glm::length(got - glm::normalize(Vec3(-k, 1 - k, 0))), 1e-12);
  // Seen from the back, the facing normal is tilted and the result returned on ns's side.
  hit.front_face = false;
  const Vec3 back = pattern_frame_bump_normal(hit, both, k, 0.02, Transform());
  EXPECT_LT(glm::length(back - glm::normalize(Vec3(k, 1 + k, 0))), 1e-12);
}

TEST(Bump, NeverFacesAwayFromTheViewer) {
  std::mt19937 rng(2);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0, 1);
  int bent = 0;
  for (int i = 0; i < 200000; ++i) {
    const Vec3 ng = glm::normalize(Vec3(g(rng), g(rng), g(rng)));
    // Grazing views: within a few degrees of the tangent plane, from either side.
    Vec3 t, b;
    orthonormal_basis(ng, t, b);
    const double phi = 2 * kPi * u(rng), elevation = (u(rng) < 0.5 ? 1 : -1) * 0.1 * u(rng) * u(rng);
    const Vec3 wo = glm::normalize(std::cos(phi) * t + std::sin(phi) * b + elevation * ng);
    // A strongly tilted shading normal on ng's side.
    const Vec3 n = glm::normalize(ng + 3.0 * u(rng) * glm::normalize(Vec3(g(rng), g(rng), g(rng))));
    const Vec3 shading = glm::dot(n, ng) > 0 ? n : glm::normalize(n - 2 * glm::dot(n, ng) * ng);
    const Vec3 kept = keep_facing_viewer(shading, ng, wo);
    const double side = glm::dot(ng, wo) >= 0 ? 1 : -1;
    ASSERT_GT(glm::dot(side * kept, wo), 0) << i;
    ASSERT_GT(glm::dot(kept, ng), 0) << i;
    ASSERT_NEAR(glm::length(kept), 1.0, 1e-12);
    if (glm::length(kept - shading) > 1e-12) ++bent;
  }
  EXPECT_GT(bent, 1000);  // the test did exercise the bending
}

TEST(Bump, NormalMapUsesTheTangentFrame) {
  Hit hit = plane_hit(Vec2(0.0));
  hit.dpdu = Vec3(2, 0.5, 0);  // not orthogonal to the normal: the tangent is made so
  EXPECT_LT(glm::length(normal_map_normal(hit, ConstantTexture(Color(0.5, 0.5, 1))) - Vec3(0, 1, 0)), 1e-12);
  EXPECT_LT(glm::length(normal_map_normal(hit, ConstantTexture(Color(1, 0.5, 0.5))) - Vec3(1, 0, 0)), 1e-12);
  EXPECT_LT(glm::length(normal_map_normal(hit, ConstantTexture(Color(0.5, 1, 0.5))) - Vec3(0, 0, -1)), 1e-12);
}

TEST(Bump, EveryMaterialTakesABumpAndEveryHitGetsIt) {
  // A sphere of radius 1 with a solid-noise bump: shading normals leave the geometric normal
  // and still face the camera; without the bump they equal it.
  auto scene_with = [](const std::string& extra) {
    return scene_from_json(R"({"film": {"width": 8, "height": 8},
      "camera": {"type": "pinhole", "position": [0, 0, 5], "look_at": [0, 0, 0], "fov": 20},
      "materials": {"m": {"type": "mirror")" + extra + R"(}},
      "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]})");
  };
  auto bumped = scene_with(R"(, "bump": {"type": "noise", "scale": 0.1}, "bump_strength": 0.05)");
  auto plain = scene_with("");
  double largest = 0;
  for (double y = -0.8; y <= 0.8; y += 0.1)
    for (double x = -0.8; x <= 0.8; x += 0.1) {
      if (x * x + y * y > 0.9) continue;
      const Ray r = ray(Vec3(x, y, 5), Vec3(0, 0, -1));
      Hit a, b;
      ASSERT_TRUE(bumped->intersect(r, a));
      ASSERT_TRUE(plain->intersect(r, b));
      EXPECT_EQ(b.ns, b.ng);
      EXPECT_GT(glm::dot(a.ns, a.wo), 0);
      largest = std::max(largest, glm::length(a.ns - a.ng));
    }
  EXPECT_GT(largest, 0.05);
  EXPECT_NE(scene_error(R"({"camera": {"type": "pinhole"}, "materials": {"m": {"type": "phong", "bump_strenght": 1}}})"), "");
}

}  // namespace
}  // namespace glint::test
