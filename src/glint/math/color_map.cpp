#include "glint/math/color_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace glint {

ColorMap::Blend ColorMap::blend(double v) const {
  const size_t last = stops_.size() - 1;
  if (v <= stops_.front().value) return {0, 0, 0};
  if (v >= stops_.back().value) return {last, last, 0};
  // The first stop above v; the stops are sorted, so the one before it is at or below v.
  const auto hi = size_t(std::upper_bound(stops_.begin(), stops_.end(), v,
                                          [](double x, const ColorStop& s) { return x < s.value; }) -
                         stops_.begin());
  const double span = stops_[hi].value - stops_[hi - 1].value;
  if (!(span > 0)) return {hi, hi, 0};
  return {hi - 1, hi, (v - stops_[hi - 1].value) / span};
}

Color ColorMap::operator()(double v) const {
  if (stops_.empty()) return Color(v);
  const Blend b = blend(v);
  return stops_[b.lo].color + b.weight * (stops_[b.hi].color - stops_[b.lo].color);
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
