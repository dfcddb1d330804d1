// Emitting shapes as area lights (kits/shading/surface_emitter.h): area sampling against the
// irradiance known in closed form, the density a ray finds against the one sampling gave, photon
// power, and furnaces of emitting diffuse walls for the path tracer, distributed ray tracing and
// Whitted, whose answers are closed forms.
#include "integrator_test_util.h"

#include "glint/kits/shading/surface_emitter.h"
#include "glint/math/sampling.h"

namespace glint::test {
namespace {

// A closed cube [-1, 1]^3 as one mesh of 12 triangles, of a diffuse material with this
// reflectance and emission, seen from inside by the integrator given.
std::string emitting_cube(double reflectance, double emission, const std::string& integrator) {
  return R"({"film": {"width": 16, "height": 16},
    "camera": {"type": "pinhole", "position": [0.2, -0.1, 0.3], "look_at": [1, 0.5, -1], "fov": 70},
    "integrator": )" + integrator + R"(,
    "shapes": [{"type": "mesh", "name": "cube",
      "positions": [-1,-1,-1, 1,-1,-1, 1,1,-1, -1,1,-1, -1,-1,1, 1,-1,1, 1,1,1, -1,1,1],
      "indices": [0,2,1, 0,3,2, 4,5,6, 4,6,7, 0,1,5, 0,5,4, 3,7,6, 3,6,2, 0,4,7, 0,7,3, 1,2,6, 1,6,5],
      "material": {"type": "diffuse", "reflectance": )" + std::to_string(reflectance) +
         R"(, "emission": )" + std::to_string(emission) + "}}]}";
}

const Light& only_light(const Scene& scene) {
  EXPECT_EQ(scene.lights().size(), 1u);
  return *scene.lights().front();
}

TEST(SurfaceEmitter, IrradianceInsideAnEmittingCubeIsPiTimesItsRadiance) {
  // Every direction from a point inside a closed surface of uniform radiance L meets it, so the
  // irradiance on any plane there is pi L, whatever the point and the plane.
  auto scene = scene_from_json(emitting_cube(0, 1.5, R"({"type": "path"})"));
  const Light& light = only_light(*scene);
  EXPECT_FALSE(light.is_delta());
  for (const Vec3 p : {Vec3(0.0), Vec3(0.5, -0.7, 0.2)}) {
    for (const Vec3 n : {Vec3(0, 1, 0), glm::normalize(Vec3(1, -2, 0.5))}) {
      const int count = 400000;
      Pcg32 rng(11);
      double sum = 0, sum2 = 0;
      for (int i = 0; i < count; ++i) {
        const LightSample s = light.sample(p, Vec2(rng.next_double(), rng.next_double()));
        ASSERT_GT(s.pdf, 0);
        const double e = std::max(0.0, glm::dot(n, s.wi)) * s.irradiance.x;
        sum += e, sum2 += e * e;
      }
      const double mean = sum / count, error = std::sqrt((sum2 / count - mean * mean) / count);
      EXPECT_NEAR(mean, kPi * 1.5, 4 * error + 1e-3) << "at " << p.x << " " << p.y << " " << p.z;
    }
  }
}

TEST(SurfaceEmitter, DensityOfAPointARayMeetsIsTheDensityItWasSampledWith) {
  auto scene = scene_from_json(emitting_cube(0.5, 1, R"({"type": "path"})"));
  const Light& light = only_light(*scene);
  const Vec3 p(0.3, 0.1, -0.4);
  Pcg32 rng(3);
  for (int i = 0; i < 200; ++i) {
    const LightSample s = light.sample(p, Vec2(rng.next_double(), rng.next_double()));
    Ray ray;
    ray.origin = p;
    ray.direction = s.wi;
    Hit hit;
    ASSERT_TRUE(scene->intersect(ray, hit));
    EXPECT_NEAR(glm::length(hit.p - s.position), 0, 1e-5);
    EXPECT_NEAR(light.pdf_at(p, hit), s.pdf, 1e-9 * s.pdf);
    EXPECT_EQ(scene->emitter_of(hit.shape), &light);
  }
}

TEST(SurfaceEmitter, PhotonsCarryTheSurfacesPower) {
  // Both faces of 24 m^2 emitting radiance 2: 2 pi * 24 * 2 watts, which every photon carries
  // (constant emission makes the estimate exact).
  auto scene = scene_from_json(emitting_cube(0, 2, R"({"type": "path"})"));
  const Light& light = only_light(*scene);
  EXPECT_NEAR(light.power(), 2 * kPi * 24 * 2, 1e-9 * light.power());
  Pcg32 rng(5);
  for (int i = 0; i < 100; ++i) {
    EmissionSample e;
    ASSERT_TRUE(light.sample_emission(Vec2(rng.next_double(), rng.next_double()), Vec2(rng.next_double(), rng.next_double()), e));
    EXPECT_NEAR(e.power.x, light.power(), 1e-9 * light.power());
  }
}

TEST(SurfaceEmitter, OneSidedEmissionLeavesTheFrontFaceOnly) {
  // A quad facing down (+y is its back) of radiance 3, front only: pi * 1 * 3 watts; a point
  // above it receives nothing, one below receives light, and photons leave downwards.
  auto scene = scene_from_json(R"({"film": {"width": 4, "height": 4},
    "camera": {"type": "pinhole", "position": [0, -3, 0.01], "look_at": [0, 0, 0], "fov": 20},
    "integrator": {"type": "path"},
    "shapes": [{"type": "mesh", "positions": [-0.5,0,-0.5, 0.5,0,-0.5, 0.5,0,0.5, -0.5,0,0.5], "indices": [0,1,2, 0,2,3],
      "material": {"type": "diffuse", "reflectance": 0, "emission": 3, "emission_two_sided": false}}]})");
  const Light& light = only_light(*scene);
  EXPECT_NEAR(light.power(), kPi * 3, 1e-9);
  Pcg32 rng(9);
  for (int i = 0; i < 100; ++i) {
    const Vec2 u(rng.next_double(), rng.next_double());
    EXPECT_TRUE(is_black(light.sample(Vec3(0.1, 1, 0.2), u).irradiance));
    EXPECT_FALSE(is_black(light.sample(Vec3(0.1, -1, 0.2), u).irradiance));
    EmissionSample e;
    ASSERT_TRUE(light.sample_emission(u, Vec2(rng.next_double(), rng.next_double()), e));
    EXPECT_LT(e.ray.direction.y, 0);
    EXPECT_NEAR(e.power.x, kPi * 3, 1e-9);
  }
  // Seen from below, the front: radiance 3 where the camera meets the quad.
  const Film film = render_film(*scene, 1);
  EXPECT_NEAR(film.at(2, 2).rgb.x, 3, 1e-6);
}

TEST(SurfaceEmitter, PathTracerSumsEveryBounceOfAnEmittingFurnace) {
  // Inside a closed diffuse surface of reflectance a that emits L_e, the radiance is the same
  // everywhere: L = L_e + a L, so L = L_e / (1 - a), with emission found by both light and BSDF
  // samples and weighted by MIS.
  const double a = 0.5, le = 0.8;
  auto scene = scene_from_json(emitting_cube(a, le, R"({"type": "path", "max_depth": 200})"));
  const auto stats = mean_and_error(red_channel(render_film(*scene, 16)));
  std::printf("emitting furnace, path: mean %.5f, standard error %.5f, exact %.5f\n", stats.mean,
              stats.standard_error, le / (1 - a));
  EXPECT_NEAR(stats.mean, le / (1 - a), 4 * stats.standard_error + 1e-4);
}

TEST(SurfaceEmitter, DistributedAddsOneBounceOfDirectLight) {
  // Distributed ray tracing lights diffuse surfaces directly only: L = L_e + a pi L_e / pi.
  const double a = 0.5, le = 0.8;
  auto scene = scene_from_json(emitting_cube(a, le, R"({"type": "distributed"})"));
  const auto stats = mean_and_error(red_channel(render_film(*scene, 16)));
  EXPECT_NEAR(stats.mean, le * (1 + a), 4 * stats.standard_error + 1e-4);
}

TEST(SurfaceEmitter, WhittedSeesTheEmissionOfWhatItMeets) {
  // A black emitting cube: every camera ray sees exactly L_e.
  auto scene = scene_from_json(emitting_cube(0, 0.7, R"({"type": "whitted"})"));
  const auto stats = mean_and_error(red_channel(render_film(*scene, 1)));
  EXPECT_NEAR(stats.mean, 0.7, 1e-6);
}

TEST(SurfaceEmitter, AnEmittingQuadLightsLikeTheRectLightInItsPlace) {
  // A diffuse floor under a downward rect light, and under an emitting quad of the same size and
  // radiance: the same image but for noise. The camera, below the light's plane, sees neither; the
  // quad's upper face lights nothing.
  auto scene_with = [](const std::string& light, const std::string& shape) {
    return scene_from_json(R"({"film": {"width": 10, "height": 10},
      "camera": {"type": "pinhole", "position": [0, 0.5, 3], "look_at": [0, 0, 1.5], "fov": 50},
      "integrator": {"type": "path"},
      "shapes": [{"type": "mesh", "positions": [-3,0,-3, 3,0,-3, 3,0,3, -3,0,3], "indices": [0,2,1, 0,3,2],
                  "material": {"type": "diffuse", "reflectance": 0.6}})" + shape + R"(],
      "lights": [)" + light + "]}");
  };
  auto rect = scene_with(R"({"type": "rect", "center": [0, 1, 0], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1], "color": 4})", "");
  auto quad = scene_with("", R"(, {"type": "mesh", "positions": [-0.5,1,-0.5, 0.5,1,-0.5, 0.5,1,0.5, -0.5,1,0.5],
      "indices": [0,1,2, 0,2,3], "material": {"type": "diffuse", "reflectance": 0, "emission": 4}})");
  const auto a = red_channel(render_film(*rect, 256, 1)), b = red_channel(render_film(*quad, 256, 2));
  std::vector<double> difference;
  for (size_t i = 0; i < a.size(); ++i) difference.push_back(a[i] - b[i]);
  const auto d = mean_and_error(difference);
  std::printf("rect minus quad: mean %.5f, standard error %.5f\n", d.mean, d.standard_error);
  EXPECT_NEAR(d.mean, 0, 4 * d.standard_error + 1e-4);
}

TEST(SurfaceEmitter, ShapesThatCannotBeSampledAreSeenAndWarned) {
  std::vector<std::string> warnings;
  auto scene = scene_from_json(R"({"film": {"width": 4, "height": 4},
    "camera": {"type": "pinhole", "position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 10},
    "integrator": {"type": "whitted"},
    "shapes": [{"type": "sphere", "radius": 1, "material": {"type": "diffuse", "reflectance": 0, "emission": 0.25}}]})",
                               &warnings);
  EXPECT_TRUE(scene->lights().empty());
  bool warned = false;
  for (const auto& w : warnings) warned |= w.find("lights nothing by light sampling") != std::string::npos;
  EXPECT_TRUE(warned);
  const auto stats = mean_and_error(red_channel(render_film(*scene, 1)));
  EXPECT_NEAR(stats.mean, 0.25, 1e-6);
}

}  // namespace
}  // namespace glint::test
