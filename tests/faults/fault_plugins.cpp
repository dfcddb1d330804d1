// Plugins that fail on purpose, for the fault tests: a shape whose factory throws, an integrator
// that throws while rendering, and a material whose every evaluation is NaN.
#include "glint/contract/plugin.h"
#include "glint/render/render.h"

#include <stdexcept>

namespace {

class ThrowingIntegrator final : public glint::SamplingIntegrator {
 public:
  glint::Color li(const glint::Scene&, const glint::Ray&, glint::Sampler&, glint::AovSample*) const override {
    throw std::runtime_error("the render failed on purpose");
  }
  std::string name() const override { return "throwing_integrator"; }
};

class NanMaterial final : public glint::Material {
 public:
  unsigned lobes() const override { return glint::kLobeDiffuse; }
  glint::Color eval(const glint::Hit&, const glint::Vec3&, const glint::Vec3&, unsigned) const override {
    return glint::Color(std::numeric_limits<double>::quiet_NaN());
  }
};

}  // namespace

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(Schema{"shape", "throwing_shape", "Throws from its factory.", {}},
                      [](const Params&) -> std::unique_ptr<Shape> {
                        throw std::runtime_error("the factory failed on purpose");
                      });
  registry.add<Integrator>(Schema{"integrator", "throwing_integrator", "Throws while rendering.", {}},
                           [](const Params&) { return std::make_unique<ThrowingIntegrator>(); });
  registry.add<Material>(Schema{"material", "nan_material", "Every evaluation is NaN.", {}},
                         [](const Params&) { return std::make_unique<NanMaterial>(); });
}
