// How a pattern's value becomes a colour, as POV-Ray does it: frequency and phase, a wave shape,
// then a colour map of [value, colour] stops.
#pragma once

#include "glint/math/math.h"

#include <string>
#include <vector>

namespace glint {

struct ColorStop {
  double value = 0;
  Color color{0.0};
};

// POV-Ray's color_map: below the first stop its colour, above the last the last colour, linear
// between the two stops around v; two stops at one value make a hard step.
class ColorMap {
 public:
  ColorMap() = default;
  explicit ColorMap(std::vector<ColorStop> stops) : stops_(std::move(stops)) {}
  Color operator()(double v) const;
  const std::vector<ColorStop>& stops() const { return stops_; }
  // Where v falls: the stops below and above it and the weight of the upper one (the same stop
  // twice, weight 0, outside the map). The map must not be empty.
  struct Blend {
    size_t lo = 0, hi = 0;
    double weight = 0;
  };
  Blend blend(double v) const;

 private:
  std::vector<ColorStop> stops_;
};

enum class Wave { Ramp, Triangle, Sine, Scallop, Cubic };
inline const std::vector<std::string> kWaveNames = {"ramp", "triangle", "sine", "scallop", "cubic"};
Wave wave_from_name(const std::string& name);

// POV-Ray's pattern pipeline after the value: v = fmod(v * frequency + phase, 1.00001) folded into
// [0, 1), then the wave.
double shape_wave(double v, Wave wave, double frequency, double phase);

}  // namespace glint
