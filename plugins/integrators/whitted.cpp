// Whitted ray tracing (Whitted 1980), traced as POV-Ray 3.7 does (povray-model.md section 8):
// local shading from every light with shadow rays that pass through transparent surfaces,
// plus recursion into each delta lobe, to a maximum depth and a contribution cut-off.
// Covers light paths E S* D L with delta lights.
#include "glint/plugin.h"
#include "glint/render.h"
#include "glint/scene.h"
#include "glint/whitted_shading.h"

namespace glint {
namespace {

class Whitted final : public SamplingIntegrator {
 public:
  explicit Whitted(const Params& p)
      : max_depth_(p.get_int("max_depth")), cutoff_(p.get_float("cutoff")), max_rays_(p.get_int("max_rays")) {}

  Color li(const Scene& scene, const Ray& ray, Sampler& sampler, AovSample* aov) const override {
    int budget = max_rays_;
    return trace(scene, ray, 0, 1.0, budget, sampler, aov);
  }
  std::string name() const override { return "whitted"; }
  // E S* D L with delta lights; area lights are taken at their centre. Lens samples come from the
  // render loop, so depth of field renders too when there are enough samples.
  unsigned transport() const override { return kTransportDeltaLights | kTransportLens; }

 private:
  // `budget` counts the rays this camera sample may still trace: a ray tree branches at every
  // dielectric, so with a zero cut-off and a deep limit it would grow as 2^depth.
  Color trace(const Scene& scene, const Ray& ray, int depth, double weight, int& budget, Sampler& sampler,
              AovSample* aov) const {
    if (depth >= max_depth_ || weight < cutoff_ || budget <= 0) return Color(0.0);
    --budget;
    Hit hit;
    if (!scene.intersect(ray, hit)) return scene.escaped(ray);  // the background or the environment
    record_aov(hit, ray, aov);
    const Material* m = hit.material;
    if (!m) return Color(0.0);

    Color L = m->ambient(hit) * scene.ambient_light;
    if (m->lobes() & (kLobeDiffuse | kLobeGlossy)) L += pov_direct_light(scene, hit, *m, ShadowRule::Filtered);
    SpecularContinuation next[2];
    const int count = specular_continuations(hit, ray, *m, next);
    for (int i = 0; i < count; ++i) {
      const double w = weight * next[i].importance;
      if (w >= cutoff_) L += next[i].weight * trace(scene, next[i].ray, depth + 1, w, budget, sampler, nullptr);
    }
    return L;
  }

  int max_depth_;
  double cutoff_;
  int max_rays_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Integrator>(
      Schema{"integrator", "whitted",
             "Whitted ray tracing as POV-Ray 3.7 does it: paths E S* D L with delta lights.",
             {
                 {"max_depth", ParamType::Int, 5, "Ray tree depth; deeper rays return black (POV-Ray max_trace_level)",
                  Range::closed(1, 256)},
                 {"cutoff", ParamType::Float, 1.0 / 255, "Rays weighing less return black (POV-Ray adc_bailout)",
                  Range::closed(0, 1)},
                 {"max_rays", ParamType::Int, 10000, "Most rays one camera sample's ray tree may trace",
                  Range::closed(1, 1 << 24)},
             }},
      [](const Params& p) { return std::make_unique<Whitted>(p); });
}
