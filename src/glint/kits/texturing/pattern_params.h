// Parameters that several pattern textures share, declared once: the uv transform of 2D patterns,
// POV-Ray's value-to-colour pipeline (frequency, phase, wave, colour map) and turbulence octaves.
#pragma once

#include "glint/contract/params.h"
#include "glint/contract/texture.h"
#include "glint/kits/texturing/filtered_pattern.h"
#include "glint/math/color_map.h"
#include "glint/math/noise.h"

#include <memory>
#include <vector>

namespace glint {

std::vector<ParamSpec> uv_transform_params();
UvTransform get_uv_transform(const Params& p);

// The value pipeline, with the wave and frequency a pattern uses when the scene names none
// (frequency 0 leaves the value unwrapped, for values that may pass 1).
std::vector<ParamSpec> color_pipeline_params(const char* default_wave, double default_frequency = 1.0);
struct ColorPipeline {
  ColorMap map;
  // The stops that are textures (POV-Ray's pigment_map), null where a stop is a colour; empty
  // when none is.
  std::vector<std::shared_ptr<const Texture>> textures;
  Wave wave = Wave::Ramp;
  double frequency = 1, phase = 0;
  Color operator()(double v, const Hit& hit) const {
    const double s = shape_wave(v, wave, frequency, phase);
    if (textures.empty()) return map(s);
    const ColorMap::Blend b = map.blend(s);
    const Color lo = stop_colour(b.lo, hit);
    return b.weight == 0 ? lo : lo + b.weight * (stop_colour(b.hi, hit) - lo);
  }

 private:
  Color stop_colour(size_t i, const Hit& hit) const {
    return textures[i] ? textures[i]->evaluate(hit) : map.stops()[i].color;
  }
};
ColorPipeline get_color_pipeline(const Params& p);

std::vector<ParamSpec> octave_params();
Octaves get_octaves(const Params& p);

// POV-Ray's turbulence warp, which moves the point before any pattern but marble and wood reads
// it: q + turbulence (axes * DTurb(q)), DTurb the vector turbulence over the octaves.
std::vector<ParamSpec> turbulence_warp_params(const char* what);
struct TurbulenceWarp {
  Vec3 amount{0.0};  // per axis
  Octaves octaves;
  Vec3 operator()(const Vec3& q) const {
    return amount == Vec3(0.0) ? q : q + amount * pov_vector_turbulence(q, octaves);
  }
};
TurbulenceWarp get_turbulence_warp(const Params& p);

}  // namespace glint
