// An example texture plugin: a linear blend between two colours along an axis of the shape's
// own frame. It depends on glint's public headers only.
#include <glint/contract/plugin.h>

namespace {

class Blend final : public glint::Texture {
 public:
  explicit Blend(const glint::Params& p)
      : from_(p.get_color("from")), to_(p.get_color("to")), start_(p.get_vec3("start")), end_(p.get_vec3("end")) {
    if (glm::length(end_ - start_) == 0) p.fail("end", "must differ from start");
  }

  glint::Color evaluate(const glint::Hit& hit) const override {
    const glint::Vec3 axis = end_ - start_;
    const double s = std::clamp(glm::dot(hit.p_object - start_, axis) / glm::dot(axis, axis), 0.0, 1.0);
    return (1 - s) * from_ + s * to_;
  }

 private:
  glint::Color from_, to_;
  glint::Vec3 start_, end_;
};

}  // namespace

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(Schema{"texture", "blend", "A linear blend of two colours between two points.",
                               {
                                   {"from", ParamType::Color, 0.0, "Colour at start", Range::non_negative()},
                                   {"to", ParamType::Color, 1.0, "Colour at end", Range::non_negative()},
                                   {"start", ParamType::Vec3, Default::vec(-1, 0, 0), "Where the blend begins"},
                                   {"end", ParamType::Vec3, Default::vec(1, 0, 0), "Where the blend ends"},
                               }},
                        [](const Params& p) { return std::make_unique<Blend>(p); });
}
