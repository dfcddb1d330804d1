// The path tracer against answers known in closed form (furnaces), its convergence rate, depth
// limits in trapping glass, extreme lights and thread-count independence.
#include "integrator_test_util.h"

namespace glint::test {
namespace {

// A camera close in front of a diffuse sphere of albedo a that fills its view.
std::string sphere_in_furnace(double albedo, const std::string& environment, const std::string& integrator) {
  const std::string a = std::to_string(albedo);
  return R"({"film": {"width": 24, "height": 24},
    "camera": {"type": "pinhole", "position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 10},
    "integrator": )" + integrator + "," + environment + R"(,
    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1,
                "material": {"type": "phong", "color": )" + a + R"(, "diffuse": 1, "ambient": 0}}]})";
}

TEST(PathTracer, FurnaceSphereInUniformBackgroundReturnsItsAlbedo) {
  // A convex object cannot see itself: every reflected ray escapes to the background of radiance
  // 1, so L = a * 1 exactly. Cosine sampling of a Lambertian surface weighs each sample exactly
  // a, so the estimate has no variance at all.
  for (double a : {0.3, 0.8}) {
    auto scene = scene_from_json(sphere_in_furnace(a, R"("background": 1)", R"({"type": "path"})"));
    const auto stats = mean_and_error(red_channel(render_film(*scene, 4)));
    EXPECT_NEAR(stats.mean, a, 1e-8) << "albedo " << a;
    EXPECT_LT(stats.standard_error, 1e-8);  // what fixed-point pixel sums round off
  }
}

TEST(PathTracer, FurnaceSphereUnderEnvironmentLightReturnsItsAlbedoWithMis) {
  // The same furnace lit by a uniform environment light instead: light samples and BSDF samples
  // both find it, weighted by the power heuristic. The mean must still be a.
  for (double a : {0.3, 0.8}) {
    auto scene = scene_from_json(sphere_in_furnace(
        a, R"("lights": [{"type": "environment", "color": 1}])", R"({"type": "path"})"));
    const auto stats = mean_and_error(red_channel(render_film(*scene, 4)));
    EXPECT_GT(stats.standard_error, 0);
    EXPECT_NEAR(stats.mean, a, 3 * stats.standard_error + 1e-9) << "albedo " << a;
    std::printf("environment furnace, albedo %.1f: mean %.5f, standard error %.5f\n", a, stats.mean,
                stats.standard_error);
  }
}

TEST(PathTracer, InsideADiffuseSphereEveryBounceCounts) {
  // A point light at the centre of a closed diffuse sphere of radius R and albedo a: the direct
  // irradiance is E0 = pi C / R^2 everywhere, the sphere sees only itself with uniform radiance L,
  // so L = a / pi (E0 + pi L), i.e. L = a C / (R^2 (1 - a)): the sum of infinitely many bounces,
  // which Russian roulette must leave unbiased.
  const double a = 0.6, C = 2, R = 2;
  auto scene = scene_from_json(R"({"film": {"width": 24, "height": 24},
    "camera": {"type": "pinhole", "position": [0.3, 0.2, 0.5], "look_at": [1, -1, -1], "fov": 60},
    "integrator": {"type": "path", "max_depth": 200},
    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 2,
                "material": {"type": "phong", "color": 0.6, "diffuse": 1, "ambient": 0}}],
    "lights": [{"type": "point", "position": [0, 0, 0], "color": 2, "falloff": "inverse_square"}]})");
  const auto stats = mean_and_error(red_channel(render_film(*scene, 16)));
  const double expected = a * C / (R * R * (1 - a));
  std::printf("inside the sphere: mean %.5f, standard error %.5f, exact %.5f\n", stats.mean, stats.standard_error,
              expected);
  EXPECT_NEAR(stats.mean, expected, 3 * stats.standard_error) << "standard error " << stats.standard_error;
  EXPECT_LT(stats.standard_error, 0.01 * expected);  // the test can tell a missing bounce (a^k)
}

TEST(PathTracer, ErrorFallsAsOneOverSqrtN) {
  auto scene = scene_from_json(soft_shadow_scene(R"({"type": "path", "max_depth": 4})"));
  const auto reference = red_channel(render_film(*scene, 8192, 7));
  std::vector<double> errors;
  const double slope = convergence_slope(*scene, {4, 8, 16, 32, 64, 128}, 3, reference, &errors);
  EXPECT_GE(slope, -0.6);
  EXPECT_LE(slope, -0.4);
  std::printf("path slope %.3f; rmse", slope);
  for (double e : errors) std::printf(" %.4g", e);
  std::printf("\n");
}

// A glass cube on a diffuse floor under an area light.
std::string glass_cube_scene(int max_depth, const std::string& camera) {
  return R"({"film": {"width": 20, "height": 16},
    "camera": )" + camera + R"(,
    "integrator": {"type": "path", "max_depth": )" + std::to_string(max_depth) + R"(, "rr_depth": 1024},
    "materials": {"white": {"type": "phong", "color": 0.5, "diffuse": 1, "ambient": 0},
                  "glass": {"type": "glass", "ior": 1.5}},
    "shapes": [{"type": "plane", "normal": [0, 1, 0], "material": "white"},
               {"type": "box", "min": [-0.5, 0.01, -0.5], "max": [0.5, 1.01, 0.5], "material": "glass"}],
    "lights": [{"type": "rect", "center": [0, 3, 0], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1], "color": 4}]})";
}

TEST(PathTracer, TotalInternalReflectionEndsAtTheDepthLimit) {
  // From inside a glass cube, a ray along (1, 1, 1) meets every face at 54.7 degrees, past the
  // critical angle of 41.8: it is reflected forever and must end at max_depth, black, not NaN.
  const std::string inside = R"({"type": "pinhole", "position": [0, 0.51, 0], "look_at": [1, 1.51, 1], "fov": 5})";
  for (int depth : {8, 256}) {
    auto scene = scene_from_json(glass_cube_scene(depth, inside));
    const Film f = render_film(*scene, 4);
    EXPECT_EQ(f.nonfinite_samples(), 0u);
    EXPECT_EQ(f.at(10, 8).rgb, Color(0.0)) << "max_depth " << depth;
  }
}

TEST(PathTracer, DepthLimitOnlyAddsLightAndLeavesTheRestInNoise) {
  // With the same seed, a deeper limit traces the same paths further: every pixel can only gain
  // (contributions are non-negative), and pixels that do not see the cube gain only what long
  // paths bring, far below the noise.
  const std::string outside = R"({"type": "pinhole", "position": [2, 2, 3], "look_at": [0, 0.4, 0], "fov": 50})";
  auto shallow = scene_from_json(glass_cube_scene(6, outside));
  auto deep = scene_from_json(glass_cube_scene(200, outside));
  const Film a = render_film(*shallow, 16), b = render_film(*deep, 16);
  EXPECT_EQ(a.nonfinite_samples() + b.nonfinite_samples(), 0u);
  std::vector<double> gain_outside;
  const Camera& camera = shallow->camera();
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      for (int c = 0; c < 3; ++c) ASSERT_GE(b.at(x, y).rgb[c], a.at(x, y).rgb[c]) << x << "," << y;
      // Pixels whose whole 3x3 neighbourhood of centre rays misses the cube.
      bool sees_cube = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          CameraSample cs;
          cs.film = Vec2((x + 0.5 + dx) / a.width(), (y + 0.5 + dy) / a.height());
          cs.lens = Vec2(0.5);
          Hit hit;
          if (shallow->intersect(camera.generate_ray(cs), hit) && hit.material->lobes() & kLobeTransmission)
            sees_cube = true;
        }
      if (!sees_cube) gain_outside.push_back(b.at(x, y).rgb.x - a.at(x, y).rgb.x);
    }
  ASSERT_GT(gain_outside.size(), 100u);
  const auto gain = mean_and_error(gain_outside);
  const auto level = mean_and_error(red_channel(a));
  EXPECT_LT(gain.mean, 0.01 * level.mean) << "mean gain " << gain.mean << " on " << level.mean;
}

TEST(PathTracer, TinyBrightLightsNeverGiveNanOrInfinity) {
  // A point light a hair above the floor, a minute sphere light of enormous radiance, glass.
  auto scene = scene_from_json(R"({"film": {"width": 16, "height": 16},
    "camera": {"type": "pinhole", "position": [0, 1, 2], "look_at": [0, 0, 0], "fov": 40},
    "integrator": {"type": "path", "max_depth": 16},
    "materials": {"white": {"type": "phong", "color": 0.8, "diffuse": 1, "phong": 1, "phong_size": 1000}},
    "shapes": [{"type": "plane", "normal": [0, 1, 0], "material": "white"},
               {"type": "sphere", "center": [0.2, 0.3, 0], "radius": 0.3, "material": {"type": "glass", "ior": 1.5}}],
    "lights": [{"type": "point", "position": [0, 1e-9, 0], "color": 1e10, "falloff": "inverse_square"},
               {"type": "sphere", "center": [-0.3, 0.2, 0.1], "radius": 1e-6, "color": 1e14}]})");
  const Film f = render_film(*scene, 8);
  EXPECT_EQ(f.nonfinite_samples(), 0u);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) ASSERT_TRUE(is_finite(f.at(x, y).rgb)) << x << "," << y;
}

TEST(PathTracer, ClampBoundsEverySample) {
  auto scene = scene_from_json(soft_shadow_scene(R"({"type": "path", "clamp": 0.05})"));
  const Film f = render_film(*scene, 16);
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) ASSERT_LE(max_component(f.at(x, y).rgb), 0.05 + 1e-9);
}

TEST(PathTracer, SameImageAtOneAndTwoThreads) {
  auto scene = scene_from_json(glass_cube_scene(
      12, R"({"type": "pinhole", "position": [2, 2, 3], "look_at": [0, 0.4, 0], "fov": 50})"));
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
