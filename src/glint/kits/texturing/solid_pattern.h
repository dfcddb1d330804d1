// Solid patterns in object space (POV-Ray's noise, granite, marble, wood, fbm, turbulence): a
// value at T^-1 P / scale, T the pattern's own transform, through the colour pipeline. The patterns differ only in value() and in
// the parameters they add; this class and solid_pattern_params() hold what they share.
#pragma once

#include "glint/contract/texture.h"
#include "glint/kits/texturing/pattern_params.h"
#include "glint/math/transform.h"

#include <vector>

namespace glint {

class SolidPattern : public Texture {
 public:
  explicit SolidPattern(const Params& p);
  Color evaluate(const Hit& hit) const override {
    return colours_(value(transform_.inverse_point(hit.p_object) / scale_), hit);
  }

 protected:
  // The pattern's value at q (object space over scale), before the colour pipeline.
  virtual double value(const Vec3& q) const = 0;

 private:
  Transform transform_;
  double scale_;
  ColorPipeline colours_;
};

// scale and transform, then the pattern's own parameters, then the colour pipeline (with the wave and frequency
// the pattern takes by default), then the turbulence octaves where the pattern uses them.
std::vector<ParamSpec> solid_pattern_params(std::vector<ParamSpec> own, const char* default_wave,
                                            double default_frequency, bool octaves);

}  // namespace glint
