// The parts of Whitted (POV-Ray 3.7) shading that the whitted, distributed and light_tracer
// integrators share: the first hit's AOVs, direct light from delta lights under POV-Ray's rules,
// and the delta-lobe continuations with POV-Ray's absorption fade and ray differentials.
#pragma once

#include "glint/contract/material.h"
#include "glint/render/render.h"
#include "glint/render/scene.h"

namespace glint {

// Fills the AOVs of a camera ray's first hit (no-op without aov).
void record_aov(const Hit& hit, const Ray& ray, AovSample* aov);

// How a shadow ray treats transparent surfaces: POV-Ray's filter rule (Scene::transmittance), or
// opaque (a light tracer brings the light through glass as photons instead).
enum class ShadowRule { Filtered, Opaque };

// What the shadow rays of light sample ls let through to the hit, by the rule; a POV-Ray area
// light's shadow averaged over its grid (kits/shading/shadow_grid.h). 1 for shadowless lights.
Color light_shadow(const Scene& scene, const Hit& hit, const Light& light, const LightSample& ls, ShadowRule rule);

// Light from each light at one point (an area light at its centre), POV-Ray style: shadowless
// lights light the diffuse lobe only and cast no shadow, and an environment lights nothing
// directly (as POV-Ray's sky_sphere: it reaches surfaces through reflection and refraction only).
// A POV-Ray area light with area_illumination shades from each point of its grid, under the
// one shadow factor of the grid.
Color pov_direct_light(const Scene& scene, const Hit& hit, const Material& m, ShadowRule rule);

// One delta lobe to follow: the spawned ray (carrying the pixel footprint, Igehy 1999) and what
// it brings back is multiplied by, including the fade of light leaving an absorbing object
// through its interior boundary (refracted or totally reflected) by the inside path's length.
struct SpecularContinuation {
  Ray ray;
  Color weight{0.0};
  double importance = 0;  // the lobe's own weight, before the fade: what POV-Ray's adc_bailout tests
};

// The material's delta lobes at `hit` (of `incoming`); returns how many were written (at most 2).
int specular_continuations(const Hit& hit, const Ray& incoming, const Material& m, SpecularContinuation out[2]);

// The fade of light leaving an absorbing object through its inside (1 elsewhere).
Color interior_fade(const Hit& hit, const Ray& incoming, const Material& m);

// Where a ray tree stops: POV-Ray's max_trace_level and adc_bailout, and a budget of rays per
// camera sample (a tree branches at every dielectric, so with a zero cut-off and a deep limit it
// would grow as 2^depth). ray_tree_params() declares the three for the integrators' schemas.
struct RayTreeLimits {
  int max_depth;
  double cutoff;
  int max_rays;

  explicit RayTreeLimits(const Params& p);
  // Whether a ray at this depth and weight is traced; if so it spends one ray of the budget.
  bool admit(int depth, double weight, int& budget) const {
    if (depth >= max_depth || weight < cutoff || budget <= 0) return false;
    --budget;
    return true;
  }
};
std::vector<ParamSpec> ray_tree_params();

// Adds to L what the material's delta lobes bring back: each continuation whose weight passes the
// cut-off, times trace(ray, weight) for its ray.
template <class Trace>
void add_specular_continuations(Color& L, const Hit& hit, const Ray& incoming, const Material& m, double weight,
                                const RayTreeLimits& limits, Trace&& trace) {
  SpecularContinuation next[2];
  const int count = specular_continuations(hit, incoming, m, next);
  for (int i = 0; i < count; ++i) {
    const double w = weight * next[i].importance;
    if (w >= limits.cutoff) L += next[i].weight * trace(next[i].ray, w);
  }
}

}  // namespace glint
