// Distributed ray tracing (Cook, Porter and Carpenter 1984): Whitted's ray tree, traced as
// POV-Ray does (ambient term, shadow rays through filtering surfaces, every delta branch), with
// the integrals Whitted takes at one point sampled instead: the pixel area, the lens and the
// shutter (by the render loop), each light's area and each glossy lobe, one stratified sample of
// each per camera sample. Light sampling and lobe sampling are combined by MIS (power heuristic)
// where both can find the light. Diffuse surfaces are lit directly only: diffuse interreflection
// is the path tracer's. With delta lights and no glossy lobes every ray is Whitted's, so the
// image converges to the Whitted image.
#include "glint/contract/plugin.h"
#include "glint/kits/shading/mis.h"
#include "glint/kits/shading/whitted_shading.h"
#include "glint/render/render.h"
#include "glint/render/scene.h"

namespace glint {
namespace {

class Distributed final : public SamplingIntegrator {
 public:
  explicit Distributed(const Params& p) : limits_(p) {}

  std::string name() const override { return "distributed"; }
  Color li(const Scene& scene, const Ray& ray, Sampler& sampler, AovSample* aov) const override {
    int budget = limits_.max_rays;
    return trace(scene, ray, Arrival{}, 0, 1.0, budget, sampler, aov);
  }

 private:
  // How a ray was chosen: by a delta lobe or the camera (pdf 0: emitters it meets count fully),
  // or by sampling a glossy lobe at `from` with this solid-angle density.
  struct Arrival {
    double pdf = 0;
    Vec3 from{0.0};
    double weight(const Light& light, const Vec3& dir) const {
      return pdf > 0 ? power_heuristic(pdf, light.pdf(from, dir)) : 1.0;
    }
  };

  // Materials whose non-delta lobes are all glossy reflect or refract the scene along sampled
  // rays; a diffuse lobe (POV-Ray's phong finish, whose highlights answer lights only) does not.
  static bool traces_lobes(const Material& m) {
    return (m.lobes() & kLobeGlossy) && !(m.lobes() & kLobeDiffuse);
  }

  Color trace(const Scene& scene, const Ray& ray, const Arrival& arrival, int depth, double weight, int& budget,
              Sampler& sampler, AovSample* aov) const {
    if (!limits_.admit(depth, weight, budget)) return Color(0.0);
    Hit hit;
    const bool found = scene.intersect(ray, hit);
    const Vec3 dir = glm::normalize(ray.direction);
    double t_light = 0;
    Color le;
    const Light* light = nullptr;
    if (scene.intersect_light(ray, found ? hit.t : ray.tmax, t_light, le, &light))
      return scene.through_fog(ray, t_light, le * arrival.weight(*light, dir));
    if (!found) return scene.through_fog(ray, kInfinity, escaped(scene, ray, arrival.pdf, arrival.from));
    record_aov(hit, ray, aov);
    const Material* m = hit.material;
    if (!m) return scene.through_fog(ray, hit, Color(0.0));

    Color L = m->ambient(hit) * scene.ambient_light + emission_seen(scene, hit, arrival.pdf, arrival.from);
    const bool lobes_traced = traces_lobes(*m);
    if (m->lobes() & (kLobeDiffuse | kLobeGlossy)) L += direct_light(scene, hit, *m, lobes_traced, sampler);

    if (lobes_traced) {
      const Vec2 u = sampler.get_2d();
      if (const auto s = m->sample(hit, hit.wo, u); s && s->pdf > 0 && !is_black(s->weight)) {
        const double w = weight * max_component(s->weight);
        // Leaving an absorbing object from inside, faded by the inside path as the delta lobes are.
        const Color through = interior_fade(hit, ray, *m);
        L += through * s->weight *
             trace(scene, hit.spawn(s->wi), Arrival{s->pdf, hit.p}, depth + 1, w, budget, sampler, nullptr);
      }
    }
    add_specular_continuations(L, hit, ray, *m, weight, limits_, [&](const Ray& next, double w) {
      return trace(scene, next, Arrival{}, depth + 1, w, budget, sampler, nullptr);
    });
    return scene.through_fog(ray, hit, L);
  }

  // One sample of every light (delta lights at their one point), through POV-Ray's shadow rule.
  static Color direct_light(const Scene& scene, const Hit& hit, const Material& m, bool lobes_traced,
                            Sampler& sampler) {
    Color L(0.0);
    const Vec3 n = hit.facing_normal();
    const bool transmits = m.lobes() & kLobeTransmission;
    for (const auto& light : scene.lights()) {
      const bool delta = light->is_delta();
      const LightSample ls = light->sample(hit.p, delta ? Vec2(0.5) : sampler.get_2d());
      if (!transmits && glm::dot(n, ls.wi) < 1e-10) continue;
      if (is_black(ls.irradiance) || !(ls.pdf > 0)) continue;
      // POV-Ray's shadowless lights cast no shadows and make no highlights.
      const bool shadows = light->casts_shadows();
      const Color f = m.eval(hit, hit.wo, ls.wi, shadows ? kLobeAll : unsigned(kLobeDiffuse));
      if (is_black(f)) continue;
      const double w = (!delta && lobes_traced) ? power_heuristic(ls.pdf, m.pdf(hit, hit.wo, ls.wi)) : 1.0;
      // Delta lights are POV-Ray's, whose shadow rays see no fog; a sampled light's light is
      // dimmed as a lobe ray meeting it would be.
      const Color fogged = delta ? Color(1.0) : scene.fog_on_light_sample(hit.p, ls);
      L += f * ls.irradiance * w * fogged * light_shadow(scene, hit, *light, ls, ShadowRule::Filtered);
    }
    return L;
  }

  RayTreeLimits limits_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Integrator>(
      Schema{"integrator", "distributed",
             "Distributed ray tracing (Cook 1984): pixel, lens, shutter, light area and glossy lobes sampled, "
             "POV-Ray's shading; no diffuse interreflection.",
             ray_tree_params(),
             Coverage{kTransportDeltaLights | kTransportAreaLights | kTransportGlossy | kTransportLens |
                  kTransportMotion, 2}},
      [](const Params& p) { return std::make_unique<Distributed>(p); });
}
