// Multiple importance sampling (Veach and Guibas 1995) and the other estimator maths the
// distributed and path integrators share.
#pragma once

#include "glint/contract/material.h"
#include "glint/math/math.h"
#include "glint/render/scene.h"

#include <algorithm>
#include <cmath>

namespace glint {

// The power heuristic with beta = 2 (Veach's thesis, eq. 9.13) for a sample drawn from the
// strategy with solid-angle density pa, when the other strategy would have drawn it with pb.
// A delta strategy (pa infinite) takes all the weight; a strategy that cannot make the sample
// (pb = 0) too.
inline double power_heuristic(double pa, double pb) {
  if (!(pb > 0)) return 1.0;
  if (!(pa > 0)) return 0.0;
  if (std::isinf(pa)) return std::isinf(pb) ? 0.5 : 1.0;
  if (std::isinf(pb)) return 0.0;
  const double r = pb / pa;  // ratio form: no overflow when both densities are huge
  return 1.0 / (1.0 + r * r);
}

// Russian roulette (Arvo and Kirk 1990): the probability with which a path of throughput beta
// goes on. Dividing the survivors' throughput by it keeps the estimate unbiased; the cap keeps
// every path able to stop (a throughput above 1 is possible with POV-Ray's phong finish).
inline double survival_probability(const Color& beta) { return std::clamp(max_component(beta), 0.05, 0.95); }

// What a ray leaving the scene brings (Scene::escaped: the environment lights, or the uniform
// background where there are none), with each environment light weighted against sampling it
// directly, for a ray drawn from a BSDF with solid-angle density bsdf_pdf at `from` (0: a camera
// ray or a delta lobe, which light sampling cannot find: full weight). The background is not a
// light and is found by rays only.
inline Color escaped(const Scene& scene, const Ray& ray, double bsdf_pdf, const Vec3& from) {
  Color L = scene.escaped(ray);
  if (!(bsdf_pdf > 0)) return L;
  const Vec3 dir = glm::normalize(ray.direction);
  for (const auto& light : scene.lights()) {
    if (light->is_delta()) continue;
    const Color e = light->escaped(ray);
    if (!is_black(e)) L -= (1 - power_heuristic(bsdf_pdf, light->pdf(from, dir))) * e;
  }
  return glm::max(L, Color(0.0));
}

// The radiance an emitting surface sends back along the ray that met it at `hit`, weighted against
// sampling that surface as a light (SurfaceEmitter) for a ray drawn with solid-angle density
// bsdf_pdf at `from`; 0 for a camera ray or a delta lobe (full weight), and full weight for an
// emitting shape no light samples.
inline Color emission_seen(const Scene& scene, const Hit& hit, double bsdf_pdf, const Vec3& from) {
  if (!hit.material || !hit.material->emits()) return Color(0.0);
  const Color le = hit.material->emitted(hit);
  if (!(bsdf_pdf > 0)) return le;
  const Light* light = scene.emitter_of(hit.shape);
  return light ? le * power_heuristic(bsdf_pdf, light->pdf_at(from, hit)) : le;
}

}  // namespace glint
