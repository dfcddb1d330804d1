// A 3D checker in the shape's own frame, defined as POV-Ray's: the cell parity of
// floor(x + 1e-10) + floor(y + 1e-10) + floor(z + 1e-10), so a surface lying on an integer plane
// takes the cell above it. With aa, the parity is averaged over the box bounding the pixel's
// footprint in object space: the checker is the product of three per-axis signs, so its box
// average is the product of their closed-form averages (exact, not sampled).
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/filtered_pattern.h"

namespace glint {
namespace {

class Checker final : public Texture {
 public:
  explicit Checker(const Params& p)
      : even_(p.get_texture("color1")), odd_(p.get_texture("color2")), size_(p.get_float("size")),
        offset_(p.get_vec3("offset")), transform_(p.get_transform("transform")), aa_(p.get_bool("aa")) {}

  Color evaluate(const Hit& hit) const override {
    const Vec3 q = transform_.inverse_point(hit.p_object) / size_ + offset_ + 1e-10;
    if (!aa_) {
      const double k = std::floor(q.x) + std::floor(q.y) + std::floor(q.z);
      return std::fmod(std::abs(k), 2.0) < 0.5 ? even_->evaluate(hit) : odd_->evaluate(hit);
    }
    const Vec3 h = footprint_half_width(transform_.inverse_vector(object_dpdx(hit)),
                                        transform_.inverse_vector(object_dpdy(hit))) / size_;
    double sign = 1;
    for (int a = 0; a < 3; ++a) sign *= checker_sign_average(q[a] - h[a], q[a] + h[a]);
    return blend_by_coverage(0.5 * (1 + sign), *even_, *odd_, hit);
  }

 private:
  std::shared_ptr<const Texture> even_, odd_;
  double size_;
  Vec3 offset_;
  Transform transform_;  // the cells' frame in object space
  bool aa_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(
      Schema{"texture", "checker", "A 3D checker of cubes in object space (POV-Ray's checker).",
             {
                 {"color1", ParamType::Texture, Default::vec(0, 0, 1), "Colour of the even cells", Range::non_negative()},
                 {"color2", ParamType::Texture, Default::vec(0, 1, 0), "Colour of the odd cells", Range::non_negative()},
                 {"size", ParamType::Float, 1.0, "Edge length of a cell", Range::positive()},
                 {"offset", ParamType::Vec3, Default::vec(0, 0, 0),
                  "Added to the point, in cells, before they are counted (the POV-Ray import uses it to keep "
                  "POV-Ray's parity through the z mirror)"},
                 {"transform", ParamType::Transform, Json::array(),
                  "Moves, turns or stretches the cells in object space (steps in the order written)"},
                 {"aa", ParamType::Bool, false,
                  "Average over the pixel's footprint (box filter, exact); off matches POV-Ray's point samples"},
             }},
      [](const Params& p) { return std::make_unique<Checker>(p); });
}
