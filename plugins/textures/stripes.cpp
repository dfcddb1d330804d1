// Stripes across u in the uv plane: colour1 where the fractional part of s is below width, colour2
// elsewhere, with s, t the uv transform of the hit's uv. With aa (the default) the stripe is
// averaged over the box bounding the pixel's uv footprint, in closed form.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/pattern_params.h"

namespace glint {
namespace {

class Stripes final : public Texture {
 public:
  explicit Stripes(const Params& p)
      : first_(p.get_texture("color1")), second_(p.get_texture("color2")), width_(p.get_float("width")),
        aa_(p.get_bool("aa")), transform_(get_uv_transform(p)) {}

  Color evaluate(const Hit& hit) const override {
    const StFootprint f = st_footprint(hit, transform_);
    const double h = aa_ ? f.half_width.x : 0.0;
    return blend_by_coverage(periodic_pulse_average(f.st.x - h, f.st.x + h, 1.0, 0.0, width_), *first_, *second_, hit);
  }

 private:
  std::shared_ptr<const Texture> first_, second_;
  double width_;
  bool aa_;
  UvTransform transform_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(
      Schema{"texture", "stripes", "Stripes across u in uv space, box-filtered over the pixel footprint.",
             with({
                      {"color1", ParamType::Texture, 1.0, "Colour of the stripes", Range::non_negative()},
                      {"color2", ParamType::Texture, 0.0, "Colour between them", Range::non_negative()},
                      {"width", ParamType::Float, 0.5, "Fraction of each period the stripe covers", Range::closed(0, 1)},
                      {"aa", ParamType::Bool, true, "Average over the pixel's footprint (box filter, exact)"},
                  },
                  uv_transform_params())},
      [](const Params& p) { return std::make_unique<Stripes>(p); });
}
