#include "glint/kits/shading/whitted_shading.h"

#include "glint/contract/differentials.h"

namespace glint {

void record_aov(const Hit& hit, const Ray& ray, AovSample* aov) {
  if (!aov) return;
  aov->depth = hit.t * glm::length(ray.direction);
  aov->normal = hit.ns;
  aov->albedo = hit.material ? hit.material->albedo(hit) : Color(0.0);
}

Color pov_direct_light(const Scene& scene, const Hit& hit, const Material& m, ShadowRule rule) {
  Color L(0.0);
  const Vec3 n = hit.facing_normal();
  for (const auto& light : scene.lights()) {
    const LightSample ls = light->sample(hit.p, Vec2(0.5));
    if (ls.infinite && !light->is_delta()) continue;
    if (glm::dot(n, ls.wi) < 1e-10) continue;
    const bool shadows = light->casts_shadows();
    const Color f = m.eval(hit, hit.wo, ls.wi, shadows ? kLobeAll : unsigned(kLobeDiffuse));
    if (is_black(f)) continue;
    Color visible(1.0);
    if (shadows && rule == ShadowRule::Filtered) visible = scene.transmittance(hit, ls);
    else if (shadows && scene.occluded(ls.infinite ? hit.spawn(ls.wi) : hit.spawn_to(ls.position))) visible = Color(0.0);
    L += f * ls.irradiance * visible;
  }
  return L;
}

Color interior_fade(const Hit& hit, const Ray& incoming, const Material& m) {
  if (hit.front_face || !m.has_interior_absorption()) return Color(1.0);
  return m.interior_transmittance(hit.t * glm::length(incoming.direction));
}

int specular_continuations(const Hit& hit, const Ray& incoming, const Material& m, SpecularContinuation out[2]) {
  SpecularBranch branches[2];
  const int count = m.specular_branches(hit, hit.wo, branches);
  const Color inside = interior_fade(hit, incoming, m);
  for (int i = 0; i < count; ++i) {
    const SpecularBranch& b = branches[i];
    const bool through_inside = (b.lobe & kLobeTransmission) || b.total_internal_reflection;
    out[i].weight = through_inside ? inside * b.weight : b.weight;
    out[i].importance = max_component(b.weight);
    out[i].ray = (b.lobe & kLobeTransmission) ? spawn_refracted(hit, incoming, b.direction, b.eta)
                                              : spawn_reflected(hit, incoming, b.direction);
  }
  return count;
}

RayTreeLimits::RayTreeLimits(const Params& p)
    : max_depth(p.get_int("max_depth")), cutoff(p.get_float("cutoff")), max_rays(p.get_int("max_rays")) {}

std::vector<ParamSpec> ray_tree_params() {
  return {
      {"max_depth", ParamType::Int, 5, "Ray tree depth; deeper rays return black (POV-Ray max_trace_level)",
       Range::closed(1, 256)},
      {"cutoff", ParamType::Float, 1.0 / 255, "Rays weighing less return black (POV-Ray adc_bailout)", Range::closed(0, 1)},
      {"max_rays", ParamType::Int, 10000, "Most rays one camera sample's ray tree may trace", Range::closed(1, 1 << 24)},
  };
}

}  // namespace glint
