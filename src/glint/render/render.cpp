#include "glint/render/render.h"

#include "glint/contract/camera.h"
#include "glint/render/accel.h"
#include "glint/render/scene.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>

namespace glint {

void SamplingIntegrator::render(const Scene& scene, Film& film, const RenderOptions& options) const {
  const FilmRegion& region = film.region();
  const int w = film.width(), h = film.height();
  const int tiles_x = (region.width() + kTileSize - 1) / kTileSize;
  const int tiles_total = tile_count(region);
  // The filter offset depends on the scene's sample count, not on the range this film renders.
  const FilmSettings& fs = film.settings();
  const int spp = std::max(1, fs.spp);
  const Camera& camera = scene.camera();
  const bool want_albedo = fs.aov_albedo;
  const bool want_aovs = fs.aov_depth || fs.aov_normal || fs.aov_albedo;
  const bool lens = camera.has_lens();
  // Shutter times only for scenes with motion, so that still scenes draw the same samples.
  bool motion = false;
  for (const auto& shape : scene.shapes()) motion = motion || shape->has_motion();
  std::vector<uint8_t> own_tiles;
  std::vector<uint8_t>& tiles = options.tiles ? *options.tiles : own_tiles;
  if (tiles.empty()) tiles.assign(size_t(tiles_total), 0);
  if (tiles.size() != size_t(tiles_total))
    throw std::runtime_error("the interrupted render has " + std::to_string(tiles.size()) + " tiles, this one " +
                             std::to_string(tiles_total));
  std::atomic<int> done{int(std::count(tiles.begin(), tiles.end(), uint8_t(1)))};

  tbb::parallel_for(tbb::blocked_range<int>(0, tiles_total, 1), [&](const tbb::blocked_range<int>& range) {
    enable_fast_float_mode();
    for (int tile = range.begin(); tile != range.end(); ++tile) {
      if (tiles[size_t(tile)]) continue;
      if (options.cancel && options.cancel->load()) return;
      const int x0 = region.x0 + (tile % tiles_x) * kTileSize, y0 = region.y0 + (tile / tiles_x) * kTileSize;
      for (int y = y0; y < std::min(y0 + kTileSize, region.y1); ++y)
        for (int x = x0; x < std::min(x0 + kTileSize, region.x1); ++x) {
          PixelSum pixel = film.sum(x, y);  // accumulated on the stack, stored once
          uint64_t bad = 0;
          for (int s = region.sample_begin; s < region.sample_end; ++s) {
            Sampler sampler(fs.seed, x, y, uint32_t(s), uint32_t(spp));
            // One sample per pixel looks through the pixel centre (as POV-Ray does without
            // anti-aliasing); more are spread over the filter.
            const Vec2 offset = spp == 1 ? Vec2(0.0) : sample_filter_offset(fs.filter, sampler.get_2d());
            CameraSample cs;
            cs.film = Vec2((x + 0.5 + offset.x) / w, (y + 0.5 + offset.y) / h);
            cs.lens = lens ? sampler.get_2d() : Vec2(0.5);
            // One stratified dimension over the shutter [0, 1] (the first of a 2D pair).
            if (motion) cs.time = sampler.get_2d().x;
            AovSample aov;
            Color L(0.0);
            if (camera.sees(cs.film)) {
              Ray ray = camera.generate_ray(cs);
              ray.kind = RayKind::Camera;
              L = li(scene, ray, sampler, want_aovs ? &aov : nullptr);
            }
            if (s == 0) {
              pixel.has_first = true;
              pixel.depth = float(aov.depth);
              for (int c = 0; c < 3; ++c) pixel.normal[c] = float(aov.normal[c]);
            }
            if (!is_finite(L)) {
              ++bad;
              continue;
            }
            pixel.add(L);
            if (want_albedo) pixel.add_albedo(aov.albedo);
          }
          film.set_sum(x, y, pixel);
          if (bad) film.report_nonfinite(x, y, bad);
        }
      tiles[size_t(tile)] = 1;  // each tile's byte is written by the one thread that renders it
      const int finished = ++done;
      if (options.progress) options.progress(double(finished) / tiles_total);
    }
  });
}

void render_into(const Scene& scene, Film& film, const RenderOptions& options) {
  try {
    scene.integrator().render(scene, film, options);
  } catch (const std::exception& e) {
    throw std::runtime_error("integrator \"" + scene.integrator().name() + "\" failed while rendering: " + e.what());
  }
}

Film render_image(const Scene& scene, const FilmSettings& settings, const FilmRegion& region,
                  const RenderOptions& options) {
  Film film(settings, region);
  render_into(scene, film, options);
  return film;
}

Film render_image(const Scene& scene, const RenderOptions& options) {
  return render_image(scene, scene.film, Film::whole(scene.film), options);
}

}  // namespace glint
