// A test integrator: every camera ray that hits something returns the colour `value`. It declares
// delta lights and a lens, at a cost below every built-in integrator's.
#include <glint/contract/plugin.h>
#include <glint/render/render.h>
#include <glint/render/scene.h>

namespace {

class FlatIntegrator final : public glint::SamplingIntegrator {
 public:
  explicit FlatIntegrator(const glint::Params& p) : value_(p.get_float("value")) {}
  std::string name() const override { return "flat"; }
  glint::Color li(const glint::Scene& scene, const glint::Ray& ray, glint::Sampler&, glint::AovSample*) const override {
    glint::Hit hit;
    return scene.intersect(ray, hit) ? glint::Color(value_) : glint::Color(0.0);
  }

 private:
  double value_;
};

}  // namespace

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Integrator>(
      Schema{"integrator", "flat", "Every hit is one grey value (a test of auto's choice).",
             {{"value", ParamType::Float, 0.25, "The grey every hit returns", Range::non_negative()}},
             Coverage{kTransportDeltaLights | kTransportLens, 0.5}},
      [](const Params& p) { return std::make_unique<FlatIntegrator>(p); });
}
