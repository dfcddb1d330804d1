#include "glint/render/film.h"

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

void PixelSum::merge(const PixelSum& other) {
  for (int c = 0; c < 3; ++c) {
    rgb[c] += other.rgb[c];
    albedo[c] += other.albedo[c];
  }
  count += other.count;
  if (other.has_first) {
    has_first = true;
    depth = other.depth;
    std::copy(other.normal, other.normal + 3, normal);
  }
}

PixelValue PixelSum::value() const {
  PixelValue v;
  if (count > 0)
    for (int c = 0; c < 3; ++c) {
      v.rgb[c] = double(rgb[c]) / kScale / count;
      v.albedo[c] = double(albedo[c]) / kScale / count;
    }
  if (has_first) {
    v.depth = depth;
    v.normal = Vec3(normal[0], normal[1], normal[2]);
  }
  return v;
}

FilmRegion Film::whole(const FilmSettings& s) { return {0, 0, s.width, s.height, 0, s.spp}; }

Film::Film(const FilmSettings& settings) : Film(settings, whole(settings)) {}

Film::Film(const FilmSettings& settings, const FilmRegion& region)
    : settings_(settings), region_(region), color_(size_t(region.width()) * size_t(region.height())) {
  if (settings.aov_depth || settings.aov_normal || settings.aov_albedo) aovs_.resize(color_.size());
}

Film::Sum96 Film::pack(__int128 v) {
  const auto u = static_cast<unsigned __int128>(v);
  return {{uint32_t(u), uint32_t(u >> 32), uint32_t(u >> 64)}};
}

__int128 Film::unpack(const Sum96& s) {
  const auto u = static_cast<unsigned __int128>(s.words[0]) | static_cast<unsigned __int128>(s.words[1]) << 32 |
                 static_cast<unsigned __int128>(s.words[2]) << 64;
  return static_cast<__int128>(u << 32) >> 32;  // sign-extended from bit 95
}

PixelSum Film::sum(int x, int y) const {
  const size_t i = index(x, y);
  const ColorCell& c = color_[i];
  PixelSum s{};
  for (int k = 0; k < 3; ++k) s.rgb[k] = unpack(c.rgb[k]);
  s.count = c.count;
  s.has_first = c.has_first;
  if (!aovs_.empty()) {
    const AovCell& a = aovs_[i];
    for (int k = 0; k < 3; ++k) s.albedo[k] = unpack(a.albedo[k]);
    s.depth = a.depth;
    std::copy(a.normal, a.normal + 3, s.normal);
  }
  return s;
}

void Film::set_sum(int x, int y, const PixelSum& s) {
  const size_t i = index(x, y);
  ColorCell& c = color_[i];
  for (int k = 0; k < 3; ++k) c.rgb[k] = pack(s.rgb[k]);
  c.count = s.count;
  c.has_first = s.has_first;
  if (!aovs_.empty()) {
    AovCell& a = aovs_[i];
    for (int k = 0; k < 3; ++k) a.albedo[k] = pack(s.albedo[k]);
    a.depth = s.depth;
    std::copy(s.normal, s.normal + 3, a.normal);
  }
}

void Film::set(int x, int y, const PixelValue& v) {
  PixelSum s{};
  s.add(v.rgb);
  s.add_albedo(v.albedo);
  s.has_first = true;
  s.depth = float(v.depth);
  for (int c = 0; c < 3; ++c) s.normal[c] = float(v.normal[c]);
  set_sum(x, y, s);
}

void Film::report_nonfinite(int x, int y, uint64_t count) {
  log_->samples += count;
  ++log_->pixels;
  std::lock_guard lock(log_->mutex);
  if (log_->first_x < 0 || y < log_->first_y || (y == log_->first_y && x < log_->first_x)) {
    log_->first_x = x;
    log_->first_y = y;
  }
}

std::string Film::nonfinite_summary() const {
  if (log_->samples == 0) return "";
  std::lock_guard lock(log_->mutex);
  return std::to_string(log_->samples.load()) + " NaN/Inf samples in " + std::to_string(log_->pixels.load()) +
         " pixels (first at x=" + std::to_string(log_->first_x) + ", y=" + std::to_string(log_->first_y) +
         "); they were left out of their pixels";
}

}  // namespace glint
