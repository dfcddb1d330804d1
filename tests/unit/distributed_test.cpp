// Distributed ray tracing: the Whitted image where Whitted's assumptions hold, soft shadows and
// glossy reflection against the path tracer, its convergence rate, extreme lights, threads.
#include "integrator_test_util.h"

namespace glint::test {
namespace {

// A Whitted scene: floor, phong spheres with highlights, a mirror, glass, two point lights.
std::string whitted_scene(const std::string& integrator) {
  return R"({"film": {"width": 32, "height": 24},
    "camera": {"type": "pinhole", "position": [0, 1.5, 5], "look_at": [0, 0.6, 0], "fov": 45},
    "integrator": )" + integrator + R"(,
    "background": [0.2, 0.3, 0.5],
    "materials": {"floor": {"type": "phong", "color": {"type": "checker", "color1": 0.9, "color2": [0.6, 0.1, 0.1]}},
                  "shiny": {"type": "phong", "color": [0.2, 0.5, 0.9], "phong": 0.8, "phong_size": 60, "specular": 0.3},
                  "glass": {"type": "glass", "ior": 1.5, "absorption": [0.1, 0.05, 0]}},
    "shapes": [{"type": "plane", "normal": [0, 1, 0], "material": "floor"},
               {"type": "sphere", "center": [-1.2, 0.6, 0], "radius": 0.6, "material": "shiny"},
               {"type": "sphere", "center": [0, 0.6, -0.5], "radius": 0.6, "material": {"type": "mirror"}},
               {"type": "sphere", "center": [1.2, 0.6, 0.3], "radius": 0.6, "material": "glass"}],
    "lights": [{"type": "point", "position": [-4, 6, 5], "color": 0.8},
               {"type": "point", "position": [3, 4, 2], "color": [0.3, 0.3, 0.4]}]})";
}

TEST(Distributed, ConvergesToTheWhittedImageWithDeltaLights) {
  // With delta lights and no glossy-only lobes, distributed traces Whitted's rays over the same
  // pixel samples, so the two images agree far below the 1e-3 the comparison allows.
  auto whitted = scene_from_json(whitted_scene(R"({"type": "whitted"})"));
  auto distributed = scene_from_json(whitted_scene(R"({"type": "distributed"})"));
  const double e = rmse(red_channel(render_film(*whitted, 16)), red_channel(render_film(*distributed, 16)));
  std::printf("distributed against whitted, 16 spp: rmse %.3g\n", e);
  EXPECT_LT(e, 1e-3);
}

TEST(Distributed, SoftShadowAgreesWithThePathTracersDirectLight) {
  // A floor, an occluder and a rect light: with max_depth 1 the path tracer gives direct light
  // only, which is everything distributed computes here (no ambient: ambient_light 0).
  auto distributed = scene_from_json(soft_shadow_scene(R"({"type": "distributed"})"));
  auto path = scene_from_json(soft_shadow_scene(R"({"type": "path", "max_depth": 1})"));
  const auto a = red_channel(render_film(*distributed, 256)), b = red_channel(render_film(*path, 256, 1));
  std::vector<double> diff;
  for (size_t i = 0; i < a.size(); ++i) diff.push_back(a[i] - b[i]);
  const auto d = mean_and_error(diff);
  EXPECT_NEAR(d.mean, 0, 3 * d.standard_error + 1e-6) << "standard error " << d.standard_error;
}

TEST(Distributed, GlossyMirrorMatchesThePathTracerWithMis) {
  // A rough mirror floor reflecting a rect light, nothing else: every path is E G L, which both
  // integrators sample with MIS of light and lobe. Their means must agree within noise.
  const auto scene = [](const std::string& integrator) {
    return R"({"film": {"width": 16, "height": 16, "filter": "box"},
      "camera": {"type": "pinhole", "position": [0, 1, 3], "look_at": [0, 0, 0], "fov": 40},
      "integrator": )" + integrator + R"(, "ambient_light": 0,
      "shapes": [{"type": "plane", "normal": [0, 1, 0], "material": {"type": "mirror", "roughness": 0.3}}],
      "lights": [{"type": "rect", "center": [0, 1.5, -1.5], "edge_u": [1, 0, 0], "edge_v": [0, 0.5, 0.866],
                  "color": 2}]})";
  };
  auto distributed = scene_from_json(scene(R"({"type": "distributed"})"));
  auto path = scene_from_json(scene(R"({"type": "path"})"));
  const auto a = red_channel(render_film(*distributed, 64)), b = red_channel(render_film(*path, 64, 1));
  std::vector<double> diff;
  for (size_t i = 0; i < a.size(); ++i) diff.push_back(a[i] - b[i]);
  const auto d = mean_and_error(diff);
  ASSERT_GT(mean_and_error(a).mean, 0.01);
  EXPECT_NEAR(d.mean, 0, 3 * d.standard_error + 1e-6) << "mean " << mean_and_error(a).mean;
}

TEST(Distributed, ErrorFallsAsOneOverSqrtN) {
  auto scene = scene_from_json(soft_shadow_scene(R"({"type": "distributed"})"));
  const auto reference = red_channel(render_film(*scene, 8192, 7));
  std::vector<double> errors;
  const double slope = convergence_slope(*scene, {4, 8, 16, 32, 64, 128}, 3, reference, &errors);
  EXPECT_GE(slope, -0.6);
  EXPECT_LE(slope, -0.4);
  std::printf("distributed slope %.3f; rmse", slope);
  for (double e : errors) std::printf(" %.4g", e);
  std::printf("\n");
}

TEST(Distributed, TinyBrightLightsNeverGiveNanOrInfinity) {
  auto scene = scene_from_json(R"({"film": {"width": 16, "height": 16},
    "camera": {"type": "pinhole", "position": [0, 1, 2], "look_at": [0, 0, 0], "fov": 40},
    "integrator": {"type": "distributed"},
    "materials": {"white": {"type": "phong", "color": 0.8, "phong": 1, "phong_size": 1000}},
    "shapes": [{"type": "plane", "normal": [0, 1, 0], "material": "white"},
               {"type": "sphere", "center": [0.2, 0.3, 0], "radius": 0.3, "material": {"type": "mirror", "roughness": 0.01}}],
    "lights": [{"type": "point", "position": [0, 1e-9, 0], "color": 1e10, "falloff": "inverse_square"},
               {"type": "sphere", "center": [-0.3, 0.2, 0.1], "radius": 1e-6, "color": 1e14}]})");
  const Film f = render_film(*scene, 8);
  EXPECT_EQ(f.nonfinite_samples(), 0u);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) ASSERT_TRUE(is_finite(f.at(x, y).rgb)) << x << "," << y;
}

TEST(Distributed, SameImageAtOneAndTwoThreads) {
  auto scene = scene_from_json(soft_shadow_scene(R"({"type": "distributed"})"));
  std::vector<double> one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = red_channel(render_film(*scene, 8));
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = red_channel(render_film(*scene, 8));
  }
  EXPECT_EQ(one, two);
}

}  // namespace
}  // namespace glint::test
