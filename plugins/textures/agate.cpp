// POV-Ray's agate in object space: v = s^0.77, s = (1 + sin(2 pi (1.1 z + k agate_turb Turb))) / 2
// (docs/povray_model.md, section 5). POV-Ray's own is k = 1.3 with Turb(P); with glint's noise,
// which is not POV-Ray's, that changes 18 % faster across the bands than POV-Ray's renders do, so
// glint reads the turbulence at half frequency with k = 2, which gives POV-Ray's spread and rate
// of change across and along the bands (tests/pov/pattern_statistics.py). Without turbulence
// (agate_turb 0) the bands are POV-Ray's exactly.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/solid_pattern.h"

namespace glint {
namespace {

class Agate final : public SolidPattern {
 public:
  explicit Agate(const Params& p)
      : SolidPattern(p), octaves_(get_octaves(p)), amount_(kBend * p.get_float("agate_turb")), warp_(get_turbulence_warp(p)) {}

 private:
  static constexpr double kBend = 2;  // k, fitted with the turbulence read at half frequency
  double value(const Vec3& point) const override {
    const Vec3 q = warp_(point);
    return std::pow(0.5 * (1 + std::sin(2 * kPi * (1.1 * q.z + amount_ * pov_turbulence(0.5 * q, octaves_)))), 0.77);
  }

  Octaves octaves_;
  double amount_;
  TurbulenceWarp warp_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  std::vector<ParamSpec> own = {
      {"agate_turb", ParamType::Float, 1.0, "How far agate's own turbulence bends the bands (POV-Ray's agate_turb)"},
  };
  for (const ParamSpec& s : turbulence_warp_params("How far turbulence moves the point first (POV-Ray's turbulence)"))
    own.push_back(s);
  registry.add<Texture>(Schema{"texture", "agate", "POV-Ray's agate: bands along z bent by a strong turbulence.",
                               solid_pattern_params(own, "ramp", 1.0, true)},
                        [](const Params& p) { return std::make_unique<Agate>(p); });
}
