#include "glint/sampling.h"

namespace glint {
namespace {

// Sobol's first two dimensions, the (0,2)-sequence, with random-digit scrambling by XOR.
uint32_t van_der_corput(uint32_t i, uint32_t scramble) {
  i = (i << 16) | (i >> 16);
  i = ((i & 0x00ff00ff) << 8) | ((i & 0xff00ff00) >> 8);
  i = ((i & 0x0f0f0f0f) << 4) | ((i & 0xf0f0f0f0) >> 4);
  i = ((i & 0x33333333) << 2) | ((i & 0xcccccccc) >> 2);
  i = ((i & 0x55555555) << 1) | ((i & 0xaaaaaaaa) >> 1);
  return i ^ scramble;
}

uint32_t sobol_dimension2(uint32_t i, uint32_t scramble) {
  for (uint32_t v = 1u << 31; i; i >>= 1, v ^= v >> 1)
    if (i & 1) scramble ^= v;
  return scramble;
}

double to_unit(uint32_t bits) { return std::min(bits * 0x1p-32, 0x1.fffffffffffffp-1); }

constexpr int kStratifiedDimensions = 4;  // 2D pairs served by the (0,2)-sequence

}  // namespace

Sampler::Sampler(uint64_t seed, int px, int py, uint32_t sample_index, uint32_t /*sample_count*/)
    : pixel_hash_(hash_combine(hash_combine(mix_bits(seed), static_cast<uint32_t>(px)),
                               static_cast<uint32_t>(py))),
      index_(sample_index),
      rng_(hash_combine(pixel_hash_, sample_index), pixel_hash_) {}

double Sampler::get_1d() {
  ++dimension_;
  return rng_.next_double();
}

Vec2 Sampler::get_2d() {
  const int d = dimension_;
  dimension_ += 2;
  if (d / 2 < kStratifiedDimensions) {
    const uint64_t h = hash_combine(pixel_hash_, static_cast<uint64_t>(d) + 1000);
    return Vec2(to_unit(van_der_corput(index_, static_cast<uint32_t>(h))),
                to_unit(sobol_dimension2(index_, static_cast<uint32_t>(h >> 32))));
  }
  const double a = rng_.next_double();
  return Vec2(a, rng_.next_double());
}

Vec2 sample_uniform_disk(const Vec2& u) {
  const Vec2 o = 2.0 * u - Vec2(1.0);
  if (o.x == 0 && o.y == 0) return Vec2(0.0);
  double r, theta;
  if (std::abs(o.x) > std::abs(o.y)) {
    r = o.x;
    theta = (kPi / 4) * (o.y / o.x);
  } else {
    r = o.y;
    theta = kPi / 2 - (kPi / 4) * (o.x / o.y);
  }
  return r * Vec2(std::cos(theta), std::sin(theta));
}

Vec3 sample_cosine_hemisphere(const Vec2& u) {
  const Vec2 d = sample_uniform_disk(u);
  return Vec3(d.x, d.y, std::sqrt(std::max(0.0, 1.0 - d.x * d.x - d.y * d.y)));
}

Vec3 sample_uniform_sphere(const Vec2& u) {
  const double z = 1 - 2 * u.x;
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  const double phi = 2 * kPi * u.y;
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

}  // namespace glint
