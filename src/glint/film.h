// The film: linear, scene-referred RGB plus optional AOVs, and a count of the samples that were
// not finite (they are left out of their pixel and reported, never written silently).
#pragma once

#include "glint/math.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace glint {

enum class PixelFilter { Box, Tent, Gaussian };

struct FilmSettings {
  int width = 640;
  int height = 480;
  int spp = 1;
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

class Film {
 public:
  explicit Film(const FilmSettings& settings);

  const FilmSettings& settings() const { return settings_; }
  int width() const { return settings_.width; }
  int height() const { return settings_.height; }

  void set(int x, int y, const PixelValue& v) { pixels_[size_t(y) * width() + x] = v; }
  const PixelValue& at(int x, int y) const { return pixels_[size_t(y) * width() + x]; }

  void report_nonfinite(int x, int y, uint64_t count);
  uint64_t nonfinite_samples() const { return log_->samples.load(); }
  std::string nonfinite_summary() const;  // "" when there were none

 private:
  struct NonFiniteLog {
    std::atomic<uint64_t> samples{0}, pixels{0};
    std::mutex mutex;
    int first_x = -1, first_y = -1;
  };
  FilmSettings settings_;
  std::vector<PixelValue> pixels_;
  std::unique_ptr<NonFiniteLog> log_ = std::make_unique<NonFiniteLog>();
};

}  // namespace glint
