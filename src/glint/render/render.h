// The parallel tile loop most integrators share: each pixel's samples come from a Sampler seeded
// by (seed, pixel, sample), so the image is the same at any thread count.
#pragma once

#include "glint/contract/integrator.h"
#include "glint/contract/ray.h"
#include "glint/math/sampling.h"
#include "glint/render/film.h"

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
// The kTileSize squares a SamplingIntegrator renders a region in, numbered row by row.
inline int tile_count(const FilmRegion& r) {
  return ((r.width() + kTileSize - 1) / kTileSize) * ((r.height() + kTileSize - 1) / kTileSize);
}

// Renders the part `region` of an image of `film` (size, samples, seed) with the scene's
// integrator: the one render step the command line and the tests share. Errors from the
// integrator come back naming it.
Film render_image(const Scene& scene, const FilmSettings& film, const FilmRegion& region,
                  const RenderOptions& options = {});
// Renders into a film that may hold tiles already (options.tiles): an interrupted render going on.
void render_into(const Scene& scene, Film& film, const RenderOptions& options);
// The whole image the scene's own film settings describe.
Film render_image(const Scene& scene, const RenderOptions& options = {});

}  // namespace glint
