// Area and delta lights: sampling against the claimed solid-angle density (chi-square, p > 1e-3
// for every seed), consistency of sample, pdf and intersect, photon emission and power against
// analytic values, irradiance against closed forms, and the scene's light choice.
#include "chi_square.h"
#include "test_util.h"

#include "glint/math/sampling.h"
#include "glint/render/render.h"

#include <cstdio>

namespace glint::test {
namespace {

constexpr double kMinPValue = 1e-3;
constexpr int kSamples = 1000000;
const std::vector<uint64_t> kSeeds = {1, 2};

std::unique_ptr<Scene> light_scene(const std::string& lights, const std::string& shapes = "") {
  return scene_from_json(R"({"film": {"width": 4, "height": 4},
    "camera": {"type": "pinhole", "position": [0, 0, 10], "look_at": [0, 0, 0]},
    "materials": {"white": {"type": "phong", "color": 1}},
    "shapes": [)" + shapes + R"(], "lights": [)" + lights + "]}");
}

// Chi-square of light.sample(p, .) against light.pdf(p, .), about the direction to the light's
// position, for each seed; and every sample agrees with pdf() and with intersect().
void expect_sampling_matches_pdf(const Light& light, const Vec3& p, const std::string& what) {
  int checked = 0;
  const auto sample = [&](const Vec2& u) -> std::optional<Vec3> {
    const LightSample s = light.sample(p, u);
    if (!(s.pdf > 0)) return std::nullopt;
    if (checked++ < 2000) {
      EXPECT_NEAR(light.pdf(p, s.wi) / s.pdf, 1.0, 1e-6) << what;
      EXPECT_NEAR(s.irradiance.x, s.radiance.x / s.pdf, 1e-9 * s.irradiance.x) << what;
      double t;
      Color radiance;
      EXPECT_TRUE(light.intersect(ray(p, s.wi), kInfinity, t, radiance)) << what;
      EXPECT_NEAR(t, glm::length(s.position - p), 1e-6 * (1 + t)) << what;
    }
    return s.wi;
  };
  const auto pdf = [&](const Vec3& w) { return light.pdf(p, w); };
  const auto results = chi_square_directions(sample, pdf, light.position() - p, kSamples, kSeeds);
  for (size_t k = 0; k < results.size(); ++k) {
    const ChiSquareResult& r = results[k];
    std::printf("  chi-square %-44s seed %d: p = %.4f (X2 %.1f, dof %d, pdf integral %.6f)\n", what.c_str(),
                int(kSeeds[k]), r.p_value, r.statistic, r.dof, r.pdf_integral);
    EXPECT_GT(r.p_value, kMinPValue) << what << ", " << r.worst_bin;
    EXPECT_NEAR(r.pdf_integral, 1.0, 5e-4) << what;  // quadrature is good to about 1e-4
  }
}

TEST(LightSampling, RectSamplesMatchPdfNearFarAndGrazing) {
  // A 2 x 1 rect in the plane y = 0 facing +y (cross(z, x) = y).
  auto scene = light_scene(R"({"type": "rect", "center": [0, 0, 0], "edge_u": [0, 0, 1], "edge_v": [2, 0, 0],
                               "color": 1})");
  const Light& rect = *scene->lights()[0];
  expect_sampling_matches_pdf(rect, Vec3(0.2, 0.3, 0.1), "rect, near");
  expect_sampling_matches_pdf(rect, Vec3(5, 20, -3), "rect, far");
  expect_sampling_matches_pdf(rect, Vec3(3, 0.05, 0.2), "rect, grazing");
  // Behind a one-sided rect nothing is sampled and the pdf is 0.
  for (int i = 0; i < 100; ++i) {
    const LightSample s = rect.sample(Vec3(0.1, -1, 0), Vec2((i + 0.5) / 100, 0.3));
    EXPECT_EQ(s.pdf, 0);
    EXPECT_TRUE(is_black(s.irradiance));
  }
  EXPECT_EQ(rect.pdf(Vec3(0.1, -1, 0), Vec3(0, 1, 0)), 0);
}

TEST(LightSampling, TwoSidedRectIsSampledFromBehind) {
  auto scene = light_scene(R"({"type": "rect", "center": [0, 0, 0], "edge_u": [0, 0, 1], "edge_v": [2, 0, 0],
                               "two_sided": true, "transform": [{"rotate": {"axis": [1, 1, 0], "angle": 30}}]})");
  expect_sampling_matches_pdf(*scene->lights()[0], Vec3(0.3, -0.8, 0.2), "two-sided rotated rect, behind");
}

TEST(LightSampling, DiscSamplesMatchPdfNearFarAndGrazing) {
  auto scene = light_scene(R"({"type": "disc", "center": [1, 2, 3], "normal": [0, -1, 1], "radius": 0.7})");
  const Light& disc = *scene->lights()[0];
  const Vec3 n = glm::normalize(Vec3(0, -1, 1));
  Vec3 t, b;
  orthonormal_basis(n, t, b);
  expect_sampling_matches_pdf(disc, Vec3(1, 2, 3) + 0.25 * n + 0.1 * t, "disc, near");
  expect_sampling_matches_pdf(disc, Vec3(1, 2, 3) + 15.0 * n - 4.0 * b, "disc, far");
  expect_sampling_matches_pdf(disc, Vec3(1, 2, 3) + 0.03 * n + 2.0 * t, "disc, grazing");
}

TEST(LightSampling, SphereSamplesMatchPdfNearAndFar) {
  auto scene = light_scene(R"({"type": "sphere", "center": [0, 1, 0], "radius": 0.5})");
  const Light& sphere = *scene->lights()[0];
  expect_sampling_matches_pdf(sphere, Vec3(0, 1, 0.6), "sphere, near (d = 1.2 r)");
  expect_sampling_matches_pdf(sphere, Vec3(3, -2, 6), "sphere, far (d = 14 r)");
  expect_sampling_matches_pdf(sphere, Vec3(0.7, 1.2, 0.1), "sphere, d = 1.43 r off axis");
  // Inside, nothing is sampled.
  EXPECT_EQ(sphere.sample(Vec3(0, 1.1, 0), Vec2(0.3, 0.4)).pdf, 0);
  EXPECT_EQ(sphere.pdf(Vec3(0, 1.1, 0), Vec3(0, 1, 0)), 0);
}

TEST(LightSampling, ChiSquareRejectsAWrongPdf) {
  // The same sphere light, claimed to be 10% denser near the cone's axis: the test must see it.
  auto scene = light_scene(R"({"type": "sphere", "center": [0, 1, 0], "radius": 0.5})");
  const Light& sphere = *scene->lights()[0];
  const Vec3 p(0, 1, 0.8), axis = Vec3(0, 1, 0) - p;
  const double cos_max = std::sqrt(1 - 0.25 / 0.64);
  const auto sample = [&](const Vec2& u) -> std::optional<Vec3> { return sphere.sample(p, u).wi; };
  const auto wrong = [&](const Vec3& w) {
    const double c = glm::dot(glm::normalize(w), glm::normalize(axis));
    if (c < cos_max) return 0.0;
    // A tilt of +-5% across the cone that still integrates to 1.
    const double x = (c - cos_max) / (1 - cos_max);
    return sphere.pdf(p, w) * (1 + 0.1 * (x - 0.5));
  };
  const ChiSquareResult r = chi_square_directions(sample, wrong, axis, kSamples, 1);
  std::printf("  chi-square against a deliberately wrong pdf: p = %.3g (X2 %.1f, dof %d)\n", r.p_value, r.statistic,
              r.dof);
  EXPECT_LT(r.p_value, 1e-9);
  EXPECT_NEAR(r.pdf_integral, 1.0, 5e-4);
}

// Irradiance on a surface at p with normal n, by light sampling (mean, standard error).
std::pair<double, double> irradiance(const Light& light, const Vec3& p, const Vec3& n, int count) {
  Pcg32 rng(7);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < count; ++i) {
    const double a = rng.next_double();
    const LightSample s = light.sample(p, Vec2(a, rng.next_double()));
    const double e = s.pdf > 0 ? s.irradiance.x * std::max(0.0, glm::dot(n, s.wi)) : 0.0;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / count;
  return {mean, std::sqrt(std::max(0.0, sum2 / count - mean * mean) / count)};
}

TEST(LightSampling, SphereIrradianceIsPiLTimesRadiusOverDistanceSquared) {
  // Facing a sphere of radius r at distance d, E = pi L (r / d)^2 exactly (the sphere's form factor).
  auto scene = light_scene(R"({"type": "sphere", "center": [0, 0, 0], "radius": 0.5, "color": 2})");
  const Light& sphere = *scene->lights()[0];
  for (double d : {0.6, 1.0, 3.0, 20.0}) {
    const auto [e, se] = irradiance(sphere, Vec3(0, 0, d), Vec3(0, 0, -1), 400000);
    const double exact = kPi * 2 * sqr(0.5 / d);
    std::printf("  sphere irradiance at d = %4.1f: %.6f +- %.6f, analytic %.6f\n", d, e, se, exact);
    EXPECT_NEAR(e, exact, 4 * se + 1e-12 * exact);
  }
}

TEST(LightSampling, DiscIrradianceOnItsAxisMatchesTheFormFactor) {
  // On the axis of a disc of radius R at height h: E = pi L R^2 / (h^2 + R^2).
  auto scene = light_scene(R"({"type": "disc", "center": [0, 0, 0], "normal": [0, 0, 1], "radius": 1.5})");
  for (double h : {0.2, 1.0, 5.0}) {
    const auto [e, se] = irradiance(*scene->lights()[0], Vec3(0, 0, h), Vec3(0, 0, -1), 400000);
    const double exact = kPi * 2.25 / (h * h + 2.25);
    std::printf("  disc irradiance at h = %3.1f: %.6f +- %.6f, analytic %.6f\n", h, e, se, exact);
    EXPECT_NEAR(e, exact, 4 * se);
  }
}

TEST(LightSampling, RectIrradianceMatchesTheFormFactorOfARectangle) {
  // Over a corner of an a x b rect at height c, parallel to it (Howell's catalogue, C-11):
  // F = 1/(2 pi) [X/sqrt(1+X^2) atan(Y/sqrt(1+X^2)) + Y/sqrt(1+Y^2) atan(X/sqrt(1+Y^2))], X = a/c, Y = b/c,
  // and E = pi L F.
  auto scene = light_scene(R"({"type": "rect", "center": [1, 0, 0.5], "edge_u": [2, 0, 0], "edge_v": [0, 0, 1],
                               "color": 1})");  // normal cross(x, z) = -y: shines down
  const double c = 0.8, x = 2 / c, y = 1 / c;
  const double f = (x / std::sqrt(1 + x * x) * std::atan(y / std::sqrt(1 + x * x)) +
                    y / std::sqrt(1 + y * y) * std::atan(x / std::sqrt(1 + y * y))) /
                   (2 * kPi);
  const auto [e, se] = irradiance(*scene->lights()[0], Vec3(0, -c, 0), Vec3(0, 1, 0), 400000);
  std::printf("  rect irradiance at a corner: %.6f +- %.6f, analytic %.6f\n", e, se, kPi * f);
  EXPECT_NEAR(e, kPi * f, 4 * se);
}

// The mean power of n photons (their weights), and the fraction of them leaving along +normal's side.
Color mean_photon_power(const Light& light, int n, const Vec3& normal, double* front_fraction = nullptr) {
  Pcg32 rng(3);
  Color sum(0.0);
  int front = 0;
  for (int i = 0; i < n; ++i) {
    Vec2 up, ud;
    up.x = rng.next_double();
    up.y = rng.next_double();
    ud.x = rng.next_double();
    ud.y = rng.next_double();
    EmissionSample e;
    if (!light.sample_emission(up, ud, e)) continue;
    EXPECT_NEAR(glm::length(e.ray.direction), 1.0, 1e-9);
    if (glm::dot(e.ray.direction, normal) > 0) ++front;
    sum += e.power;
  }
  if (front_fraction) *front_fraction = double(front) / n;
  return sum / double(n);
}

TEST(LightSampling, RectPowerIsPiLTimesArea) {
  auto one = light_scene(R"({"type": "rect", "center": [0, 0, 0], "edge_u": [3, 0, 0], "edge_v": [0, 0, 2],
                             "color": [1, 2, 3]})");
  auto two = light_scene(R"({"type": "rect", "center": [0, 0, 0], "edge_u": [3, 0, 0], "edge_v": [0, 0, 2],
                             "color": [1, 2, 3], "two_sided": true})");
  const double area = 6;
  std::printf("  rect power: one-sided %.6f (analytic %.6f), two-sided %.6f (analytic %.6f)\n",
              one->lights()[0]->power(), kPi * 2 * area, two->lights()[0]->power(), 2 * kPi * 2 * area);
  EXPECT_NEAR(one->lights()[0]->power(), kPi * 2 * area, 1e-12);  // the mean channel, 2
  EXPECT_NEAR(two->lights()[0]->power(), 2 * kPi * 2 * area, 1e-12);
  double front;
  const Color p1 = mean_photon_power(*one->lights()[0], 20000, Vec3(0, -1, 0), &front);
  EXPECT_NEAR(p1.z, kPi * 3 * area, 1e-9);
  EXPECT_EQ(front, 1.0);  // one-sided: every photon leaves downwards
  const Color p2 = mean_photon_power(*two->lights()[0], 20000, Vec3(0, -1, 0), &front);
  EXPECT_NEAR(p2.z, 2 * kPi * 3 * area, 1e-9);
  EXPECT_NEAR(front, 0.5, 0.02);
  // "power" sets the flux: each channel emits colour * power.
  auto watts = light_scene(R"({"type": "rect", "center": [0, 0, 0], "edge_u": [3, 0, 0], "edge_v": [0, 0, 2],
                               "color": [1, 0.5, 0.25], "power": 100})");
  const Color pw = mean_photon_power(*watts->lights()[0], 1000, Vec3(0, -1, 0));
  EXPECT_NEAR(pw.x, 100, 1e-9);
  EXPECT_NEAR(pw.z, 25, 1e-9);
}

TEST(LightSampling, EmissionDirectionsAreCosineWeighted) {
  auto scene = light_scene(R"({"type": "disc", "center": [0, 0, 0], "normal": [1, 2, 2], "radius": 1})");
  const Light& disc = *scene->lights()[0];
  const Vec3 n = glm::normalize(Vec3(1, 2, 2));
  const auto sample = [&](const Vec2& u) -> std::optional<Vec3> {
    EmissionSample e;
    if (!disc.sample_emission(Vec2(0.3, 0.6), u, e)) return std::nullopt;
    return e.ray.direction;
  };
  const auto pdf = [&](const Vec3& w) { return cosine_hemisphere_pdf(glm::dot(glm::normalize(w), n)); };
  const ChiSquareResult r = chi_square_directions(sample, pdf, n, kSamples, 5);
  std::printf("  chi-square disc emission directions: p = %.4f (dof %d)\n", r.p_value, r.dof);
  EXPECT_GT(r.p_value, kMinPValue) << r.worst_bin;
}

TEST(LightSampling, SphereAndDiscPowerAndPhotons) {
  auto scene = light_scene(R"({"type": "sphere", "center": [0, 0, 0], "radius": 2, "color": 0.5},
                              {"type": "disc", "center": [0, 0, 0], "normal": [0, 1, 0], "radius": 2, "color": 0.5})");
  const double sphere = kPi * 0.5 * 4 * kPi * 4, disc = kPi * 0.5 * kPi * 4;
  EXPECT_NEAR(scene->lights()[0]->power(), sphere, 1e-9);
  EXPECT_NEAR(scene->lights()[1]->power(), disc, 1e-9);
  EXPECT_NEAR(mean_photon_power(*scene->lights()[0], 1000, Vec3(0, 1, 0)).x, sphere, 1e-9);
  EXPECT_NEAR(mean_photon_power(*scene->lights()[1], 1000, Vec3(0, 1, 0)).x, disc, 1e-9);
}

TEST(LightSampling, ASpotWiderThanAHemisphereStopsAtItsSide) {
  // POV-Ray's falloff may pass 90 degrees: the smooth edge then starts behind the spot, but no light
  // leaves behind it. Falloff 100, radius 50: at 70 degrees off the axis, smoothstep of
  // u = (cos 70 - cos 100) / (cos 50 - cos 100); at 95 degrees, nothing.
  auto scene = light_scene(
      R"({"type": "spot", "position": [0, 0, 0], "direction": [0, 1, 0], "color": 1, "inner_angle": 50,
          "outer_angle": 100})",
      R"({"type": "sphere", "center": [0, -50, 0], "radius": 1, "material": "white"})");
  const Light& spot = *scene->lights()[0];
  auto irradiance_at = [&](double degrees) {
    const double a = radians(degrees);
    return spot.sample(Vec3(std::sin(a), std::cos(a), 0), Vec2(0.5)).irradiance.x;
  };
  const double u = (std::cos(radians(70)) - std::cos(radians(100))) / (std::cos(radians(50)) - std::cos(radians(100)));
  EXPECT_NEAR(irradiance_at(70), kPi * u * u * (3 - 2 * u), 1e-12);
  EXPECT_NEAR(irradiance_at(30), kPi, 1e-12);
  EXPECT_EQ(irradiance_at(95), 0.0);
}

TEST(LightSampling, DeltaLightPowerAndPhotons) {
  // Point, inverse square: intensity pi C, power 4 pi^2 C. Spot with a hard 30 degree cone:
  // pi C * 2 pi (1 - cos 30). Directional over a unit sphere's bounding box (radius sqrt 3):
  // pi C * pi * 3. POV-Ray's no-falloff lights have none.
  auto scene = light_scene(
      R"({"type": "point", "position": [0, 5, 0], "color": 0.5, "falloff": "inverse_square"},
         {"type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "color": 0.5, "inner_angle": 30,
          "outer_angle": 30, "falloff": "inverse_square"},
         {"type": "directional", "direction": [0, -1, 0], "color": 0.5},
         {"type": "point", "position": [0, 5, 0]},
         {"type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "inner_angle": 10, "outer_angle": 40,
          "tightness": 3, "falloff": "inverse_square"})",
      R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "white"})");
  const auto& lights = scene->lights();
  const double point = 4 * kPi * kPi * 0.5, spot = kPi * 0.5 * 2 * kPi * (1 - std::cos(radians(30)));
  const double directional = kPi * 0.5 * kPi * 3;
  EXPECT_NEAR(lights[0]->power(), point, 1e-9);
  EXPECT_NEAR(lights[1]->power(), spot, 1e-6 * spot);
  EXPECT_NEAR(lights[2]->power(), directional, 1e-9);
  EXPECT_EQ(lights[3]->power(), 0);
  EmissionSample e;
  EXPECT_FALSE(lights[3]->sample_emission(Vec2(0.5), Vec2(0.5), e));
  EXPECT_NEAR(mean_photon_power(*lights[0], 1000, Vec3(0, 1, 0)).x, point, 1e-9);
  // The spot's and the soft spot's photons: their mean is the power within Monte Carlo error.
  for (int i : {1, 4}) {
    const double mean = mean_photon_power(*lights[i], 200000, Vec3(0, 1, 0)).x;
    std::printf("  spot %d photon power %.5f, power() %.5f\n", i, mean, lights[i]->power());
    EXPECT_NEAR(mean / lights[i]->power(), 1.0, 0.01);
  }
  const Color pd = mean_photon_power(*lights[2], 1000, Vec3(0, 1, 0));
  EXPECT_NEAR(pd.x, directional, 1e-9);
  // Directional photons start outside the scene, travelling along the light.
  ASSERT_TRUE(lights[2]->sample_emission(Vec2(0.3, 0.9), Vec2(0.5), e));
  EXPECT_GT(glm::length(e.ray.origin), std::sqrt(3.0) - 1e-9);
  EXPECT_NEAR(e.ray.direction.y, -1, 1e-12);
}

TEST(LightSampling, WhittedSeesAnAreaLightFromItsCentre) {
  // Whitted samples u = (0.5, 0.5): the centre of the rect and the disc, the axis of the sphere.
  auto scene = light_scene(R"({"type": "rect", "center": [1, 4, 0], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1]},
                              {"type": "disc", "center": [1, 4, 0], "radius": 0.5},
                              {"type": "sphere", "center": [1, 4, 0], "radius": 0.5})");
  for (const auto& light : scene->lights()) {
    const LightSample s = light->sample(Vec3(0), Vec2(0.5));
    EXPECT_NEAR(glm::length(glm::cross(s.wi, glm::normalize(Vec3(1, 4, 0)))), 0, 1e-12);
    EXPECT_GT(s.pdf, 0);
  }
  // The rect acts as a point light of intensity L A cos: irradiance L A cos / d^2 along its axis.
  const LightSample s = scene->lights()[0]->sample(Vec3(1, 0, 0), Vec2(0.5));
  EXPECT_NEAR(s.irradiance.x, 1.0 / 16, 1e-12);
  // A point at the sphere's centre, or on the light, gives no NaN.
  for (const auto& light : scene->lights()) {
    const LightSample c = light->sample(Vec3(1, 4, 0), Vec2(0.5));
    EXPECT_TRUE(is_finite(c.wi) && is_finite(c.irradiance));
  }
}

TEST(LightSampling, WhittedRendersAnAreaLightAsAPointLightAtItsCentre) {
  // A white floor 4 below a 1 x 1 rect of radiance 2 (and a sphere light beside it, out of
  // reach behind the floor): under the rect's centre Whitted gives diffuse * L A / (pi d^2).
  auto scene = scene_from_json(R"({"film": {"width": 15, "height": 15},
    "camera": {"type": "pinhole", "position": [0, 2, 0.0001], "look_at": [0, 0, 0], "fov": 10},
    "integrator": {"type": "whitted"},
    "materials": {"white": {"type": "phong", "color": 1, "diffuse": 0.7, "ambient": 0},
                  "rough": {"type": "mirror", "roughness": 0.3}},
    "shapes": [{"type": "mesh", "material": "white", "positions": [-50,0,-50, 50,0,-50, 50,0,50, -50,0,50],
                "indices": [0,2,1, 0,3,2]},
               {"type": "sphere", "center": [30, 1, 0], "radius": 1, "material": "rough"}],
    "lights": [{"type": "rect", "center": [0, 4, 0], "color": 2},
               {"type": "sphere", "center": [0, -3, 0], "radius": 1}]})");
  const Film film = render_image(*scene);
  const Color centre = film.at(7, 7).rgb;
  EXPECT_NEAR(centre.x, 0.7 * 2 / (kPi * 16), 2e-4);
  for (int y = 0; y < 15; ++y)
    for (int x = 0; x < 15; ++x) EXPECT_TRUE(is_finite(film.at(x, y).rgb));
}

TEST(LightSampling, IntersectLightFindsTheNearest) {
  auto scene = light_scene(R"({"type": "rect", "center": [0, 5, 0], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1]},
                              {"type": "sphere", "center": [0, 3, 0], "radius": 0.5, "color": 2},
                              {"type": "point", "position": [0, 1, 0]})");
  double t;
  Color radiance;
  const Light* hit = nullptr;
  ASSERT_TRUE(scene->intersect_light(ray(Vec3(0), Vec3(0, 1, 0)), kInfinity, t, radiance, &hit));
  EXPECT_NEAR(t, 2.5, 1e-12);
  EXPECT_EQ(hit, scene->lights()[1].get());
  EXPECT_EQ(radiance.x, 2);
  // tmax stops short of the sphere; from above, the rect's back is invisible and the sphere is met.
  EXPECT_FALSE(scene->intersect_light(ray(Vec3(0), Vec3(0, 1, 0)), 2.4, t, radiance, &hit));
  ASSERT_TRUE(scene->intersect_light(ray(Vec3(0, 6, 0), Vec3(0, -1, 0)), kInfinity, t, radiance, &hit));
  EXPECT_NEAR(t, 2.5, 1e-12);
  EXPECT_EQ(hit, scene->lights()[1].get());
  // From inside the sphere nothing is met (its inner side does not emit), up to the rect.
  ASSERT_TRUE(scene->intersect_light(ray(Vec3(0, 3, 0), Vec3(0, 1, 0)), kInfinity, t, radiance, &hit));
  EXPECT_NEAR(t, 2, 1e-12);
  // The rect shines down (cross(x, z) = -y): seen from below it is met.
  ASSERT_TRUE(scene->intersect_light(ray(Vec3(0.2, 4, 0.1), Vec3(0, 1, 0)), kInfinity, t, radiance, &hit));
  EXPECT_EQ(hit, scene->lights()[0].get());
}

TEST(LightSampling, LightsAreChosenInProportionToPower) {
  auto scene = light_scene(R"({"type": "rect", "center": [0, 5, 0], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1]},
                              {"type": "sphere", "center": [0, 3, 0], "radius": 0.5, "color": 2})");
  const double p0 = kPi, p1 = 2 * kPi * kPi;  // pi L A, and pi L 4 pi r^2
  const auto& lights = scene->lights();
  EXPECT_NEAR(scene->light_probability(lights[0].get()), p0 / (p0 + p1), 1e-12);
  EXPECT_NEAR(scene->light_probability(lights[1].get()), p1 / (p0 + p1), 1e-12);
  int first = 0;
  for (int i = 0; i < 10000; ++i) {
    const Scene::LightChoice c = scene->choose_light((i + 0.5) / 10000);
    EXPECT_EQ(c.probability, scene->light_probability(c.light));
    first += c.light == lights[0].get();
  }
  EXPECT_NEAR(first / 10000.0, p0 / (p0 + p1), 1e-3);
  // With a light of no finite power among them, the choice is uniform.
  auto mixed = light_scene(R"({"type": "rect", "center": [0, 5, 0]}, {"type": "point", "position": [0, 1, 0]})");
  EXPECT_EQ(mixed->choose_light(0.2).light, mixed->lights()[0].get());
  EXPECT_EQ(mixed->choose_light(0.7).light, mixed->lights()[1].get());
  EXPECT_EQ(mixed->choose_light(0.7).probability, 0.5);
  // So is it with a directional light, whose power grows with the scene's bounds.
  auto sun = light_scene(R"({"type": "rect", "center": [0, 5, 0]}, {"type": "directional", "direction": [0, -1, 0]})",
                         R"({"type": "plane", "normal": [0, 1, 0], "material": "white"})");
  EXPECT_GT(sun->lights()[1]->power(), 1e12);
  EXPECT_EQ(sun->light_probability(sun->lights()[0].get()), 0.5);
  auto none = light_scene("");
  EXPECT_EQ(none->choose_light(0.5).light, nullptr);
}

}  // namespace
}  // namespace glint::test
