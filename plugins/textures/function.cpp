// A texture whose value is an expression of the point (docs/expressions.md): x, y, z in object
// space over the scale and transform, through the colour pipeline as any pattern's value. Its
// inputs are textures the expression reads at points of its choosing, input(i, c, x, y, z)
// (POV-Ray's function { pigment { ... } } called at a point).
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/expression_param.h"
#include "glint/kits/texturing/solid_pattern.h"

namespace glint {
namespace {

class Function final : public Texture {
 public:
  explicit Function(const Params& p)
      : inputs_(get_expression_inputs(p)), expression_(get_expression(p, int(inputs_.size()))),
        transform_(p.get_transform("transform")), scale_(p.get_float("scale")), warp_(get_turbulence_warp(p)),
        colours_(get_color_pipeline(p)) {}

  Color evaluate(const Hit& hit) const override {
    const Vec3 q = warp_(transform_.inverse_point(hit.p_object) / scale_);
    const double point[3] = {q.x, q.y, q.z};
    const TextureInputs inputs(inputs_, hit);
    return colours_(expression_.evaluate(point, &inputs), hit);
  }

 private:
  std::vector<std::shared_ptr<const Texture>> inputs_;
  Expression expression_;
  Transform transform_;
  double scale_;
  TurbulenceWarp warp_;
  ColorPipeline colours_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  std::vector<ParamSpec> own = {
      {"expression", ParamType::String, Default::required(),
       "The value as an expression of x, y and z (docs/expressions.md), e.g. \"sin(x) * y\""},
      {"inputs", ParamType::Textures, Default::none(),
       "Textures the expression reads with input(i, channel, x, y, z): channel 0, 1, 2 of input i at that point",
       Range::non_negative()},
  };
  for (const ParamSpec& s : turbulence_warp_params("How far turbulence moves the point first (POV-Ray's turbulence)"))
    own.push_back(s);
  registry.add<Texture>(Schema{"texture", "function", "A value given by an expression of the point (POV-Ray's function pattern).",
                               solid_pattern_params(own, "ramp", 1.0, true)},
                        [](const Params& p) { return std::make_unique<Function>(p); });
}
