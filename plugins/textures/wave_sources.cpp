// POV-Ray's ripples and waves in object space: rings about up to ten wave sources c_i, each of
// waves with a frequency k_i of its own,
//   ripples: v = 1/2 + mean_i 1/2 sin(2 pi (f |q - c_i| + phase)),
//   waves:   v = 1/2 + mean_i (0.2 / k_i) sin(2 pi (f k_i |q - c_i| + phase)),
// f and phase are ring_frequency and ring_phase; a POV-Ray pigment sets frequency and phase to the
// same values, since POV-Ray applies them twice, and a POV-Ray normal only these. The sources and
// frequencies are the values POV-Ray's renders give, the points all at distance 1 from the origin
// (docs/povray_model.md section 5, "ripples and waves").
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/solid_pattern.h"

#include <array>

namespace glint {
namespace {

// Measured from POV-Ray renders with number_of_waves 1 to 10, each fitted in turn (residual at the
// half-float output's rounding).
constexpr std::array<std::array<double, 3>, 10> kSources = {{{-0.60438, 0.49204, -0.62660},
                                                             {-0.55257, -0.24608, -0.79631},
                                                             {-0.44455, 0.62333, 0.64330},
                                                             {0.49658, 0.66895, 0.55310},
                                                             {-0.06437, -0.80595, -0.58847},
                                                             {0.24618, -0.91456, -0.32090},
                                                             {-0.66609, -0.59187, -0.45387},
                                                             {-0.52050, -0.38605, -0.76166},
                                                             {0.13796, -0.70464, -0.69601},
                                                             {0.56489, 0.72204, -0.39941}}};
// waves' frequency for each source, fitted with its source.
constexpr std::array<double, 10> kWaveFrequencies = {0.91912, 0.96004, 0.43317, 0.70931, 0.68918, 0.99145, 0.78297, 0.40066, 0.22967, 0.16852};

enum class Kind { Ripples, Waves };

class WaveSources final : public SolidPattern {
 public:
  WaveSources(const Params& p, Kind kind)
      : SolidPattern(p),
        kind_(kind),
        sources_(p.get_int("waves")),
        frequency_(p.get_float("ring_frequency")),
        phase_(p.get_float("ring_phase")),
        warp_(get_turbulence_warp(p)) {}

 private:
  double value(const Vec3& point) const override {
    const Vec3 q = warp_(point);
    double sum = 0;
    for (int i = 0; i < sources_; ++i) {
      const auto& c = kSources[size_t(i)];
      const double d = glm::length(q - Vec3(c[0], c[1], c[2]));
      if (kind_ == Kind::Ripples) {
        sum += 0.5 * std::sin(2 * kPi * (frequency_ * d + phase_));
      } else {
        const double k = kWaveFrequencies[size_t(i)];
        sum += 0.2 / k * std::sin(2 * kPi * (frequency_ * k * d + phase_));
      }
    }
    return 0.5 + sum / sources_;
  }

  Kind kind_;
  int sources_;
  double frequency_, phase_;
  TurbulenceWarp warp_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  std::vector<ParamSpec> own = {{"waves", ParamType::Int, 10,
                                 "How many wave sources (POV-Ray's number_of_waves, which stops at its ten)",
                                 Range::closed(1, 10)},
                                {"ring_frequency", ParamType::Float, 1.0, "Rings per unit (waves: times each source's own)"},
                                {"ring_phase", ParamType::Float, 0.0, "Moves the rings outwards, in cycles"}};
  for (const ParamSpec& s : turbulence_warp_params("How far turbulence moves the point first (POV-Ray's turbulence)"))
    own.push_back(s);
  registry.add<Texture>(Schema{"texture", "ripples", "POV-Ray's ripples: rings about ten wave sources.",
                               solid_pattern_params(own, "ramp", 1.0, true)},
                        [](const Params& p) { return std::make_unique<WaveSources>(p, Kind::Ripples); });
  registry.add<Texture>(Schema{"texture", "waves",
                               "POV-Ray's waves: broader rings about the same sources, each of its own frequency.",
                               solid_pattern_params(own, "ramp", 1.0, true)},
                        [](const Params& p) { return std::make_unique<WaveSources>(p, Kind::Waves); });
}
