// One texture seen over another, as POV-Ray layers pigments that let light through: the top's
// colour times its opacity, plus what lies under times the light the top lets through (its
// colour times filter, plus transmit).
#include "glint/contract/plugin.h"

namespace glint {
namespace {

class Layer final : public Texture {
 public:
  explicit Layer(const Params& p)
      : color_(p.get_texture("color")),
        opacity_(p.get_texture("opacity")),
        transmit_(p.get_texture("transmit")),
        under_(p.get_texture("under")) {}

  Color evaluate(const Hit& hit) const override {
    const Color through = transmit_->evaluate(hit);
    Color result = opacity_->evaluate(hit) * color_->evaluate(hit);
    if (through != Color(0.0)) result += through * under_->evaluate(hit);
    return result;
  }

 private:
  std::shared_ptr<const Texture> color_, opacity_, transmit_, under_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(
      Schema{"texture", "layer",
             "One texture over another: color times opacity, plus under times transmit (POV-Ray's layered pigments).",
             {
                 {"color", ParamType::Texture, Default::required(), "The top's colour"},
                 {"opacity", ParamType::Texture, 1.0, "How much of the top's colour shows (1 - filter - transmit)"},
                 {"transmit", ParamType::Texture, 0.0, "The light through the top: colour times filter, plus transmit"},
                 {"under", ParamType::Texture, 0.0, "What lies under the top"},
             }},
      [](const Params& p) { return std::make_unique<Layer>(p); });
}
