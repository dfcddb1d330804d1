#include "glint/kits/texturing/solid_pattern.h"

namespace glint {

SolidPattern::SolidPattern(const Params& p)
    : transform_(p.get_transform("transform")), scale_(p.get_float("scale")), colours_(get_color_pipeline(p)) {}

std::vector<ParamSpec> solid_pattern_params(std::vector<ParamSpec> own, const char* default_wave,
                                            double default_frequency, bool octaves) {
  std::vector<ParamSpec> params = {
      {"scale", ParamType::Float, 1.0, "Size of the pattern in object units", Range::positive()},
      {"transform", ParamType::Transform, Json::array(),
       "Then moves, turns or stretches the scaled pattern in object space (steps in the order written)"},
  };
  params = with(std::move(params), own);
  params = with(std::move(params), color_pipeline_params(default_wave, default_frequency));
  if (octaves) params = with(std::move(params), octave_params());
  return params;
}

}  // namespace glint
