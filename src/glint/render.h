// The parallel tile loop most integrators share: each pixel's samples come from a Sampler seeded
// by (seed, pixel, sample), so the image is the same at any thread count.
#pragma once

#include "glint/film.h"
#include "glint/integrator.h"
#include "glint/ray.h"
#include "glint/sampling.h"

namespace glint {

class Scene;

// What the first hit of a camera ray contributes to the AOVs.
struct AovSample {
  double depth = kInfinity;
  Vec3 normal{0.0};
  Color albedo{0.0};
};

class SamplingIntegrator : public Integrator {
 public:
  void render(const Scene& scene, Film& film, const RenderOptions& options) const override;
  // Radiance arriving along a camera ray.
  virtual Color li(const Scene& scene, const Ray& ray, Sampler& sampler, AovSample* aov) const = 0;
};

inline constexpr int kTileSize = 16;

}  // namespace glint
