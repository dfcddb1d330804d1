#include "glint/film.h"

namespace glint {
namespace {

// Inverse CDF of the tent on [-1, 1].
double sample_tent(double u) {
  return u < 0.5 ? std::sqrt(2 * u) - 1 : 1 - std::sqrt(2 - 2 * u);
}

}  // namespace

Vec2 sample_filter_offset(PixelFilter filter, const Vec2& u) {
  switch (filter) {
    case PixelFilter::Box: return u - Vec2(0.5);
    case PixelFilter::Tent: return Vec2(sample_tent(u.x), sample_tent(u.y));
    case PixelFilter::Gaussian: {
      // sigma 0.5 pixel, truncated at radius 1.5: the radius is drawn from the 2D Gaussian's
      // radial (Rayleigh) distribution restricted to [0, 1.5], the angle uniformly.
      const double sigma = 0.5, radius = 1.5;
      const double cut = 1 - std::exp(-radius * radius / (2 * sigma * sigma));
      const double r = sigma * std::sqrt(-2 * std::log(1 - u.x * cut));  // radial CDF, truncated
      const double phi = 2 * kPi * u.y;
      return Vec2(r * std::cos(phi), r * std::sin(phi));
    }
  }
  return Vec2(0.0);
}

Film::Film(const FilmSettings& settings)
    : settings_(settings), pixels_(size_t(settings.width) * size_t(settings.height)) {}

void Film::report_nonfinite(int x, int y, uint64_t count) {
  nonfinite_ += count;
  ++nonfinite_pixels_;
  std::lock_guard lock(first_mutex_);
  if (first_x_ < 0 || y < first_y_ || (y == first_y_ && x < first_x_)) {
    first_x_ = x;
    first_y_ = y;
  }
}

std::string Film::nonfinite_summary() const {
  if (nonfinite_ == 0) return "";
  std::lock_guard lock(first_mutex_);
  return std::to_string(nonfinite_.load()) + " NaN/Inf samples in " +
         std::to_string(nonfinite_pixels_.load()) + " pixels (first at x=" + std::to_string(first_x_) +
         ", y=" + std::to_string(first_y_) + "); they were left out of their pixels";
}

}  // namespace glint
