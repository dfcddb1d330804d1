#include "glint/math/color_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace glint {

Color ColorMap::operator()(double v) const {
  if (stops_.empty()) return Color(v);
  if (v <= stops_.front().value) return stops_.front().color;
  if (v >= stops_.back().value) return stops_.back().color;
  // The first stop above v; the stops are sorted, so the one before it is at or below v.
  const auto hi = std::upper_bound(stops_.begin(), stops_.end(), v,
                                   [](double x, const ColorStop& s) { return x < s.value; });
  const auto lo = hi - 1;
  const double span = hi->value - lo->value;
  if (!(span > 0)) return hi->color;
  const double f = (v - lo->value) / span;
  return lo->color + f * (hi->color - lo->color);
}

Wave wave_from_name(const std::string& name) {
  for (size_t i = 0; i < kWaveNames.size(); ++i)
    if (kWaveNames[i] == name) return Wave(i);
  throw std::invalid_argument("unknown wave \"" + name + "\"");
}

double shape_wave(double v, Wave wave, double frequency, double phase) {
  if (frequency != 0) {
    v = std::fmod(v * frequency + phase, 1.00001);
    if (v < 0) v -= std::floor(v);
  }
  switch (wave) {
    case Wave::Ramp: return v;
    case Wave::Triangle: {
      const double f = v - std::floor(v);
      return f < 0.5 ? 2 * f : 2 * (1 - f);
    }
    case Wave::Sine: return 0.5 * (1 + std::sin(2 * kPi * v));
    case Wave::Scallop: return std::abs(std::sin(kPi * v));
    case Wave::Cubic: return v * v * (3 - 2 * v);
  }
  return v;
}

}  // namespace glint
