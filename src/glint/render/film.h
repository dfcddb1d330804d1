// The film: linear, scene-referred RGB plus optional AOVs, and a count of the samples that were
// not finite (they are left out of their pixel and reported, never written silently).
#pragma once

#include "glint/math/math.h"

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace glint {

enum class PixelFilter { Box, Tent, Gaussian };

struct FilmSettings {
  int width = 640;
  int height = 480;
  int spp = 1;        // samples per pixel: the sampler spreads them, a FilmRegion says which to take
  uint64_t seed = 0;  // of every random sample
  PixelFilter filter = PixelFilter::Gaussian;
  bool aov_depth = false, aov_normal = false, aov_albedo = false;
  double aspect() const { return double(width) / double(height); }
};

// An offset from the pixel centre drawn in proportion to the filter (filter importance sampling,
// as pbrt-v4 does): every sample weighs 1 and touches only its own pixel, so tiles never share
// pixels and the image cannot depend on the order tiles finish in.
Vec2 sample_filter_offset(PixelFilter filter, const Vec2& u);

struct PixelValue {
  Color rgb{0.0};
  double depth = kInfinity;
  Vec3 normal{0.0};
  Color albedo{0.0};
};

// One pixel's samples, summed in fixed point (32 fractional bits, 128-bit integers). Integer
// addition is associative, so however a pixel's samples are split into passes or machines, the
// parts' sums merge to exactly the bits one render gives. The film stores the colour and the AOVs
// apart (Film::sum composes them), so that a render without AOVs keeps 44 bytes a pixel.
struct PixelSum {
  static constexpr double kScale = 4294967296.0;  // 2^32
  static constexpr double kLimit = 1073741824.0;  // radiance per sample is clamped to 2^30
  static constexpr int kMaxSpp = 1 << 20;         // samples a pixel may sum

  __int128 rgb[3];
  __int128 albedo[3];
  uint32_t count;        // finite samples
  bool has_first;        // holds sample 0, whose depth and normal are the AOVs
  float depth;           // meaningful when has_first
  float normal[3];

  // One instruction: the product fits in 62 bits.
  static int64_t to_fixed(double v) { return int64_t(std::clamp(v, -kLimit, kLimit) * kScale); }
  void add(const Color& radiance) {
    for (int c = 0; c < 3; ++c) rgb[c] += to_fixed(radiance[c]);
    ++count;
  }
  void add_albedo(const Color& a) {
    for (int c = 0; c < 3; ++c) albedo[c] += to_fixed(a[c]);
  }
  void merge(const PixelSum& other);
  PixelValue value() const;
};

// What part of the image a film holds: a window of pixels and a range of sample indices. A whole
// render covers [0, width) x [0, height) and samples [0, spp).
struct FilmRegion {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int sample_begin = 0, sample_end = 0;
  bool operator==(const FilmRegion&) const = default;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

class Film {
 public:
  explicit Film(const FilmSettings& settings);  // the whole image, every sample
  Film(const FilmSettings& settings, const FilmRegion& region);

  const FilmSettings& settings() const { return settings_; }
  const FilmRegion& region() const { return region_; }
  static FilmRegion whole(const FilmSettings& settings);
  int width() const { return settings_.width; }
  int height() const { return settings_.height; }

  // Pixels in image coordinates, inside the region's window. Without AOVs in the settings, the
  // AOV fields read as zero and are not stored.
  PixelSum sum(int x, int y) const;
  void set_sum(int x, int y, const PixelSum& sum);
  PixelValue at(int x, int y) const { return sum(x, y).value(); }
  void set(int x, int y, const PixelValue& v);  // one sample of value v (tests, synthetic films)

  void report_nonfinite(int x, int y, uint64_t count);
  uint64_t nonfinite_samples() const { return log_->samples.load(); }
  std::string nonfinite_summary() const;  // "" when there were none

 private:
  size_t index(int x, int y) const { return size_t(y - region_.y0) * region_.width() + size_t(x - region_.x0); }
  struct NonFiniteLog {
    std::atomic<uint64_t> samples{0}, pixels{0};
    std::mutex mutex;
    int first_x = -1, first_y = -1;
  };
  // Stored sums keep 96 bits: |sum| <= spp 2^62 <= 2^82 (kMaxSpp samples of at most 2^62 each).
  struct Sum96 {
    uint32_t words[3];
  };
  struct ColorCell {  // 44 bytes
    Sum96 rgb[3];
    uint32_t count;
    bool has_first;
  };
  struct AovCell {  // 52 bytes
    Sum96 albedo[3];
    float depth;
    float normal[3];
  };
  static Sum96 pack(__int128 v);
  static __int128 unpack(const Sum96& s);
  FilmSettings settings_;
  FilmRegion region_;
  std::vector<ColorCell> color_;
  std::vector<AovCell> aovs_;  // empty unless the settings ask for an AOV
  std::unique_ptr<NonFiniteLog> log_ = std::make_unique<NonFiniteLog>();
};

}  // namespace glint
