// Random numbers and sample warps. Every sample derives from (seed, pixel, sample index,
// dimension), never from a thread's state, so images do not depend on the thread count.
#pragma once

#include "glint/math/math.h"

#include <cstdint>
#include <cstring>

namespace glint {

inline uint64_t mix_bits(uint64_t v) {  // splitmix64 finaliser
  v ^= v >> 31;
  v *= 0x7fb5d329728ea185ULL;
  v ^= v >> 27;
  v *= 0x81dadef4bc2dd44dULL;
  v ^= v >> 33;
  return v;
}

inline uint64_t hash_combine(uint64_t a, uint64_t b) { return mix_bits(a ^ (b + 0x9e3779b97f4a7c15ULL + (a << 6) + (a >> 2))); }

// A hash of a point's exact bits: randomness tied to where a ray landed, not to which thread shaded it.
inline uint64_t hash_point(const Vec3& v) {
  uint64_t h = 0;
  for (int i = 0; i < 3; ++i) {
    uint64_t bits;
    std::memcpy(&bits, &v[i], sizeof bits);
    h = hash_combine(h, bits);
  }
  return h;
}

// PCG32 (O'Neill 2014).
class Pcg32 {
 public:
  explicit Pcg32(uint64_t seed = 0x853c49e6748fea9bULL, uint64_t stream = 0xda3e39cb94b95bdbULL) {
    inc_ = (stream << 1u) | 1u;
    state_ = 0;
    next_u32();
    state_ += seed;
    next_u32();
  }
  uint32_t next_u32() {
    const uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + inc_;
    const uint32_t xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
    const uint32_t rot = static_cast<uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((-rot) & 31));
  }
  double next_double() { return std::min(next_u32() * 0x1p-32, 0x1.fffffffffffffp-1); }

 private:
  uint64_t state_, inc_;
};

// Samples for one pixel sample. The first few 2D dimensions (pixel, lens, time, ...) come from
// Owen-scrambled (0,2)-sequences, each pair taking the samples in its own random order, so every
// pair is stratified over a power-of-two sample count and independent of the others; the rest
// are PCG32 numbers.
class Sampler {
 public:
  Sampler(uint64_t seed, int px, int py, uint32_t sample_index, uint32_t sample_count);
  double get_1d();
  Vec2 get_2d();
  uint32_t sample_index() const { return index_; }

 private:
  uint64_t pixel_hash_;
  uint32_t index_;
  int count_bits_;  // the sample count's power of two: indices below it are shuffled per pair
  int dimension_ = 0;
  Pcg32 rng_;
};

Vec2 sample_uniform_disk(const Vec2& u);  // concentric mapping (Shirley and Chiu 1997), unit disk
Vec3 sample_cosine_hemisphere(const Vec2& u);  // around +z
inline double cosine_hemisphere_pdf(double cos_theta) { return std::max(cos_theta, 0.0) / kPi; }
Vec3 sample_uniform_sphere(const Vec2& u);

}  // namespace glint
