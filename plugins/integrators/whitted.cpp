// Whitted ray tracing (Whitted 1980), traced as POV-Ray 3.7 does (docs/povray_model.md section 8):
// local shading from every light with shadow rays that pass through transparent surfaces,
// plus recursion into each delta lobe, to a maximum depth and a contribution cut-off.
// Covers light paths E S* D L with delta lights.
#include "glint/contract/plugin.h"
#include "glint/kits/shading/whitted_shading.h"
#include "glint/render/render.h"
#include "glint/render/scene.h"

namespace glint {
namespace {

class Whitted final : public SamplingIntegrator {
 public:
  explicit Whitted(const Params& p) : limits_(p) {}

  Color li(const Scene& scene, const Ray& ray, Sampler& sampler, AovSample* aov) const override {
    int budget = limits_.max_rays;
    return trace(scene, ray, 0, 1.0, budget, sampler, aov);
  }
  std::string name() const override { return "whitted"; }
  // E S* D L with delta lights; area lights are taken at their centre. Lens samples come from the
  // render loop, so depth of field renders too when there are enough samples.
 private:
  // `budget` counts the rays this camera sample may still trace (RayTreeLimits).
  Color trace(const Scene& scene, const Ray& ray, int depth, double weight, int& budget, Sampler& sampler,
              AovSample* aov) const {
    if (!limits_.admit(depth, weight, budget)) return Color(0.0);
    Hit hit;
    if (!scene.intersect(ray, hit)) return scene.through_fog(ray, kInfinity, scene.escaped(ray));
    record_aov(hit, ray, aov);
    const Material* m = hit.material;
    if (!m) return scene.through_fog(ray, hit, Color(0.0));

    Color L = m->ambient(hit) * scene.ambient_light + m->emitted(hit);
    if (m->lobes() & (kLobeDiffuse | kLobeGlossy)) L += pov_direct_light(scene, hit, *m, ShadowRule::Filtered);
    add_specular_continuations(L, hit, ray, *m, weight, limits_, [&](const Ray& next, double w) {
      return trace(scene, next, depth + 1, w, budget, sampler, nullptr);
    });
    return scene.through_fog(ray, hit, L);
  }

  RayTreeLimits limits_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Integrator>(
      Schema{"integrator", "whitted",
             "Whitted ray tracing as POV-Ray 3.7 does it: paths E S* D L with delta lights.",
             ray_tree_params(), Coverage{kTransportDeltaLights | kTransportLens, 1}},
      [](const Params& p) { return std::make_unique<Whitted>(p); });
}
