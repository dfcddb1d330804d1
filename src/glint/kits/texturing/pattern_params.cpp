#include "glint/kits/texturing/pattern_params.h"

namespace glint {

std::vector<ParamSpec> uv_transform_params() {
  return {
      {"uv_scale", ParamType::Floats, Json::array({1.0, 1.0}), "Pattern repeats per unit of [u, v]"},
      {"uv_offset", ParamType::Floats, Json::array({0.0, 0.0}), "Added to the pattern's [s, t] after scale and rotation"},
      {"uv_rotate", ParamType::Float, 0.0, "Turns the pattern in uv, degrees counter-clockwise"},
  };
}

UvTransform get_uv_transform(const Params& p) {
  const auto scale = p.get_floats("uv_scale"), offset = p.get_floats("uv_offset");
  if (scale.size() != 2) p.fail("uv_scale", "must be two numbers [su, sv]");
  if (offset.size() != 2) p.fail("uv_offset", "must be two numbers [ou, ov]");
  if (scale[0] == 0 || scale[1] == 0) p.fail("uv_scale", "must not be 0 (the pattern would not vary)");
  UvTransform t;
  t.scale = {scale[0], scale[1]};
  t.offset = {offset[0], offset[1]};
  t.rotate_degrees = p.get_float("uv_rotate");
  return t;
}

std::vector<ParamSpec> color_pipeline_params(const char* default_wave, double default_frequency) {
  return {
      {"color_map", ParamType::ColorMap, Json::array({Json::array({0.0, 0.0}), Json::array({1.0, 1.0})}),
       "[value, colour] stops in increasing order (POV-Ray's color_map); a stop's colour may be a texture "
       "(POV-Ray's pigment_map); black to white by default"},
      {"wave", ParamType::String, default_wave, "How the value is shaped before the map (POV-Ray's wave types)",
       Range{}, kWaveNames},
      {"frequency", ParamType::Float, default_frequency, "Repeats of the colour map per unit of the value (0: no wrapping)"},
      {"phase", ParamType::Float, 0.0, "Shifts the value before wrapping"},
  };
}

ColorPipeline get_color_pipeline(const Params& p) {
  ColorPipeline c;
  c.map = p.get_color_map("color_map");
  c.textures = p.get_color_map_textures("color_map");
  c.wave = wave_from_name(p.get_string("wave"));
  c.frequency = p.get_float("frequency");
  c.phase = p.get_float("phase");
  return c;
}

std::vector<ParamSpec> octave_params() {
  return {
      {"octaves", ParamType::Int, 6, "Noise octaves summed", Range::closed(1, 10)},
      {"omega", ParamType::Float, 0.5, "Amplitude ratio of successive octaves", Range::non_negative()},
      {"lambda", ParamType::Float, 2.0, "Frequency ratio of successive octaves", Range::non_negative()},
  };
}

Octaves get_octaves(const Params& p) { return {p.get_int("octaves"), p.get_float("omega"), p.get_float("lambda")}; }

std::vector<ParamSpec> turbulence_warp_params(const char* what) {
  return {
      {"turbulence", ParamType::Float, 0.0, what, Range::non_negative()},
      {"turbulence_axes", ParamType::Vec3, Default::vec(1, 1, 1),
       "Multiplies turbulence per axis (POV-Ray's turbulence <x, y, z>)"},
  };
}

TurbulenceWarp get_turbulence_warp(const Params& p) {
  return {p.get_float("turbulence") * p.get_vec3("turbulence_axes"), get_octaves(p)};
}

}  // namespace glint
