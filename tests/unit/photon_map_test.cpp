// The photon map: kd-tree queries against brute force, kernel normalisation, and the light pass:
// stored power against the closed-form fraction of the light's power that a mirror sends onto a
// floor, at any thread count.
#include "test_util.h"

#include "glint/kits/shading/photon_map.h"
#include "glint/kits/shading/photon_tracing.h"
#include "glint/math/sampling.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <cstdio>

namespace glint::test {
namespace {

// Photons in a box, half of them crowded onto a plane (as on a floor), many with equal coordinates.
std::vector<Photon> random_photons(size_t n, uint64_t seed) {
  Pcg32 rng(seed);
  std::vector<Photon> photons(n);
  for (size_t i = 0; i < n; ++i) {
    Photon& p = photons[i];
    p.position = glm::vec3(rng.next_double() * 4 - 2, rng.next_double() * 2, rng.next_double() * 4 - 2);
    if (i % 2) p.position.y = 0.0f;
    if (i % 7 == 0) p.position.x = 0.5f;
    p.power = glm::vec3(float(i));
  }
  return photons;
}

double distance2(const Photon& p, const Vec3& q) {
  const glm::vec3 d = p.position - glm::vec3(q);
  return double(d.x) * d.x + double(d.y) * d.y + double(d.z) * d.z;
}

TEST(PhotonMap, RadiusQueriesFindExactlyThePhotonsBruteForceFinds) {
  const PhotonMap map(random_photons(20000, 1));
  ASSERT_EQ(map.size(), 20000u);
  Pcg32 rng(2);
  std::vector<PhotonNeighbour> found;
  size_t total = 0;
  for (int q = 0; q < 300; ++q) {
    const Vec3 p(rng.next_double() * 5 - 2.5, rng.next_double() * 2.2 - 0.1, rng.next_double() * 5 - 2.5);
    const double r = 0.02 + 0.4 * rng.next_double();
    found.clear();
    map.within(p, r, found);
    std::vector<float> tree, brute;  // identified by power, which is the photon's original index
    for (const auto& n : found) {
      tree.push_back(map.photons()[n.index].power.x);
      EXPECT_NEAR(n.distance2, distance2(map.photons()[n.index], p), 1e-12);
    }
    for (const Photon& ph : map.photons())
      if (distance2(ph, p) <= r * r) brute.push_back(ph.power.x);
    std::sort(tree.begin(), tree.end());
    std::sort(brute.begin(), brute.end());
    ASSERT_EQ(tree, brute) << "query " << q;
    total += brute.size();
  }
  EXPECT_GT(total, 5000u);  // the queries did find photons
}

TEST(PhotonMap, NearestQueriesMatchBruteForceAndRespectTheRadius) {
  const PhotonMap map(random_photons(5000, 3));
  Pcg32 rng(4);
  std::vector<PhotonNeighbour> found;
  for (int q = 0; q < 200; ++q) {
    const Vec3 p(rng.next_double() * 4 - 2, rng.next_double() * 2, rng.next_double() * 4 - 2);
    const int k = 1 + q % 40;
    const double max_r = q % 3 == 0 ? 0.1 : 10.0;
    map.nearest(p, k, max_r, found);
    std::vector<double> brute;
    for (const Photon& ph : map.photons())
      if (distance2(ph, p) <= max_r * max_r) brute.push_back(distance2(ph, p));
    std::sort(brute.begin(), brute.end());
    brute.resize(std::min(brute.size(), size_t(k)));
    ASSERT_EQ(found.size(), brute.size()) << "query " << q;
    for (size_t i = 0; i < found.size(); ++i) EXPECT_EQ(found[i].distance2, brute[i]) << q << " " << i;
  }
}

TEST(PhotonMap, EmptyMapsAndDegenerateQueriesFindNothing) {
  std::vector<PhotonNeighbour> found;
  const PhotonMap empty;
  empty.within(Vec3(0.0), 1.0, found);
  empty.nearest(Vec3(0.0), 5, 1.0, found);
  EXPECT_TRUE(found.empty());
  const PhotonMap one(std::vector<Photon>(1));
  one.within(Vec3(0.0), 0.0, found);
  one.within(Vec3(0.0), -1.0, found);
  EXPECT_TRUE(found.empty());
  one.nearest(Vec3(0.0), 0, 1.0, found);
  EXPECT_TRUE(found.empty());
  one.within(Vec3(0.0), 1e-9, found);
  EXPECT_EQ(found.size(), 1u);
}

TEST(PhotonMap, KernelsIntegrateToOneOverTheDisc) {
  // 2 pi int_0^1 K(t) t dt = 1 (Simpson's rule, exact for these polynomials); zero outside.
  for (auto kernel : {PhotonKernel::Box, PhotonKernel::Cone, PhotonKernel::Epanechnikov}) {
    const int n = 1000;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
      const double t = double(i) / n;
      const double w = i == 0 || i == n ? 1 : (i % 2 ? 4 : 2);
      sum += w * photon_kernel(kernel, t) * t;
    }
    EXPECT_NEAR(2 * kPi * sum / (3 * n), 1.0, 1e-9);
    EXPECT_EQ(photon_kernel(kernel, 1.0001), 0.0);
    EXPECT_EQ(photon_kernel(kernel, -0.1), 0.0);
  }
  EXPECT_EQ(photon_kernel_from_name("cone"), PhotonKernel::Cone);
  EXPECT_THROW(photon_kernel_from_name("gauss"), std::invalid_argument);
}

// A point light (inverse_square: power 4 pi^2 C) at height 2, a mirror disc of radius a at height
// 3 facing down, an infinite white floor. Photons reach the floor via the mirror only if they leave
// into the disc's solid angle, a fraction (1 - h / sqrt(h^2 + a^2)) / 2 with h = 1; the mirror keeps
// `tint` of them. Direct photons are not stored (L D is the eye pass's direct light).
std::string mirror_over_floor(double tint) {
  return R"({"camera": {"type": "pinhole", "position": [0, 1, 5], "look_at": [0, 0, 0]},
    "materials": {"floor": {"type": "phong", "color": 1, "diffuse": 1},
                  "mirror": {"type": "mirror", "tint": )" + std::to_string(tint) + R"(}},
    "shapes": [{"type": "plane", "material": "floor"},
               {"type": "disc", "center": [0, 3, 0], "normal": [0, -1, 0], "radius": 1, "material": "mirror"}],
    "lights": [{"type": "point", "position": [0, 2, 0], "color": 0.5, "falloff": "inverse_square"}]})";
}

TEST(PhotonTracing, StoredPowerIsTheEmittedPowerTimesTheFractionReachingDiffuseViaMirrors) {
  const double fraction = (1 - 1 / std::sqrt(2.0)) / 2;
  const double emitted = 4 * kPi * kPi * 0.5;
  for (double tint : {1.0, 0.6}) {
    auto scene = scene_from_json(mirror_over_floor(tint));
    CausticPhotonOptions o;
    o.photons = 200000;
    const CausticPhotons result = trace_caustic_photons(*scene, o);
    EXPECT_NEAR(result.emitted_power, emitted, 1e-9 * emitted);
    const double stored = result.map.total_power().x;
    std::printf("mirror tint %.1f: stored %.5f of the emitted power, closed form %.5f (%zu photons)\n", tint,
                stored / emitted, tint * fraction, result.map.size());
    // Stratified emission makes the geometric fraction nearly exact; roulette at a tint below 1
    // keeps a binomial share (relative sd sqrt((1 - q) / (N q)) = 0.6% here).
    EXPECT_NEAR(stored / (emitted * tint * fraction), 1.0, tint == 1.0 ? 2e-3 : 0.02) << "tint " << tint;
    for (const Photon& p : result.map.photons()) {
      ASSERT_NEAR(p.position.y, 0.0f, 1e-5f);
      ASSERT_GT(p.direction.y, 0.0f);  // arrived from above
    }
  }
}

TEST(PhotonTracing, PhotonsDoNotDependOnThreadCountAndDependOnSeed) {
  auto scene = scene_from_json(mirror_over_floor(0.7));
  CausticPhotonOptions o;
  o.photons = 30000;
  std::vector<std::vector<Photon>> runs;
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    runs.push_back(trace_caustic_photons(*scene, o).map.photons());
  }
  ASSERT_EQ(runs[0].size(), runs[1].size());
  for (size_t i = 0; i < runs[0].size(); ++i) {
    ASSERT_EQ(runs[0][i].position, runs[1][i].position) << i;
    ASSERT_EQ(runs[0][i].power, runs[1][i].power) << i;
  }
  o.seed = 1;
  const auto other = trace_caustic_photons(*scene, o).map.photons();
  EXPECT_TRUE(other.size() != runs[0].size() || other[0].position != runs[0][0].position);
}

TEST(PhotonTracing, LightsWithoutFinitePowerEmitNothing) {
  // POV-Ray's no-falloff point light has no finite power: no photons, no crash.
  std::string text = mirror_over_floor(1.0);
  text.replace(text.find(R"(, "falloff": "inverse_square")"), 29, "");
  auto scene = scene_from_json(text);
  const CausticPhotons result = trace_caustic_photons(*scene, CausticPhotonOptions{});
  EXPECT_TRUE(result.map.empty());
  EXPECT_EQ(result.emitted_power, 0.0);
}

}  // namespace
}  // namespace glint::test
