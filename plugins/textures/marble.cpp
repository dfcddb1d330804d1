// POV-Ray's marble in object space: v = x + turbulence Turb(P), through a triangle wave by default.
#include "glint/pattern_params.h"
#include "glint/plugin.h"

namespace glint {
namespace {

class Marble final : public Texture {
 public:
  explicit Marble(const Params& p)
      : scale_(p.get_float("scale")), colours_(get_color_pipeline(p)), octaves_(get_octaves(p)), turbulence_(p.get_float("turbulence")) {}

  Color evaluate(const Hit& hit) const override { return colours_(value(hit.p_object / scale_)); }

 private:
  double value(const Vec3& q) const {
    return q.x + (turbulence_ > 0 ? turbulence_ * pov_turbulence(q, octaves_) : 0.0);
  }

  double scale_;
  ColorPipeline colours_;
  Octaves octaves_;
  double turbulence_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  std::vector<ParamSpec> own = {
      {"scale", ParamType::Float, 1.0, "Size of the pattern in object units", Range::positive()},
      {"turbulence", ParamType::Float, 0.0, "How far turbulence displaces the pattern (POV-Ray's turbulence)", Range::non_negative()},
  };
  own = with(std::move(own), color_pipeline_params("triangle", 1.0));
  own = with(std::move(own), octave_params());
  registry.add<Texture>(Schema{"texture", "marble", "POV-Ray's marble: bands along x bent by turbulence.", std::move(own)},
                        [](const Params& p) { return std::make_unique<Marble>(p); });
}
