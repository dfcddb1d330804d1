// Snell's law, the Fresnel equations and total internal reflection, the glass material's energy
// balance, and a clear Phong surface that refracts.
#include "test_util.h"

#include "glint/math/optics.h"

namespace glint::test {
namespace {

TEST(Optics, RefractionObeysSnellsLaw) {
  for (double deg = 0; deg < 89; deg += 7) {
    const double theta = radians(deg);
    const Vec3 d(std::sin(theta), -std::cos(theta), 0);
    const auto t = refract(d, Vec3(0, 1, 0), 1 / 1.5);
    ASSERT_TRUE(t);
    EXPECT_NEAR(glm::length(*t), 1.0, 1e-14);
    EXPECT_NEAR(std::sin(theta), 1.5 * t->x, 1e-14);  // n1 sin(i) = n2 sin(t)
    EXPECT_LT(t->y, 0);
  }
}

TEST(Optics, TotalInternalReflectionBeyondTheCriticalAngle) {
  const double critical = std::asin(1 / 1.5);
  for (double theta : {critical - 1e-6, critical + 1e-6, 1.2}) {
    const Vec3 d(std::sin(theta), -std::cos(theta), 0);
    const auto t = refract(d, Vec3(0, 1, 0), 1.5);
    EXPECT_EQ(bool(t), theta < critical) << theta;
    if (theta > critical) EXPECT_EQ(fresnel_dielectric(std::cos(theta), 1 / 1.5), 1.0);
  }
}

TEST(Optics, FresnelMatchesKnownValues) {
  EXPECT_NEAR(fresnel_dielectric(1.0, 1.5), 0.04, 1e-12);  // ((n-1)/(n+1))^2
  EXPECT_NEAR(fresnel_dielectric(1.0, 1 / 1.5), 0.04, 1e-12);
  EXPECT_NEAR(fresnel_dielectric(0.0, 1.5), 1.0, 1e-12);  // grazing
  // At Brewster's angle the p-polarised part vanishes: F = Rs / 2.
  const double tb = std::atan(1.5), tt = std::asin(std::sin(tb) / 1.5);
  const double rs = sqr(std::sin(tb - tt) / std::sin(tb + tt));
  EXPECT_NEAR(fresnel_dielectric(std::cos(tb), 1.5), rs / 2, 1e-12);
  // Against the s/p form at an arbitrary angle.
  const double ti = radians(37), tr = std::asin(std::sin(ti) / 1.5);
  const double rp = sqr(std::tan(ti - tr) / std::tan(ti + tr)), rs2 = sqr(std::sin(ti - tr) / std::sin(ti + tr));
  EXPECT_NEAR(fresnel_dielectric(std::cos(ti), 1.5), (rs2 + rp) / 2, 1e-12);
}

// A hit on the plane y = 0 (normal +y), seen at deg from the normal, from outside or inside.
Hit surface_seen_at(double deg, bool inside) {
  Hit h;
  h.ns = h.ng = Vec3(0, 1, 0);
  h.front_face = !inside;
  const double th = radians(deg);
  h.wo = inside ? Vec3(-std::sin(th), -std::cos(th), 0) : Vec3(-std::sin(th), std::cos(th), 0);
  return h;
}

TEST(Optics, GlassConservesEnergyAndReflectsTotallyInside) {
  auto scene = scene_from_json(R"({"camera": {"type": "pinhole"},
    "materials": {"g": {"type": "glass", "ior": 1.5}},
    "shapes": [{"type": "sphere", "radius": 1, "material": "g"}]})");
  const Material* glass = scene->materials.at("g").get();
  for (double deg = 0; deg < 90; deg += 5) {
    for (bool inside : {false, true}) {
      const Hit h = surface_seen_at(deg, inside);
      SpecularBranch b[2];
      const int n = glass->specular_branches(h, h.wo, b);
      Color total(0.0);
      for (int i = 0; i < n; ++i) total += b[i].weight;
      EXPECT_NEAR(total.x, 1.0, 1e-12) << deg << " " << inside;
      if (inside && deg > 42) EXPECT_TRUE(n == 1 && b[0].total_internal_reflection) << deg;
    }
  }
}

TEST(Optics, AClearPhongSurfaceBendsWhatItLetsThrough) {
  // POV-Ray's clear pigment on an object of interior ior 1.3 (docs/povray_model.md section 4): the
  // light through keeps transmit's weight and bends by Snell's law; past the critical angle inside
  // it is reflected at full weight, in place of the surface's own reflection.
  auto scene = scene_from_json(R"({"camera": {"type": "pinhole"},
    "materials": {"p": {"type": "phong", "color": [1, 0.8, 0.2], "transmit": 0.6, "opacity": 0.4,
                        "reflection": 0.1, "ior": 1.3}},
    "shapes": [{"type": "sphere", "radius": 1, "material": "p"}]})");
  const Material& phong = *scene->materials.at("p");
  for (double deg : {0.0, 30.0, 45.0, 60.0, 80.0}) {
    for (bool inside : {false, true}) {
      const Hit h = surface_seen_at(deg, inside);
      const double th = radians(deg);
      SpecularBranch b[2];
      const int n = phong.specular_branches(h, h.wo, b);
      const double eta = inside ? 1.3 : 1 / 1.3;
      if (eta * std::sin(th) > 1) {
        ASSERT_EQ(n, 1) << deg;
        EXPECT_TRUE(b[0].total_internal_reflection);
        EXPECT_EQ(b[0].weight, Color(1.0));
        EXPECT_NEAR(b[0].direction.y, h.wo.y, 1e-12);  // back to the side it came from
        continue;
      }
      ASSERT_EQ(n, 2) << deg << " " << inside;
      EXPECT_NEAR(b[0].weight.x, 0.1, 1e-12);
      EXPECT_NEAR(b[1].weight.x, 0.6, 1e-12);
      EXPECT_NEAR(b[1].eta, eta, 1e-12);
      // Snell: sin(out) = eta sin(in), on the far side.
      EXPECT_NEAR(std::abs(b[1].direction.x), eta * std::sin(th), 1e-12) << deg;
      EXPECT_LT(b[1].direction.y * h.wo.y, 0);
    }
  }
}

}  // namespace
}  // namespace glint::test
