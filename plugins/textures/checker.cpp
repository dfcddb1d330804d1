// A 3D checker in the shape's own frame, defined as POV-Ray's: the cell parity of
// floor(x + 1e-10) + floor(y + 1e-10) + floor(z + 1e-10), so a surface lying on an integer plane
// takes the cell above it.
#include "glint/plugin.h"

namespace glint {
namespace {

class Checker final : public Texture {
 public:
  explicit Checker(const Params& p)
      : even_(p.get_texture("color1")), odd_(p.get_texture("color2")), size_(p.get_float("size")) {}

  Color evaluate(const Hit& hit) const override {
    const Vec3 q = hit.p_object / size_;
    const double k = std::floor(q.x + 1e-10) + std::floor(q.y + 1e-10) + std::floor(q.z + 1e-10);
    return std::fmod(std::abs(k), 2.0) < 0.5 ? even_->evaluate(hit) : odd_->evaluate(hit);
  }

 private:
  std::shared_ptr<const Texture> even_, odd_;
  double size_;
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
             }},
      [](const Params& p) { return std::make_unique<Checker>(p); });
}
