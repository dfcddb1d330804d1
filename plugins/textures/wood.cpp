// POV-Ray's wood in object space: rings around the z axis, v = |(x', y')| with
// x' = x + sin(2 pi frac((x + T.x) turbulence)), likewise y, T = DTurb(P) the vector turbulence,
// and no displacement without turbulence; through a triangle wave by default.
#include "glint/pattern_params.h"
#include "glint/plugin.h"

namespace glint {
namespace {

class Wood final : public Texture {
 public:
  explicit Wood(const Params& p)
      : scale_(p.get_float("scale")), colours_(get_color_pipeline(p)), octaves_(get_octaves(p)),
        turbulence_(p.get_float("turbulence")) {}

  Color evaluate(const Hit& hit) const override { return colours_(value(hit.p_object / scale_)); }

 private:
  double value(const Vec3& q) const {
    double x = q.x, y = q.y;
    if (turbulence_ > 0) {
      const Vec3 t = pov_vector_turbulence(q, octaves_);
      auto cycle = [](double u) { return std::sin(2 * kPi * (u - std::floor(u))); };
      x += cycle((q.x + t.x) * turbulence_);
      y += cycle((q.y + t.y) * turbulence_);
    }
    return std::sqrt(x * x + y * y);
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
      {"turbulence", ParamType::Float, 0.0, "How far turbulence displaces the rings (POV-Ray's turbulence)",
       Range::non_negative()},
  };
  own = with(std::move(own), color_pipeline_params("triangle", 1.0));
  own = with(std::move(own), octave_params());
  registry.add<Texture>(Schema{"texture", "wood", "POV-Ray's wood: rings around the z axis bent by turbulence.",
                               std::move(own)},
                        [](const Params& p) { return std::make_unique<Wood>(p); });
}
