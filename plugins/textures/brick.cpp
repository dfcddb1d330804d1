// POV-Ray's brick pattern in object space: courses of height H separated by mortar layers of
// thickness m (at the bottom of each course), bricks W wide and D deep with mortar joints at the
// start of each; odd courses are shifted by half a brick in x, even ones by half a brick in z, and
// the point is first moved by m on every axis. (Measured against POV-Ray 3.7 renders, orthographic
// views of the xy and zy planes down to 1e-7 units: the shift has no further tolerance.) colour1
// is the mortar.
//
// With aa the pattern is averaged over the box bounding the pixel's footprint in object space, in
// closed form: given the course parity, the brick indicator is a product of per-axis terms, so
// the average is A_even Bx(0) Bz(1/2) + A_odd Bx(1/2) Bz(0), each term a periodic pulse average.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/filtered_pattern.h"

namespace glint {
namespace {

class Brick final : public Texture {
 public:
  explicit Brick(const Params& p)
      : mortar_colour_(p.get_texture("color1")), brick_colour_(p.get_texture("color2")),
        size_(p.get_vec3("brick_size")), mortar_(p.get_float("mortar")), aa_(p.get_bool("aa")) {
    if (min_component(size_) <= 0) p.fail("brick_size", "must be > 0 on every axis");
    for (int a = 0; a < 3; ++a)
      if (mortar_ >= size_[a]) p.fail("mortar", "must be thinner than the brick on every axis");
  }

  // The fraction of the box [q - h, q + h] (after the shift) that is brick.
  double brick_fraction(const Vec3& q, const Vec3& h) const {
    const double W = size_.x, H = size_.y, D = size_.z, m = mortar_;
    const double even = periodic_pulse_average(q.y - h.y, q.y + h.y, 2 * H, m, H);
    const double odd = periodic_pulse_average(q.y - h.y, q.y + h.y, 2 * H, H + m, 2 * H);
    auto solid = [&](double c, double hc, double period, double shift) {
      return 1 - periodic_pulse_average(c + shift - hc, c + shift + hc, period, 0, m);
    };
    double sum = 0;
    if (even > 0) sum += even * solid(q.x, h.x, W, 0) * solid(q.z, h.z, D, 0.5 * D);
    if (odd > 0) sum += odd * solid(q.x, h.x, W, 0.5 * W) * solid(q.z, h.z, D, 0);
    return sum;
  }

  Color evaluate(const Hit& hit) const override {
    const Vec3 q = hit.p_object + mortar_;
    const Vec3 h = aa_ ? footprint_half_width(object_dpdx(hit), object_dpdy(hit)) : Vec3(0.0);
    return blend_by_coverage(brick_fraction(q, h), *brick_colour_, *mortar_colour_, hit);
  }

 private:
  std::shared_ptr<const Texture> mortar_colour_, brick_colour_;
  Vec3 size_;
  double mortar_;
  bool aa_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(
      Schema{"texture", "brick", "POV-Ray's brick pattern in object space, box-filtered over the pixel footprint.",
             {
                 {"color1", ParamType::Texture, 1.0, "Colour of the mortar", Range::non_negative()},
                 {"color2", ParamType::Texture, Default::vec(1, 0, 0), "Colour of the bricks", Range::non_negative()},
                 {"brick_size", ParamType::Vec3, Default::vec(8, 3, 4.5), "Brick width, height and depth (x, y, z)"},
                 {"mortar", ParamType::Float, 0.5, "Thickness of the mortar", Range::positive()},
                 {"aa", ParamType::Bool, true, "Average over the pixel's footprint (box filter, exact)"},
             }},
      [](const Params& p) { return std::make_unique<Brick>(p); });
}
