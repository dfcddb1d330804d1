// Whitted ray tracing (Whitted 1980), traced as POV-Ray 3.7 does (povray-model.md section 8):
// local shading from every light with shadow rays that pass through transparent surfaces,
// plus recursion into each delta lobe, to a maximum depth and a contribution cut-off.
// Covers light paths E S* D L with delta lights.
#include "glint/differentials.h"
#include "glint/plugin.h"
#include "glint/render.h"
#include "glint/scene.h"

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
    const Material* m = hit.material;
    if (aov) {
      aov->depth = hit.t * glm::length(ray.direction);
      aov->normal = hit.ns;
      aov->albedo = m ? m->albedo(hit) : Color(0.0);
    }
    if (!m) return Color(0.0);

    Color L = m->ambient(hit) * scene.ambient_light;
    if (m->lobes() & (kLobeDiffuse | kLobeGlossy)) {
      const Vec3 n = hit.facing_normal();
      for (const auto& light : scene.lights()) {
        const LightSample ls = light->sample(hit.p, Vec2(0.5));
        // An environment (non-delta, at infinity) lights nothing directly, as POV-Ray's sky_sphere:
        // it reaches surfaces through reflection and refraction only.
        if (ls.infinite && !light->is_delta()) continue;
        if (glm::dot(n, ls.wi) < 1e-10) continue;
        // POV-Ray's shadowless lights cast no shadows and make no highlights.
        const bool shadows = light->casts_shadows();
        const Color f = m->eval(hit, hit.wo, ls.wi, shadows ? kLobeAll : unsigned(kLobeDiffuse));
        if (is_black(f)) continue;
        L += f * ls.irradiance * (shadows ? scene.transmittance(hit, ls) : Color(1.0));
      }
    }
    SpecularBranch branches[2];
    const int count = m->specular_branches(hit, hit.wo, branches);
    // Leaving an absorbing object, POV-Ray fades the light that goes on through the interior
    // boundary (refracted or totally reflected) by the inside path's length (section 4).
    const bool fade = !hit.front_face && m->has_interior_absorption();
    const Color inside = fade ? m->interior_transmittance(hit.t * glm::length(ray.direction)) : Color(1.0);
    for (int i = 0; i < count; ++i) {
      const SpecularBranch& b = branches[i];
      const double w = weight * max_component(b.weight);
      if (w < cutoff_) continue;
      const bool faded = fade && ((b.lobe & kLobeTransmission) || b.total_internal_reflection);
      // The branch carries the pixel footprint on (Igehy 1999), for filtered texture lookups.
      const Ray next = (b.lobe & kLobeTransmission) ? spawn_refracted(hit, ray, b.direction, b.eta)
                                                    : spawn_reflected(hit, ray, b.direction);
      L += (faded ? inside : Color(1.0)) * b.weight * trace(scene, next, depth + 1, w, budget, sampler, nullptr);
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
