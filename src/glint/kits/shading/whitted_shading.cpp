#include "glint/kits/shading/whitted_shading.h"

#include "glint/contract/differentials.h"
#include "glint/kits/shading/shadow_grid.h"
#include "glint/math/sampling.h"

namespace glint {

void record_aov(const Hit& hit, const Ray& ray, AovSample* aov) {
  if (!aov) return;
  aov->depth = hit.t * glm::length(ray.direction);
  aov->normal = hit.ns;
  aov->albedo = hit.material ? hit.material->albedo(hit) : Color(0.0);
}

namespace {

// What one shadow ray from the hit towards `to` lets through.
Color shadow_ray(const Scene& scene, const Hit& hit, const LightSample& ls, const Vec3& to, ShadowRule rule) {
  LightSample towards = ls;
  towards.position = to;
  if (rule == ShadowRule::Filtered) return scene.transmittance(hit, towards);
  return scene.occluded(ls.infinite ? hit.spawn(ls.wi) : hit.spawn_to(to)) ? Color(0.0) : Color(1.0);
}

// The light sample of the grid's point (i, j), for area_illumination.
LightSample grid_point_sample(const Light& light, const ShadowGrid& g, const Vec3& p, int i, int j) {
  const Vec2 u(g.size1 > 1 ? double(i) / (g.size1 - 1) : 0.5, g.size2 > 1 ? double(j) / (g.size2 - 1) : 0.5);
  return light.sample(p, u);
}

}  // namespace

Color light_shadow(const Scene& scene, const Hit& hit, const Light& light, const LightSample& ls, ShadowRule rule) {
  if (!light.casts_shadows()) return Color(1.0);
  const ShadowGrid* grid = light.shadow_grid();
  if (!grid) return shadow_ray(scene, hit, ls, ls.position, rule);
  const Vec3 center = light.position();
  const uint64_t seed = hash_combine(hash_point(hit.p), hash_point(center));
  return shadow_grid_transmittance(*grid, center, hit.p, seed,
                                   [&](const Vec3& to) { return shadow_ray(scene, hit, ls, to, rule); });
}

Color pov_direct_light(const Scene& scene, const Hit& hit, const Material& m, ShadowRule rule) {
  Color L(0.0);
  const Vec3 n = hit.facing_normal();
  for (const auto& light : scene.lights()) {
    const LightSample ls = light->sample(hit.p, Vec2(0.5));
    if (ls.infinite && !light->is_delta()) continue;
    if (glm::dot(n, ls.wi) < 1e-10) continue;
    const unsigned lobes = light->casts_shadows() ? kLobeAll : unsigned(kLobeDiffuse);
    const ShadowGrid* grid = light->shadow_grid();
    Color lit(0.0);
    if (grid && grid->illumination) {
      for (int j = 0; j < grid->size2; ++j)
        for (int i = 0; i < grid->size1; ++i) {
          const LightSample s = grid_point_sample(*light, *grid, hit.p, i, j);
          if (glm::dot(n, s.wi) >= 1e-10) lit += m.eval(hit, hit.wo, s.wi, lobes) * s.irradiance;
        }
      lit /= double(grid->size1) * grid->size2;
    } else {
      lit = m.eval(hit, hit.wo, ls.wi, lobes) * ls.irradiance;
    }
    if (is_black(lit)) continue;
    L += lit * light_shadow(scene, hit, *light, ls, rule);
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
