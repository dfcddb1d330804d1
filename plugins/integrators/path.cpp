// Unidirectional path tracing (Kajiya 1986) with next-event estimation: at every non-delta
// vertex each light is sampled once and the BSDF once, and the two are combined by multiple
// importance sampling with the power heuristic (Veach and Guibas 1995). Delta lobes are followed
// one branch at a time, chosen in proportion to its weight. Unbiased: Russian roulette after
// a few bounces, no clamping unless asked for.
//
// Shadow rays are blocked by every surface, glass included (POV-Ray's shadow filters are a
// Whitted-era stand-in): light through glass arrives by BSDF sampling, as caustics of area and
// environment lights. Caustics of delta lights through delta surfaces (L S+ D with a point
// light) have zero probability here, as in any unidirectional path tracer.
#include "glint/contract/plugin.h"
#include "glint/kits/shading/mis.h"
#include "glint/render/render.h"
#include "glint/render/scene.h"

namespace glint {
namespace {

constexpr unsigned kSampledLobes = kLobeDiffuse | kLobeGlossy;

class PathTracer final : public SamplingIntegrator {
 public:
  explicit PathTracer(const Params& p)
      : max_depth_(p.get_int("max_depth")), rr_depth_(p.get_int("rr_depth")), clamp_(p.get_float("clamp")) {}

  std::string name() const override { return "path"; }
  Color li(const Scene& scene, const Ray& camera_ray, Sampler& sampler, AovSample* aov) const override {
    Color L(0.0), beta(1.0);
    Ray ray = camera_ray;
    // How the ray was chosen, for the MIS weight of an emitter it meets: a camera ray or a delta
    // lobe (no light sampling could have found it), or a BSDF sample of this solid-angle density.
    bool delta_ray = true;
    double bsdf_pdf = 0;
    Vec3 from(0.0);
    for (int depth = 0;; ++depth) {
      Hit hit;
      const bool found = scene.intersect(ray, hit);
      const Vec3 dir = glm::normalize(ray.direction);
      double t_light = 0;
      Color le;
      const Light* light = nullptr;
      const bool met_light = scene.intersect_light(ray, found ? hit.t : ray.tmax, t_light, le, &light);
      // What the segment's fog adds, and what it leaves of the rest.
      if (!scene.fog.empty() && !(found && !met_light && Scene::fog_free(hit))) {
        const double t = met_light ? t_light : found ? hit.t : kInfinity;
        const FogBlend f = scene.fog.over(ray.origin, dir, t * glm::length(ray.direction));
        L += beta * f.add;
        beta *= f.multiply;
      }
      if (met_light) {
        L += beta * le * (delta_ray ? 1.0 : power_heuristic(bsdf_pdf, light->pdf(from, dir)));
        break;
      }
      if (!found) {
        L += beta * escaped(scene, ray, delta_ray ? 0.0 : bsdf_pdf, from);
        break;
      }
      L += beta * emission_seen(scene, hit, delta_ray ? 0.0 : bsdf_pdf, from);
      const Material* m = hit.material;
      if (depth == 0 && aov) {
        aov->depth = hit.t * glm::length(ray.direction);
        aov->normal = hit.ns;
        aov->albedo = m ? m->albedo(hit) : Color(0.0);
      }
      if (!m || depth >= max_depth_) break;
      // The segment that ends here ran inside the object: Beer-Lambert absorption.
      if (!hit.front_face && m->has_interior_absorption())
        beta *= m->interior_transmittance(hit.t * glm::length(ray.direction));

      // Which lobe the path goes on through: the sampled (non-delta) lobes or one delta branch,
      // in proportion to their weights.
      SpecularBranch branches[2];
      const int count = m->specular_branches(hit, hit.wo, branches);
      const bool sampled = m->lobes() & kSampledLobes;
      double total = sampled ? 1.0 : 0.0;
      for (int i = 0; i < count; ++i) total += max_component(branches[i].weight);
      if (!(total > 0)) break;
      const double p_sampled = sampled ? 1.0 / total : 0.0;

      if (sampled) L += beta * direct_light(scene, hit, *m, p_sampled, sampler);

      double u = sampler.get_1d() * total;
      const Vec2 u_bsdf = sampler.get_2d();
      int chosen = -1;  // -1: the sampled lobes
      if (!sampled || u >= 1.0) {
        if (sampled) u -= 1.0;
        chosen = count - 1;
        for (int i = 0; i < count; ++i) {
          const double w = max_component(branches[i].weight);
          if (u < w) {
            chosen = i;
            break;
          }
          u -= w;
        }
        while (chosen > 0 && max_component(branches[chosen].weight) <= 0) --chosen;  // rounding at the top
      }
      if (chosen < 0) {
        const auto s = m->sample(hit, hit.wo, u_bsdf);
        if (!s || !(s->pdf > 0) || is_black(s->weight)) break;
        beta *= s->weight / p_sampled;
        bsdf_pdf = p_sampled * s->pdf;
        delta_ray = false;
        ray = hit.spawn(s->wi);
      } else {
        const SpecularBranch& b = branches[chosen];
        const double p = max_component(b.weight) / total;
        if (!(p > 0)) break;
        beta *= b.weight / p;
        delta_ray = true;
        ray = hit.spawn(b.direction);
      }
      from = hit.p;
      if (!is_finite(beta) || is_black(beta)) break;
      if (depth + 1 >= rr_depth_) {
        const double q = survival_probability(beta);
        if (sampler.get_1d() >= q) break;
        beta /= q;
      }
    }
    if (clamp_ > 0 && max_component(L) > clamp_) L *= clamp_ / max_component(L);
    return L;
  }

 private:
  // Next-event estimation at a non-delta vertex: one sample of every light, weighted against the
  // BSDF strategy, which draws a direction with density p_sampled * pdf.
  static Color direct_light(const Scene& scene, const Hit& hit, const Material& m, double p_sampled,
                            Sampler& sampler) {
    Color L(0.0);
    for (const auto& light : scene.lights()) {
      const Vec2 u = sampler.get_2d();
      const LightSample ls = light->sample(hit.p, u);
      if (is_black(ls.irradiance) || !(ls.pdf > 0)) continue;
      // POV-Ray's shadowless lights cast no shadows and make no highlights.
      const bool shadows = light->casts_shadows();
      const Color f = m.eval(hit, hit.wo, ls.wi, shadows ? kLobeAll : unsigned(kLobeDiffuse));
      if (is_black(f)) continue;
      if (shadows && scene.occluded(ls.infinite ? hit.spawn(ls.wi) : hit.spawn_to(ls.position))) continue;
      const double w = light->is_delta() ? 1.0 : power_heuristic(ls.pdf, p_sampled * m.pdf(hit, hit.wo, ls.wi));
      L += f * ls.irradiance * w * scene.fog_on_light_sample(hit.p, ls);
    }
    return L;
  }

  int max_depth_, rr_depth_;
  double clamp_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Integrator>(
      Schema{"integrator", "path",
             "Unbiased path tracing with next-event estimation and MIS: every path the scene has, except caustics "
             "of delta lights through delta surfaces.",
             {
                 {"max_depth", ParamType::Int, 16, "Most scattering events on a path", Range::closed(1, 1024)},
                 {"rr_depth", ParamType::Int, 3, "Bounces before Russian roulette may end a path (unbiased)",
                  Range::closed(1, 1024)},
                 {"clamp", ParamType::Float, 0.0,
                  "Largest radiance one sample may carry, against fireflies; 0 is off (clamping is biased)",
                  Range::non_negative()},
             },
             Coverage{kTransportDeltaLights | kTransportAreaLights | kTransportGlossy | kTransportLens |
                  kTransportMotion | kTransportCaustics | kTransportInterreflection | kTransportEnvironment, 4}},
      [](const Params& p) { return std::make_unique<PathTracer>(p); });
}
