#include "glint/math/sampling.h"

#include <bit>

namespace glint {
namespace {

uint32_t reverse_bits(uint32_t i) {
  i = (i << 16) | (i >> 16);
  i = ((i & 0x00ff00ff) << 8) | ((i & 0xff00ff00) >> 8);
  i = ((i & 0x0f0f0f0f) << 4) | ((i & 0xf0f0f0f0) >> 4);
  i = ((i & 0x33333333) << 2) | ((i & 0xcccccccc) >> 2);
  return ((i & 0x55555555) << 1) | ((i & 0xaaaaaaaa) >> 1);
}

// Sobol's second dimension (the first is the bit-reversed index): together the (0,2)-sequence.
uint32_t sobol_dimension2(uint32_t i) {
  uint32_t x = 0;
  for (uint32_t v = 1u << 31; i; i >>= 1, v ^= v >> 1)
    if (i & 1) x ^= v;
  return x;
}

// Laine and Karras's (2011) hash-based permutation, with Burley's constants ("Practical Hash-based
// Owen Scrambling", JCGT 2020): bit j of the result is bit j of x flipped by a random function
// of the seed and the bits below j.
uint32_t laine_karras_permutation(uint32_t x, uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

// Owen's nested uniform scrambling of a binary fraction (bit 31 is the first digit): every digit
// is flipped by a random function of the digits before it.
uint32_t nested_uniform_scramble(uint32_t x, uint32_t seed) {
  return reverse_bits(laine_karras_permutation(reverse_bits(x), seed));
}

// A random permutation of the indices below 2^bits, for shuffling the order in which a pair sees
// the samples. Nested uniform scrambling of the index itself (Burley 2020, section 4): every bit
// then depends on all the bits above it, so bits below 2^bits map one to one among themselves,
// and the lowest bit, which decides the sample's first digit, depends on all the others. (The
// other way round, each bit depending on the bits below, would keep that digit tied to the
// index's lowest bit in every pair alike.) Indices from 2^bits up keep their high bits.
uint32_t shuffle_index(uint32_t i, uint32_t seed, int bits) {
  const uint32_t mask = bits >= 32 ? ~0u : (1u << bits) - 1;
  return (i & ~mask) | (nested_uniform_scramble(i, seed) & mask);
}

double to_unit(uint32_t bits) { return std::min(bits * 0x1p-32, 0x1.fffffffffffffp-1); }

// 2D pairs served by Owen-scrambled (0,2)-sequences: pixel, lens, shutter time and the first
// light and lobe samples of a path.
constexpr int kStratifiedDimensions = 8;

}  // namespace

Sampler::Sampler(uint64_t seed, int px, int py, uint32_t sample_index, uint32_t sample_count)
    : pixel_hash_(hash_combine(hash_combine(mix_bits(seed), static_cast<uint32_t>(px)),
                               static_cast<uint32_t>(py))),
      index_(sample_index),
      count_bits_(sample_count > 1 ? std::bit_width(sample_count - 1) : 0),
      rng_(hash_combine(pixel_hash_, sample_index), pixel_hash_) {}

double Sampler::get_1d() {
  ++dimension_;
  return rng_.next_double();
}

Vec2 Sampler::get_2d() {
  const int d = dimension_;
  dimension_ += 2;
  if (d / 2 < kStratifiedDimensions) {
    // Each pair takes the pixel's samples in its own order (a random permutation of the indices
    // below the sample count's power of two), so pairs are independent of
    // each other: with one order for all, the lens position would be a function of the pixel
    // position, and their joint integral would be wrong in every pixel.
    const uint64_t h = hash_combine(pixel_hash_, static_cast<uint64_t>(d) + 1000);
    const uint64_t h2 = mix_bits(h);
    const uint32_t i = shuffle_index(index_, static_cast<uint32_t>(h2 >> 32), count_bits_);
    return Vec2(to_unit(nested_uniform_scramble(reverse_bits(i), static_cast<uint32_t>(h >> 32))),
                to_unit(nested_uniform_scramble(sobol_dimension2(i), static_cast<uint32_t>(h2))));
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
