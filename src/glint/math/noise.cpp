#include "glint/math/noise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace glint {
namespace {

// A permutation of 0..255 shuffled (Fisher-Yates) by a fixed 64-bit LCG, stored twice so that
// lattice hashes never wrap.
struct Permutation {
  std::array<uint8_t, 512> p{};
  Permutation() {
    std::array<int, 256> q{};
    for (int i = 0; i < 256; ++i) q[i] = i;
    uint64_t s = 0x9E3779B97F4A7C15ull;
    for (int i = 255; i > 0; --i) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      const int j = int((s >> 33) % uint64_t(i + 1));
      std::swap(q[i], q[j]);
    }
    for (int i = 0; i < 512; ++i) p[i] = uint8_t(q[i & 255]);
  }
};
const Permutation kPermutation;

// Perlin 2002: the twelve directions toward the cube's edge midpoints, padded to 16 with four of
// them again so a hash picks one with a mask.
constexpr int kGradients[16][3] = {{1, 1, 0},  {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1},  {-1, 0, 1},
                                   {1, 0, -1}, {-1, 0, -1}, {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1},
                                   {1, 1, 0},  {0, -1, 1}, {-1, 1, 0}, {0, -1, -1}};

double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }

double corner(int hash, double x, double y, double z) {
  const int* g = kGradients[hash & 15];
  return g[0] * x + g[1] * y + g[2] * z;
}

}  // namespace

double perlin_noise(const Vec3& q) {
  const double fx = std::floor(q.x), fy = std::floor(q.y), fz = std::floor(q.z);
  // The lattice repeats every 256 cells; wrap in double first so huge coordinates stay defined.
  const int X = int(fx - 256 * std::floor(fx / 256)), Y = int(fy - 256 * std::floor(fy / 256)),
            Z = int(fz - 256 * std::floor(fz / 256));
  const double x = q.x - fx, y = q.y - fy, z = q.z - fz;
  const double u = fade(x), v = fade(y), w = fade(z);
  const auto& P = kPermutation.p;
  const int a = P[X] + Y, aa = P[a] + Z, ab = P[a + 1] + Z;
  const int b = P[X + 1] + Y, ba = P[b] + Z, bb = P[b + 1] + Z;
  auto lerp = [](double t, double lo, double hi) { return lo + t * (hi - lo); };
  return lerp(w,
              lerp(v, lerp(u, corner(P[aa], x, y, z), corner(P[ba], x - 1, y, z)),
                   lerp(u, corner(P[ab], x, y - 1, z), corner(P[bb], x - 1, y - 1, z))),
              lerp(v, lerp(u, corner(P[aa + 1], x, y, z - 1), corner(P[ba + 1], x - 1, y, z - 1)),
                   lerp(u, corner(P[ab + 1], x, y - 1, z - 1), corner(P[bb + 1], x - 1, y - 1, z - 1))));
}

Vec3 perlin_vector_noise(const Vec3& p) {
  // Offsets far apart compared with the noise's correlation length (one cell), and not integers,
  // so the three components share no lattice zeros.
  return {perlin_noise(p + Vec3(31.416, 47.853, 12.793)), perlin_noise(p + Vec3(-83.337, 9.127, 61.549)),
          perlin_noise(p + Vec3(17.911, -59.621, -35.273))};
}

double fbm(const Vec3& p, const Octaves& o) {
  double sum = 0, amplitude = 1, frequency = 1;
  for (int i = 0; i < o.octaves; ++i, amplitude *= o.omega, frequency *= o.lambda)
    sum += amplitude * perlin_noise(frequency * p);
  return sum;
}

double perlin_turbulence(const Vec3& p, const Octaves& o) {
  double sum = 0, amplitude = 1, frequency = 1;
  for (int i = 0; i < o.octaves; ++i, amplitude *= o.omega, frequency *= o.lambda)
    sum += amplitude * std::abs(perlin_noise(frequency * p));
  return sum;
}

double pov_noise(const Vec3& p) { return std::clamp(0.5 * (perlin_noise(p) + 1), 0.0, 1.0); }

double pov_turbulence(const Vec3& p, const Octaves& o) {
  double sum = std::clamp(2 * pov_noise(p) - 0.5, 0.0, 1.0);
  double amplitude = o.omega, frequency = o.lambda;
  for (int i = 1; i < o.octaves; ++i, amplitude *= o.omega, frequency *= o.lambda)
    sum += amplitude * (2 * pov_noise(frequency * p) - 0.5);
  return sum;
}

Vec3 pov_vector_turbulence(const Vec3& p, const Octaves& o) {
  Vec3 sum(0.0);
  double amplitude = 1, frequency = 1;
  for (int i = 0; i < o.octaves; ++i, amplitude *= o.omega, frequency *= o.lambda)
    sum += amplitude * perlin_vector_noise(frequency * p);
  return sum;
}

}  // namespace glint
