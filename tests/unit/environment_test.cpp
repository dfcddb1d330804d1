// The environment light and the piecewise-constant distributions it samples with: samples
// against pdfs (chi-square, p > 1e-3), pdfs integrating to 1, the lat-long mapping against
// OpenImageIO's lookups, sampling concentrating on the sun of the bundled sky, the environment
// seen by escaped and reflected rays, and bad input.
#include "chi_square.h"
#include "test_util.h"

#include "glint/math/distribution.h"
#include "glint/math/latlong.h"
#include "glint/math/sampling.h"
#include "glint/render/image_io.h"
#include "glint/render/render.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace glint::test {
namespace {

constexpr double kMinPValue = 1e-3;
const std::string kCamera = R"({"type": "pinhole", "position": [0, 0, 10], "look_at": [0, 0, 0]})";
const std::string kSky = std::string(GLINT_SOURCE_DIR) + "/scenes/textures/sky.hdr";

// A w x h RGB EXR in the temporary folder whose pixel (x, y) holds colour(x, y); a fresh name per
// call, since the TextureSystem keeps files open by name.
std::string write_test_environment(int w, int h, const std::function<Color(int, int)>& colour) {
  static int count = 0;
  Image image;
  image.width = w;
  image.height = h;
  image.channels = 3;
  image.channel_names = {"R", "G", "B"};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Color c = colour(x, y);
      image.pixels.insert(image.pixels.end(), {float(c.x), float(c.y), float(c.z)});
    }
  const auto path = std::filesystem::temp_directory_path() /
                    ("glint-environment-test-" + std::to_string(::getpid()) + "-" + std::to_string(count++) + ".exr");
  write_image(image, path);
  return path.string();
}

std::unique_ptr<Scene> environment_scene(const std::string& light, const std::string& shapes = "",
                                         const std::string& integrator = R"({"type": "whitted"})") {
  return scene_from_json(R"({"film": {"width": 4, "height": 4},
    "camera": {"type": "pinhole", "position": [0, 0, 10], "look_at": [0, 0, 0]},
    "integrator": )" + integrator + R"(, "ambient_light": 0,
    "shapes": [)" + shapes + R"(], "lights": [)" + light + "]}");
}

std::string file_light(const std::string& path, const std::string& extra = "") {
  return R"({"type": "environment", "file": ")" + path + "\"" + extra + "}";
}

// Chi-square of a light's sample(p, .) against its pdf(p, .) over the sphere, binned about axis,
// for two seeds, with every sample's pdf, radiance and irradiance checked against pdf() and
// escaped(); and the pdf's integral over the sphere.
void expect_light_sampling_matches_pdf(const Light& light, const Vec3& axis, const std::string& what) {
  const Vec3 p(0.3, -0.2, 0.1);
  for (uint64_t seed : {1u, 2u}) {
    int checked = 0;
    const auto sample = [&](const Vec2& u) -> std::optional<Vec3> {
      const LightSample s = light.sample(p, u);
      if (!(s.pdf > 0)) return std::nullopt;
      if (checked++ < 2000) {
        EXPECT_TRUE(s.infinite);
        EXPECT_NEAR(light.pdf(p, s.wi) / s.pdf, 1.0, 1e-6) << what;
        const Color e = light.escaped(ray(p, s.wi));
        EXPECT_NEAR(s.radiance.y, e.y, 1e-6 * (1 + e.y)) << what;
        EXPECT_NEAR(s.irradiance.y, s.radiance.y / s.pdf, 1e-9 * s.irradiance.y) << what;
      }
      return s.wi;
    };
    const auto pdf = [&](const Vec3& w) { return light.pdf(p, w); };
    const ChiSquareResult r = chi_square_directions(sample, pdf, axis, 1000000, seed);
    std::printf("  chi-square %-36s seed %d: p = %.4f (X2 %.1f, dof %d, pdf integral %.6f)\n", what.c_str(),
                int(seed), r.p_value, r.statistic, r.dof, r.pdf_integral);
    EXPECT_GT(r.p_value, kMinPValue) << what << ", " << r.worst_bin;
    EXPECT_NEAR(r.pdf_integral, 1.0, 2e-3) << what;
  }
}

// The integral of pdf over the sphere on a lat-long grid of the light's frame (`frame` takes it to
// the world), refine x refine points per cell of the nu x nv image. Each point stands for the solid
// angle of its part of the cell, Jacobian 2 pi^2 sin(theta) at the point times ds dt, which makes
// the sum exact for a density piecewise constant in (s, t), as the light claims its density is.
double integrate_pdf_latlong(const Light& light, int nu, int nv, int refine, const Transform& frame = Transform()) {
  double sum = 0;
  const int mu = nu * refine, mv = nv * refine;
  for (int v = 0; v < mv; ++v)
    for (int u = 0; u < mu; ++u) {
      const Vec2 st((u + 0.5) / mu, (v + 0.5) / mv);
      sum += light.pdf(Vec3(0.0), frame.vector(latlong_to_direction(st))) * latlong_jacobian(st.y) / (double(mu) * mv);
    }
  return sum;
}

// Chi-square of an image environment's samples binned in its own lat-long coordinates, bins of
// group x group pixels, with the expected count of each bin from pdf() by integrate_pdf_latlong's
// rule (exact); sampled directions go back to (s, t) through direction_to_latlong.
ChiSquareResult chi_square_latlong(const Light& light, int nu, int nv, int group, int samples, uint64_t seed) {
  const int bu = nu / group, bv = nv / group;
  std::vector<double> observed(size_t(bu) * bv, 0.0), expected(size_t(bu) * bv, 0.0);
  Pcg32 rng(seed);
  for (int i = 0; i < samples; ++i) {
    const LightSample s = light.sample(Vec3(0.0), Vec2(rng.next_double(), rng.next_double()));
    const Vec2 st = direction_to_latlong(s.wi);
    observed[size_t(std::min(int(st.y * bv), bv - 1)) * bu + std::min(int(st.x * bu), bu - 1)] += 1;
  }
  for (int v = 0; v < nv; ++v)
    for (int u = 0; u < nu; ++u) {
      const Vec2 st((u + 0.5) / nu, (v + 0.5) / nv);
      expected[size_t(v / group) * bu + u / group] +=
          samples * light.pdf(Vec3(0.0), latlong_to_direction(st)) * latlong_jacobian(st.y) / (double(nu) * nv);
    }
  return chi_square_test(observed, expected);
}

TEST(Distribution, OneDimensionalSamplesMatchPdf) {
  const Distribution1D d({0.0, 2.0, 0.5, 0.0, 3.0, 1.0, 0.0});
  EXPECT_NEAR(d.integral(), 6.5 / 7, 1e-12);
  // Bins at half the cell width test the density inside each cell as well as between them.
  const int bins = 14, n = 200000;
  std::vector<double> observed(bins, 0.0), expected(bins, 0.0);
  Pcg32 rng(4);
  for (int i = 0; i < n; ++i) {
    double pdf;
    const double x = d.sample(rng.next_double(), &pdf);
    EXPECT_NEAR(pdf, d.pdf(x), 1e-12);
    observed[std::min(int(x * bins), bins - 1)] += 1;
  }
  double integral = 0;
  for (int b = 0; b < bins; ++b) {
    expected[b] = n * d.pdf((b + 0.5) / bins) / bins;
    integral += d.pdf((b + 0.5) / bins) / bins;
  }
  EXPECT_NEAR(integral, 1.0, 1e-12);
  const ChiSquareResult r = chi_square_test(observed, expected);
  std::printf("  chi-square 1D distribution: p = %.4f (dof %d)\n", r.p_value, r.dof);
  EXPECT_GT(r.p_value, kMinPValue) << r.worst_bin;
  EXPECT_EQ(observed[0] + observed[1] + observed[6] + observed[7] + observed[12] + observed[13], 0);
}

TEST(Distribution, ZeroFunctionIsUniform) {
  const Distribution1D d(std::vector<double>(5, 0.0));
  EXPECT_EQ(d.integral(), 0);
  for (double x : {0.0, 0.3, 0.99}) EXPECT_NEAR(d.pdf(x), 1.0, 1e-12);
  EXPECT_NEAR(d.sample(0.25), 0.25, 1e-12);
  EXPECT_EQ(d.pdf(1.5), 0);
  EXPECT_EQ(d.pdf(-0.1), 0);
}

TEST(Distribution, TwoDimensionalSamplesMatchPdfAndIntegrateToOne) {
  const int nu = 7, nv = 5;
  std::vector<double> f(nu * nv);
  for (int v = 0; v < nv; ++v)
    for (int u = 0; u < nu; ++u) f[v * nu + u] = (u + v) % 3 == 0 ? 0.0 : 1.0 + u * v + 0.3 * u;
  const Distribution2D d(f, nu, nv);
  const int bu = 2 * nu, bv = 2 * nv, n = 400000;
  std::vector<double> observed(bu * bv, 0.0), expected(bu * bv, 0.0);
  Pcg32 rng(11);
  for (int i = 0; i < n; ++i) {
    double pdf;
    const Vec2 p = d.sample(Vec2(rng.next_double(), rng.next_double()), &pdf);
    ASSERT_TRUE(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1);
    EXPECT_NEAR(pdf, d.pdf(p), 1e-9 * pdf);
    observed[std::min(int(p.y * bv), bv - 1) * bu + std::min(int(p.x * bu), bu - 1)] += 1;
  }
  double integral = 0;
  for (int v = 0; v < bv; ++v)
    for (int u = 0; u < bu; ++u) {
      const double cell = d.pdf(Vec2((u + 0.5) / bu, (v + 0.5) / bv)) / (bu * bv);
      expected[v * bu + u] = n * cell;
      integral += cell;
      // The density is the function over its integral.
      EXPECT_NEAR(d.pdf(Vec2((u + 0.5) / bu, (v + 0.5) / bv)) * d.integral(), f[(v / 2) * nu + u / 2], 1e-9);
    }
  EXPECT_NEAR(integral, 1.0, 1e-12);
  const ChiSquareResult r = chi_square_test(observed, expected);
  std::printf("  chi-square 2D distribution: p = %.4f (dof %d)\n", r.p_value, r.dof);
  EXPECT_GT(r.p_value, kMinPValue) << r.worst_bin;
}

TEST(LatLong, DirectionsAndCoordinatesRoundTrip) {
  // The documented axes: +y the top row, +z the centre column, +x a quarter across, -x three
  // quarters, -z the seam (s = 0, the same column as s = 1).
  EXPECT_NEAR(direction_to_latlong(Vec3(0, 1, 0)).y, 0.0, 1e-15);
  EXPECT_NEAR(direction_to_latlong(Vec3(0, -1, 0)).y, 1.0, 1e-15);
  const std::pair<Vec3, Vec2> axes[] = {{Vec3(0, 0, 1), Vec2(0.5, 0.5)},
                                        {Vec3(1, 0, 0), Vec2(0.25, 0.5)},
                                        {Vec3(-1, 0, 0), Vec2(0.75, 0.5)},
                                        {Vec3(0, 0, -1), Vec2(0.0, 0.5)}};
  for (const auto& [d, st] : axes) {
    EXPECT_NEAR(direction_to_latlong(d).x, st.x, 1e-15) << d.x << " " << d.z;
    EXPECT_NEAR(direction_to_latlong(d).y, st.y, 1e-15);
    EXPECT_NEAR(glm::length(latlong_to_direction(st) - d), 0.0, 1e-15);
  }
  Pcg32 rng(5);
  for (int i = 0; i < 10000; ++i) {
    const Vec3 d = sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double()));
    EXPECT_NEAR(glm::length(latlong_to_direction(direction_to_latlong(3.7 * d)) - d), 0.0, 1e-12);
    const Vec2 st(rng.next_double(), 0.001 + 0.998 * rng.next_double());
    EXPECT_NEAR(glm::length(direction_to_latlong(latlong_to_direction(st)) - st), 0.0, 1e-12);
  }
  // The Jacobian: the solid angle of the whole square is 4 pi.
  double sphere = 0;
  for (int j = 0; j < 1000; ++j) sphere += latlong_jacobian((j + 0.5) / 1000) / 1000;
  EXPECT_NEAR(sphere, 4 * kPi, 1e-4);
}

TEST(EnvironmentLight, MappingMatchesOpenImageIoLookups) {
  // Red is the column index and green the row: a lookup returns (s w - 1/2, t h - 1/2), linear in
  // each, so interpolation of any order reproduces it away from the seam and the poles.
  const int w = 64, h = 32;
  const std::string path = write_test_environment(w, h, [](int x, int y) { return Color(x, y, 1.0); });
  auto scene = environment_scene(file_light(path));
  const Light& env = *scene->lights()[0];
  Pcg32 rng(7);
  for (int i = 0; i < 500; ++i) {
    const Vec2 st(0.1 + 0.8 * rng.next_double(), 0.1 + 0.8 * rng.next_double());
    const Color c = env.escaped(ray(Vec3(1, 2, 3), 2.5 * latlong_to_direction(st)));
    EXPECT_NEAR(c.x, st.x * w - 0.5, 2e-3) << st.x << " " << st.y;
    EXPECT_NEAR(c.y, st.y * h - 0.5, 2e-3) << st.x << " " << st.y;
  }
  // +x is a quarter across, the horizon half-way down.
  const Color px = env.escaped(ray(Vec3(0.0), Vec3(1, 0, 0)));
  EXPECT_NEAR(px.x, 0.25 * w - 0.5, 2e-3);
  EXPECT_NEAR(px.y, 0.5 * h - 0.5, 2e-3);
  // A rotation of 90 degrees about y turns +x into -z: the ray along -z sees what +x saw.
  auto turned = environment_scene(file_light(path, R"(, "transform": [{"rotate": {"axis": [0, 1, 0], "angle": 90}}])"));
  const Color mz = turned->lights()[0]->escaped(ray(Vec3(0.0), Vec3(0, 0, -1)));
  EXPECT_NEAR(mz.x, px.x, 2e-3);
  EXPECT_NEAR(mz.y, px.y, 2e-3);
}

TEST(EnvironmentLight, SkySamplesMatchPdf) {
  auto scene = environment_scene(file_light(kSky));
  const Light& env = *scene->lights()[0];
  for (uint64_t seed : {1u, 2u}) {
    const ChiSquareResult r = chi_square_latlong(env, 256, 128, 4, 1000000, seed);
    std::printf("  chi-square sky (64 x 32 lat-long bins) seed %d: p = %.4f (X2 %.1f, dof %d)\n", int(seed), r.p_value,
                r.statistic, r.dof);
    EXPECT_GT(r.p_value, kMinPValue) << r.worst_bin;
  }
  // Every sample's pdf, radiance and irradiance agree with pdf() and escaped().
  Pcg32 rng(3);
  for (int i = 0; i < 5000; ++i) {
    const LightSample s = env.sample(Vec3(1, 0, 0), Vec2(rng.next_double(), rng.next_double()));
    ASSERT_GT(s.pdf, 0);
    EXPECT_NEAR(env.pdf(Vec3(1, 0, 0), s.wi) / s.pdf, 1.0, 1e-6);
    EXPECT_NEAR(s.radiance.y, env.escaped(ray(Vec3(0.0), s.wi)).y, 1e-6 * (1 + s.radiance.y));
    EXPECT_NEAR(s.irradiance.y, s.radiance.y / s.pdf, 1e-9 * s.irradiance.y);
  }
  const double integral = integrate_pdf_latlong(env, 256, 128, 3);
  std::printf("  sky pdf integral over the sphere (768 x 384 points): %.10f\n", integral);
  EXPECT_NEAR(integral, 1.0, 1e-9);
}

TEST(EnvironmentLight, RotatedImageSamplesMatchPdf) {
  // A sharp bright block, rotated: the pdf follows the environment's frame.
  const std::string path = write_test_environment(
      40, 20, [](int x, int y) { return (x / 5 == 3 && y / 4 == 1) ? Color(50, 40, 30) : Color(0.2); });
  auto scene = environment_scene(file_light(path, R"(, "transform": [{"rotate": {"axis": [1, 0, 1], "angle": 70}}])"));
  expect_light_sampling_matches_pdf(*scene->lights()[0], Vec3(0, 1, 0), "rotated block image");
  const double integral = integrate_pdf_latlong(*scene->lights()[0], 40, 20, 4, Transform::rotate(Vec3(1, 0, 1), 70));
  std::printf("  rotated block pdf integral over the sphere: %.10f\n", integral);
  EXPECT_NEAR(integral, 1.0, 1e-9);
}

TEST(EnvironmentLight, SamplingConcentratesOnTheSun) {
  // The share of samples within 3 degrees of the sun against the sun's share of the power, from
  // the image's pixels (exact row solid angles) independently of the sampling code.
  const Image sky = read_image(kSky);
  const Vec3 sun = latlong_to_direction(Vec2(200.0 / 360, (90.0 - 35) / 180));
  const double cap = std::cos(3.0 * kPi / 180);
  double total = 0, near_sun = 0;
  for (int y = 0; y < sky.height; ++y) {
    const double solid = 2 * kPi * (std::cos(kPi * y / sky.height) - std::cos(kPi * (y + 1) / sky.height)) / sky.width;
    for (int x = 0; x < sky.width; ++x) {
      const double e = solid * (sky.at(x, y, 0) + sky.at(x, y, 1) + sky.at(x, y, 2)) / 3;
      total += e;
      const Vec3 d = latlong_to_direction(Vec2((x + 0.5) / sky.width, (y + 0.5) / sky.height));
      if (glm::dot(d, sun) > cap) near_sun += e;
    }
  }
  const double expected = near_sun / total;
  auto scene = environment_scene(file_light(kSky));
  const Light& env = *scene->lights()[0];
  const int n = 200000;
  int hits = 0;
  Pcg32 rng(13);
  for (int i = 0; i < n; ++i)
    if (glm::dot(env.sample(Vec3(0.0), Vec2(rng.next_double(), rng.next_double())).wi, sun) > cap) ++hits;
  const double fraction = double(hits) / n;
  std::printf("  samples within 3 degrees of the sun: %.4f; its share of the power: %.4f\n", fraction, expected);
  EXPECT_GT(expected, 0.2);  // the sun matters in this sky
  EXPECT_NEAR(fraction, expected, 0.02 * expected + 4 * std::sqrt(expected * (1 - expected) / n));
}

TEST(EnvironmentLight, UniformEnvironment) {
  auto scene = environment_scene(R"({"type": "environment", "color": [0.5, 1, 2], "scale": 2})");
  const Light& env = *scene->lights()[0];
  EXPECT_FALSE(env.is_delta());
  Pcg32 rng(17);
  for (int i = 0; i < 100; ++i) {
    const Vec3 d = sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double()));
    EXPECT_NEAR(env.pdf(Vec3(0.0), d), 1 / (4 * kPi), 1e-15);
    const Color e = env.escaped(ray(Vec3(0.0), d));
    EXPECT_EQ(e, Color(1, 2, 4));
    const LightSample s = env.sample(Vec3(1, 2, 3), Vec2(rng.next_double(), rng.next_double()));
    EXPECT_NEAR(s.pdf, 1 / (4 * kPi), 1e-15);
    EXPECT_NEAR(s.irradiance.z, 16 * kPi, 1e-12);
  }
  expect_light_sampling_matches_pdf(env, Vec3(0, 0, 1), "uniform environment");
}

TEST(EnvironmentLight, PhotonsAndPowerOfAUniformEnvironment) {
  // A unit sphere in a uniform environment of radiance 1: the flux through the bounding disc of
  // radius R = sqrt(3) (the box's half-diagonal) is pi R^2 * 4 pi.
  auto scene = environment_scene(R"({"type": "environment"})",
                                 R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": {"type": "phong"}})");
  const Light& env = *scene->lights()[0];
  const double r2 = 3.0;
  EXPECT_NEAR(env.power(), kPi * r2 * 4 * kPi, 1e-9);
  Pcg32 rng(19);
  Color mean(0.0);
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    EmissionSample e;
    ASSERT_TRUE(env.sample_emission(Vec2(rng.next_double(), rng.next_double()),
                                    Vec2(rng.next_double(), rng.next_double()), e));
    // Every photon starts on the disc outside the bounding sphere and heads through it.
    EXPECT_NEAR(glm::length(e.ray.origin), std::sqrt(r2), 2 * std::sqrt(r2));
    EXPECT_LT(glm::dot(e.ray.origin, e.ray.direction), 0.0);
    const Vec3 closest = e.ray.origin - glm::dot(e.ray.origin, e.ray.direction) * e.ray.direction;
    EXPECT_LE(glm::length(closest), std::sqrt(r2) * (1 + 1e-12));
    mean += e.power / double(n);
  }
  EXPECT_NEAR(mean.x, env.power(), 1e-9 * env.power());
}

TEST(EnvironmentLight, EscapedRaysSeeTheEnvironmentOrTheBackground) {
  // Without an environment light, escaped rays see the background; with one, the environment
  // alone (two environments add).
  auto plain = scene_from_json(R"({"camera": )" + kCamera + R"(, "background": [0.1, 0.2, 0.3], "lights": [{"type": "point", "position": [0, 5, 0]}]})");
  EXPECT_EQ(plain->escaped(ray(Vec3(0.0), Vec3(0, 1, 0))), Color(0.1, 0.2, 0.3));
  auto lit = scene_from_json(R"({"camera": )" + kCamera + R"(, "background": [0.1, 0.2, 0.3], "lights": [{"type": "environment", "color": 0.5},
                                 {"type": "environment", "color": [1, 0, 0]}]})");
  EXPECT_EQ(lit->escaped(ray(Vec3(0.0), Vec3(0, 1, 0))), Color(1.5, 0.5, 0.5));
}

TEST(EnvironmentLight, GrazingAndDegenerateRaysGiveFiniteRadiance) {
  auto scene = environment_scene(file_light(kSky));
  const Light& env = *scene->lights()[0];
  const Vec3 dirs[] = {Vec3(0, 1, 0),      Vec3(0, -1, 0),       Vec3(1e-300, 1, 0), Vec3(0, 1e-12, 1),
                       Vec3(0, -1e-12, 1), Vec3(1, 1e-300, 1e-300), Vec3(1e-8, 1, 1e-8), Vec3(0, 0, -1),
                       Vec3(1e-200, 0, -1), Vec3(0, 0, 0)};
  for (const Vec3& d : dirs) {
    Ray r = ray(Vec3(0.0), d);
    const Color plain = env.escaped(r);
    EXPECT_TRUE(std::isfinite(plain.x + plain.y + plain.z) && plain.x >= 0 && plain.y >= 0 && plain.z >= 0)
        << d.x << " " << d.y << " " << d.z;
    EXPECT_TRUE(std::isfinite(env.pdf(Vec3(0.0), d))) << d.x << " " << d.y << " " << d.z;
    // Differentials: tiny, huge, and across the pole and the seam.
    for (double spread : {1e-9, 0.01, 0.5, 100.0}) {
      r.has_differentials = true;
      r.rx_direction = d + Vec3(spread, 0, 0);
      r.ry_direction = d + Vec3(0, 0, -spread);
      const Color c = env.escaped(r);
      EXPECT_TRUE(std::isfinite(c.x + c.y + c.z) && c.x >= 0 && c.y >= 0 && c.z >= 0)
          << d.x << " " << d.y << " " << d.z << " spread " << spread;
    }
  }
}

TEST(EnvironmentLight, MirrorSphereReflectsTheEnvironmentAndWhittedSkipsItsLight) {
  // Rows coloured by height: the top rows red, the bottom blue. A mirror sphere seen from above
  // along -y reflects the zenith at its pole; a diffuse sphere in the same light is black under
  // Whitted (POV-Ray's sky_sphere lights nothing), with no ambient light.
  const std::string path = write_test_environment(32, 16, [](int, int y) { return Color(y < 4 ? 3 : 0.1, 0.2, y >= 12 ? 2 : 0.1); });
  auto scene = environment_scene(file_light(path), R"({"type": "sphere", "center": [0, 0, 0], "radius": 1,
      "material": {"type": "mirror", "tint": 0.8}}, {"type": "sphere", "center": [5, 0, 0], "radius": 1,
      "material": {"type": "phong", "color": 1}})");
  const auto& whitted = dynamic_cast<const SamplingIntegrator&>(scene->integrator());
  const Light& env = *scene->lights()[0];
  Sampler sampler(1, 0, 0, 0, 1);
  const Color zenith = env.escaped(ray(Vec3(0.0), Vec3(0, 1, 0)));
  EXPECT_GT(zenith.x, 2.9);
  const Color pole = whitted.li(*scene, ray(Vec3(0, 5, 0), Vec3(0, -1, 0)), sampler, nullptr);
  EXPECT_NEAR(pole.x, 0.8 * zenith.x, 1e-6);
  EXPECT_NEAR(pole.z, 0.8 * zenith.z, 1e-6);
  // Off the pole the reflection follows the mirror law: seen along -z at height 0.6, the normal is
  // (0, 0.6, 0.8) and the reflected ray rises at 2 * 0.6 * 0.8 = 0.96 towards +z's side.
  const Vec3 n(0, 0.6, 0.8), d(0, 0, -1);
  const Vec3 reflected = d - 2 * glm::dot(d, n) * n;
  const Color side = whitted.li(*scene, ray(Vec3(0, 0.6, 10), d), sampler, nullptr);
  const Color seen = env.escaped(ray(Vec3(0.0), reflected));
  EXPECT_NEAR(side.x, 0.8 * seen.x, 1e-3 * (1 + seen.x));
  // Rays that miss everything see the environment, not the background.
  EXPECT_EQ(whitted.li(*scene, ray(Vec3(0, 5, 0), Vec3(0, 1, 0)), sampler, nullptr), zenith);
  EXPECT_EQ(whitted.li(*scene, ray(Vec3(5, 5, 0), Vec3(0, -1, 0)), sampler, nullptr), Color(0.0));
}

TEST(EnvironmentLight, BadInput) {
  const std::string missing = "/nonexistent/folder/sky.hdr";
  const std::string e = scene_error(R"({"camera": )" + kCamera + R"(, "lights": [
    {"type": "environment", "file": ")" + missing + R"("}]})");
  EXPECT_NE(e.find("test.json:2"), std::string::npos) << e;
  EXPECT_NE(e.find(missing), std::string::npos) << e;
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;
  // A file that is not an image.
  const auto junk = std::filesystem::temp_directory_path() / ("glint-environment-junk-" + std::to_string(::getpid()) + ".hdr");
  { std::ofstream(junk) << "not an image"; }
  const std::string j = scene_error(R"({"camera": )" + kCamera + R"(, "lights": [{"type": "environment", "file": ")" + junk.string() + R"("}]})");
  EXPECT_NE(j.find("test.json:1"), std::string::npos) << j;
  EXPECT_NE(j.find(junk.string()), std::string::npos) << j;
  std::filesystem::remove(junk);
  // The transform must be a rotation.
  EXPECT_NE(scene_error(R"({"camera": )" + kCamera + R"(, "lights": [{"type": "environment", "transform": [{"scale": 2}]}]})").find("rotation"),
            std::string::npos);
  EXPECT_NE(scene_error(R"({"camera": )" + kCamera + R"(, "lights": [{"type": "environment", "scale": -1}]})"), "");
}

}  // namespace
}  // namespace glint::test
