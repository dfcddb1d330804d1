// A directional (distant) light: parallel rays, no falloff; POV-Ray's `parallel` light.
#include "glint/plugin.h"

namespace glint {
namespace {

class DirectionalLight final : public Light {
 public:
  explicit DirectionalLight(const Params& p)
      : to_light_(-glm::normalize(p.get_vec3("direction"))), color_(p.get_color("color")) {
    if (glm::length(p.get_vec3("direction")) == 0) p.fail("direction", "has zero length");
  }

  LightSample sample(const Vec3& p, const Vec2&) const override {
    LightSample s;
    s.wi = to_light_;
    s.position = p + to_light_;
    s.infinite = true;
    s.irradiance = kPi * color_;
    return s;
  }
  bool is_delta() const override { return true; }
  Vec3 position() const override { return -to_light_; }

 private:
  Vec3 to_light_;
  Color color_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Light>(
      Schema{"light", "directional", "A distant light shining along a direction.",
             {
                 {"direction", ParamType::Vec3, Default::required(), "Direction the light travels"},
                 {"color", ParamType::Color, 1.0, "Colour: the radiance of a facing white diffuse surface",
                  Range::non_negative()},
             }},
      [](const Params& p) { return std::make_unique<DirectionalLight>(p); });
}
