// Grid lines in the uv plane: colour1 on lines of the given width centred on every integer s and
// t (after the uv transform), colour2 in the cells. The line coverage is 1 - (1 - Ls)(1 - Lt), a
// product of per-axis terms, so with aa (the default) its box average over the pixel's uv
// footprint is exact.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/pattern_params.h"

namespace glint {
namespace {

class Grid final : public Texture {
 public:
  explicit Grid(const Params& p)
      : line_(p.get_texture("color1")), cell_(p.get_texture("color2")), width_(p.get_float("line_width")),
        aa_(p.get_bool("aa")), transform_(get_uv_transform(p)) {}

  Color evaluate(const Hit& hit) const override {
    const StFootprint f = st_footprint(hit, transform_);
    const Vec2 h = aa_ ? f.half_width : Vec2(0.0);
    // A line around each integer is [k - w/2, k + w/2): shift by w/2 to make it a pulse at 0.
    auto line = [&](double x, double hx) {
      return periodic_pulse_average(x + 0.5 * width_ - hx, x + 0.5 * width_ + hx, 1.0, 0.0, width_);
    };
    return blend_by_coverage(1 - (1 - line(f.st.x, h.x)) * (1 - line(f.st.y, h.y)), *line_, *cell_, hit);
  }

 private:
  std::shared_ptr<const Texture> line_, cell_;
  double width_;
  bool aa_;
  UvTransform transform_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(
      Schema{"texture", "grid", "Grid lines in uv space, box-filtered over the pixel footprint.",
             with({
                      {"color1", ParamType::Texture, 0.0, "Colour of the lines", Range::non_negative()},
                      {"color2", ParamType::Texture, 1.0, "Colour of the cells", Range::non_negative()},
                      {"line_width", ParamType::Float, 0.1, "Line width as a fraction of a cell", Range::closed(0, 1)},
                      {"aa", ParamType::Bool, true, "Average over the pixel's footprint (box filter, exact)"},
                  },
                  uv_transform_params())},
      [](const Params& p) { return std::make_unique<Grid>(p); });
}
