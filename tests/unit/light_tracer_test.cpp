// The light_tracer integrator against closed-form caustics: a flat mirror reflecting a point light
// onto a floor (the mirror-image light), the focus of a glass ball, and the caustic Whitted misses.
#include "integrator_test_util.h"
#include "test_util.h"

#include "glint/math/optics.h"
#include "glint/render/render.h"

#include <nlohmann/json.hpp>

#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>

namespace glint::test {
namespace {


// A white Lambertian floor (BRDF 1/pi) at y = 0, a point light (colour 1, intensity pi) at height
// h = 0.5 and a horizontal mirror (reflectance rho = 0.8) at y = 0.75, seen from between them. The
// caustic on the floor is the light of the mirror image at height H = 1, times rho:
//   E(x) = rho pi H / (|x|^2 + H^2)^(3/2),  L = E / pi.
std::string mirror_scene(const std::string& integrator) {
  return R"({"film": {"width": 24, "height": 24},
    "camera": {"type": "pinhole", "position": [0, 0.6, 0.0001], "look_at": [0, 0, 0], "fov": 90},
    "integrator": )" + integrator + R"(,
    "ambient_light": 0,
    "materials": {"floor": {"type": "phong", "color": 1, "diffuse": 1, "ambient": 0},
                  "mirror": {"type": "mirror", "tint": 0.8}},
    "shapes": [{"type": "plane", "material": "floor"},
               {"type": "plane", "normal": [0, -1, 0], "offset": -0.75, "material": "mirror"}],
    "lights": [{"type": "point", "position": [0, 0.5, 0], "color": 1, "falloff": "inverse_square"}]})";
}

std::string light_tracer(long photons, double radius, int passes = 1) {
  return R"({"type": "light_tracer", "photons": )" + std::to_string(photons) + R"(, "radius": )" +
         std::to_string(radius) + R"(, "passes": )" + std::to_string(passes) + "}";
}

// The floor point each pixel centre sees.
std::vector<Vec3> floor_points(const Scene& scene) {
  std::vector<Vec3> points;
  for (int y = 0; y < scene.film.height; ++y)
    for (int x = 0; x < scene.film.width; ++x) {
      CameraSample cs;
      cs.film = Vec2((x + 0.5) / scene.film.width, (y + 0.5) / scene.film.height);
      cs.lens = Vec2(0.5);
      Hit hit;
      points.push_back(scene.intersect(scene.camera().generate_ray(cs), hit) ? hit.p : Vec3(kInfinity));
    }
  return points;
}

double exact_mirror_caustic(const Vec3& p) { return 0.8 * 1.0 / std::pow(p.x * p.x + p.z * p.z + 1.0, 1.5); }

// Relative RMSE and mean relative error of the caustic (light_tracer minus whitted) over the image.
struct CausticError {
  double rmse = 0, bias = 0;
  double centre_bias = 0;  // mean relative error within 0.35 of the axis, where E is concave
};

CausticError mirror_caustic_error(const std::string& integrator) {
  auto lt = scene_from_json(mirror_scene(integrator));
  auto wh = scene_from_json(mirror_scene(R"({"type": "whitted"})"));
  const Film a = render_film(*lt), b = render_film(*wh);
  const auto points = floor_points(*lt);
  CausticError e;
  int n = 0, centre = 0;
  for (int y = 0; y < lt->film.height; ++y)
    for (int x = 0; x < lt->film.width; ++x) {
      const Vec3& p = points[y * lt->film.width + x];
      if (!std::isfinite(p.x)) continue;
      const double exact = exact_mirror_caustic(p);
      const double rel = (a.at(x, y).rgb.x - b.at(x, y).rgb.x) / exact - 1;
      e.rmse += rel * rel;
      e.bias += rel;
      ++n;
      if (p.x * p.x + p.z * p.z < sqr(0.35)) e.centre_bias += rel, ++centre;
    }
  e.rmse = std::sqrt(e.rmse / n);
  e.bias /= n;
  e.centre_bias /= centre;
  return e;
}

TEST(LightTracer, WhittedDirectLightIsTheExactDirectTerm) {
  // Sanity of the reference: Whitted's floor is the direct light pi h / d^3 / pi alone.
  auto wh = scene_from_json(mirror_scene(R"({"type": "whitted"})"));
  const Film f = render_film(*wh);
  const auto points = floor_points(*wh);
  const Vec3 p = points[12 * 24 + 12];
  EXPECT_NEAR(f.at(12, 12).rgb.x, 0.5 / std::pow(p.x * p.x + p.z * p.z + 0.25, 1.5), 1e-6);
}

TEST(LightTracer, MirrorCausticConvergesToTheMirrorImageLight) {
  // Photons x4 and radius x 4^(-1/6) per step: the variance term falls as 1/(N r^2), the bias as r^2.
  const long photons[] = {25000, 100000, 400000, 1600000};
  double log_n[4], log_e[4];
  for (int i = 0; i < 4; ++i) {
    const double r = 0.2 * std::pow(4.0, -i / 6.0);
    const auto t0 = std::chrono::steady_clock::now();
    const CausticError e = mirror_caustic_error(light_tracer(photons[i], r));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("mirror caustic: %8ld photons, r = %.4f: relative RMSE %.4f, bias %+.4f (%.2f s)\n", photons[i], r,
                e.rmse, e.bias, seconds);
    log_n[i] = std::log(double(photons[i]));
    log_e[i] = std::log(e.rmse);
    if (i > 0) EXPECT_LT(log_e[i], log_e[i - 1]) << photons[i];
  }
  EXPECT_LT(std::exp(log_e[3]), 0.05);
  double mx = 0, my = 0, sxy = 0, sxx = 0;
  for (int i = 0; i < 4; ++i) mx += log_n[i] / 4, my += log_e[i] / 4;
  for (int i = 0; i < 4; ++i) sxy += (log_n[i] - mx) * (log_e[i] - my), sxx += sqr(log_n[i] - mx);
  const double slope = sxy / sxx;
  std::printf("mirror caustic: RMSE ~ N^%.3f (the variance limit at r ~ N^(-1/6) is N^(-1/3))\n", slope);
  EXPECT_LT(slope, -0.2);
  EXPECT_GT(slope, -0.6);
}

TEST(LightTracer, ProgressiveRadiusReductionShrinksTheBias) {
  // The curvature of E makes a wide gather biased low near the axis: to leading order by
  // Laplacian(E) / E * (second moment of the kernel) / 4 = -6 * (r^2 / 3) / 4 = -r^2 / 2 at the
  // centre under the Epanechnikov kernel. Averaging passes whose r^2 shrinks by (i + alpha)/(i + 1)
  // scales that bias by the mean of r_i^2 / r_1^2.
  const double r0 = 0.5, alpha = 2.0 / 3.0;
  double first = 0;
  for (int passes : {1, 4, 16}) {
    double r2 = 1, mean_r2 = 0;
    for (int i = 1; i <= passes; ++i) mean_r2 += r2 / passes, r2 *= (i + alpha) / (i + 1);
    const CausticError e = mirror_caustic_error(light_tracer(100000, r0, passes));
    if (passes == 1) first = e.centre_bias;
    std::printf("progressive: %2d passes of 100000 photons, r1 = %.1f: bias near the axis %+.4f (ratio %.3f, "
                "mean r^2 ratio %.3f), relative RMSE %.4f\n",
                passes, r0, e.centre_bias, e.centre_bias / first, mean_r2, e.rmse);
    EXPECT_LT(e.centre_bias, 0.0);
    EXPECT_NEAR(e.centre_bias / first, mean_r2, 0.1) << passes;
  }
}

TEST(LightTracer, ImageDoesNotDependOnThreadCount) {
  auto scene = scene_from_json(mirror_scene(light_tracer(20000, 0.1)));
  std::vector<Film> films;
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    films.push_back(render_film(*scene, 2, 7));
  }
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 24; ++x) ASSERT_EQ(films[0].at(x, y).rgb, films[1].at(x, y).rgb) << x << "," << y;
}

TEST(LightTracer, DeclaresCausticTransport) {
  auto scene = scene_from_json(mirror_scene(light_tracer(10, 0.1)));
  EXPECT_TRUE(scene->integrator().transport() & kTransportCaustics);
  EXPECT_TRUE(scene->integrator().transport() & kTransportDeltaLights);
}

TEST(LightTracer, BadParametersAreErrors) {
  EXPECT_NE(scene_error(mirror_scene(light_tracer(0, 0.1))).find("photons"), std::string::npos);
  EXPECT_NE(scene_error(mirror_scene(light_tracer(10, -1))).find("radius"), std::string::npos);
  EXPECT_NE(scene_error(mirror_scene(R"({"type": "light_tracer", "kernel": "gauss"})")).find("kernel"),
            std::string::npos);
}

// A glass ball (n = 1.5, R = 1) at the origin under parallel light from above: paraxial rays
// focus at f = n R / (2 (n - 1)) = 1.5 from the centre. A small floor disc at depth z sits on the
// axis; one pixel looks at its centre from the side, so the pixel is the caustic alone (the floor
// is in the ball's shadow and ambient is 0). The brightest depth is the focus.
double ball_focus_radiance(double z, double radius, long photons) {
  const std::string text = R"({"film": {"width": 1, "height": 1},
    "camera": {"type": "pinhole", "position": [1.5, )" + std::to_string(0.3 - z) + R"(, 0], "look_at": [0, )" +
                           std::to_string(-z) + R"(, 0], "fov": 0.2},
    "integrator": {"type": "light_tracer", "photons": )" + std::to_string(photons) + R"(, "radius": )" +
                           std::to_string(radius) + R"(},
    "ambient_light": 0,
    "materials": {"floor": {"type": "phong", "color": 1, "diffuse": 1, "ambient": 0},
                  "glass": {"type": "glass", "ior": 1.5}},
    "shapes": [{"type": "sphere", "radius": 1, "material": "glass"},
               {"type": "disc", "center": [0, )" + std::to_string(-z) + R"(, 0], "radius": 0.3, "material": "floor"}],
    "lights": [{"type": "directional", "direction": [0, -1, 0], "color": 1}]})";
  auto scene = scene_from_json(text);
  return render_film(*scene).at(0, 0).rgb.x;
}

TEST(LightTracer, GlassBallFocusesParallelLightAtTheParaxialFocalDistance) {
  // Spherical aberration puts the marginal focus nearer the ball, so a finite gather radius finds
  // the brightest spot a little short of f; it moves onto f as the radius shrinks.
  const double f = 1.5 * 1.0 / (2 * (1.5 - 1));
  double previous_error = kInfinity;
  for (double radius : {0.02, 0.01, 0.005}) {
    std::vector<double> z, value;
    for (double d = 1.3; d <= 1.6001; d += 0.015) {
      z.push_back(d);
      value.push_back(ball_focus_radiance(d, radius, long(300000 * 0.02 / radius)));
    }
    const size_t best = std::max_element(value.begin(), value.end()) - value.begin();
    ASSERT_GT(best, 0u);
    ASSERT_LT(best, z.size() - 1);
    // The vertex of the parabola through the brightest sample and its neighbours.
    const double a = value[best - 1], b = value[best], c = value[best + 1], h = z[1] - z[0];
    const double peak = z[best] + 0.5 * h * (a - c) / (a - 2 * b + c);
    const double error = (peak - f) / f;
    std::printf("glass ball focus, r = %.3f: brightest at %.4f from the centre, paraxial f = %.4f (%+.2f%%)\n", radius,
                peak, f, 100 * error);
    EXPECT_LT(std::abs(error), previous_error);
    previous_error = std::abs(error);
  }
  EXPECT_LT(previous_error, 0.03);
}

// caustic_glass_sphere.json at a low resolution, by either integrator.
std::unique_ptr<Scene> glass_sphere_scene(const std::string& integrator) {
  std::ifstream in(std::string(GLINT_SOURCE_DIR) + "/scenes/caustic_glass_sphere.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["film"]["width"] = 80;
  j["film"]["height"] = 60;
  j["film"]["spp"] = 1;
  if (integrator == "whitted") j["integrator"] = {{"type", "whitted"}, {"max_depth", 8}};
  return scene_from_json(j.dump());
}

// Where light through the ball lands, traced analytically: per 0.05 cell of the floor, the flux of
// rays refracted twice (with Fresnel transmission), and the direct flux the same rays would bring
// without the ball, split into rays the ball blocks and rays that miss it.
struct BallFootprint {
  std::map<std::pair<int, int>, Vec3> cells;  // (through, blocked, unblocked)
  static std::pair<int, int> cell(const Vec3& p) { return {int(std::floor(p.x / 0.05)), int(std::floor(p.z / 0.05))}; }
};

BallFootprint trace_ball(const Vec3& light, const Vec3& centre, double radius, double ior) {
  BallFootprint fp;
  const Vec3 axis = glm::normalize(centre - light);
  const double cos_max = std::cos(1.4 * std::asin(radius / glm::length(centre - light)));
  Vec3 t, b;
  orthonormal_basis(axis, t, b);
  Pcg32 rng(11);
  auto floor_at = [](const Vec3& o, const Vec3& d, Vec3& p) {
    if (d.y >= 0) return false;
    p = o - (o.y / d.y) * d;
    return true;
  };
  auto sphere_t = [&](const Vec3& o, const Vec3& d, bool far) {  // unit d
    const Vec3 oc = o - centre;
    const double bq = glm::dot(oc, d), c = glm::dot(oc, oc) - radius * radius, disc = bq * bq - c;
    if (disc < 0) return -1.0;
    return far ? -bq + std::sqrt(disc) : -bq - std::sqrt(disc);
  };
  for (int i = 0; i < 2000000; ++i) {
    const double cz = 1 - rng.next_double() * (1 - cos_max), sz = std::sqrt(1 - cz * cz);
    const double phi = 2 * kPi * rng.next_double();
    const Vec3 d = glm::normalize(sz * std::cos(phi) * t + sz * std::sin(phi) * b + cz * axis);
    Vec3 p;
    const double t0 = sphere_t(light, d, false);
    if (floor_at(light, d, p)) fp.cells[BallFootprint::cell(p)][t0 > 0 ? 1 : 2] += 1;
    if (t0 <= 0) continue;
    const Vec3 p0 = light + t0 * d, n0 = glm::normalize(p0 - centre);
    const auto d1 = refract(d, n0, 1 / ior);
    if (!d1) continue;
    const Vec3 u1 = glm::normalize(*d1);
    const double w0 = 1 - fresnel_dielectric(glm::dot(-d, n0), ior);
    const Vec3 p1 = p0 + sphere_t(p0, u1, true) * u1, n1 = -glm::normalize(p1 - centre);
    const auto d2 = refract(u1, n1, ior);
    if (!d2) continue;
    const double w1 = 1 - fresnel_dielectric(glm::dot(-u1, n1), 1 / ior);
    if (floor_at(p1, glm::normalize(*d2), p)) fp.cells[BallFootprint::cell(p)][0] += w0 * w1;
  }
  return fp;
}

TEST(LightTracer, WhittedMissesTheGlassBallCausticThatLightTracerAdds) {
  auto lt = glass_sphere_scene("light_tracer");
  auto wh = glass_sphere_scene("whitted");
  const Film a = render_film(*lt), b = render_film(*wh);
  const Vec3 light = lt->lights()[0]->position();
  const BallFootprint fp = trace_ball(light, Vec3(0, 1, 0), 1.0, 1.5);
  const auto points = floor_points(*lt);
  // A pixel's class comes from its cell and the 8 around it, so the gather's blur and the cell
  // size cannot move it across a boundary.
  auto neighbourhood = [&](const Vec3& p, double& min_ratio, double& max_ratio, Vec3& sum) {
    const auto c = BallFootprint::cell(p);
    min_ratio = kInfinity, max_ratio = 0, sum = Vec3(0.0);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dz = -1; dz <= 1; ++dz) {
        const auto it = fp.cells.find({c.first + dx, c.second + dz});
        if (it == fp.cells.end() || it->second[1] + it->second[2] < 100) return false;  // beyond the sampled cone
        const double ratio = it->second[0] / (it->second[1] + it->second[2]);  // caustic over direct irradiance
        min_ratio = std::min(min_ratio, ratio), max_ratio = std::max(max_ratio, ratio);
        sum += it->second;
      }
    return true;
  };
  int focused = 0, shadowed = 0, outside = 0, outside_changed = 0;
  double outside_diff = 0, outside_whitted = 0;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x) {
      const Vec3& p = points[y * 80 + x];
      if (!std::isfinite(p.x) || std::abs(p.y) > 1e-6) continue;  // the ball or the sky
      double lo, hi;
      Vec3 flux;
      if (!neighbourhood(p, lo, hi, flux)) continue;
      const double diff = a.at(x, y).rgb.x - b.at(x, y).rgb.x, whitted = b.at(x, y).rgb.x;
      if (lo > 2) {
        ++focused;
        EXPECT_GT(diff, 0.5 * whitted) << "in the caustic at " << x << "," << y;
      } else if (flux[2] == 0 && hi < 0.3) {
        ++shadowed;
        EXPECT_LT(diff, 0.0) << "in the shadow at " << x << "," << y;
      } else if (flux[0] == 0 && flux[1] == 0) {
        // Lit directly and out of reach of the refracted light; the ball's Fresnel reflection
        // still scatters a few photons here (L S D too), faint on average.
        ++outside;
        outside_diff += diff, outside_whitted += whitted;
        outside_changed += std::abs(diff) > 0.02 * whitted;
      }
    }
  std::printf("glass ball: outside the refracted footprint light_tracer adds %.2f%% of whitted's light on average "
              "(reflected photons), %d of %d pixels differ by more than 2%%\n",
              100 * outside_diff / outside_whitted, outside_changed, outside);
  EXPECT_GE(outside_diff, 0.0);
  EXPECT_LT(outside_diff, 0.05 * outside_whitted);
  std::printf("glass ball: %d caustic pixels brighter, %d shadow pixels darker, %d lit pixels unchanged\n", focused,
              shadowed, outside);
  EXPECT_GT(focused, 4);
  EXPECT_GT(shadowed, 20);
  EXPECT_GT(outside, 40);
}

}  // namespace
}  // namespace glint::test
