// Helpers for the stochastic integrator tests: renders, pixel statistics and convergence fits.
#pragma once

#include "test_util.h"

#include "glint/render/render.h"

#include <tbb/global_control.h>

#include <cmath>
#include <vector>

namespace glint::test {

// The scene's image with `spp` samples a pixel at `seed`.
inline Film render_film(const Scene& scene, int spp = 1, uint64_t seed = 0) {
  FilmSettings settings = scene.film;
  settings.spp = spp;
  settings.seed = seed;
  return render_image(scene, settings, Film::whole(settings));
}

// The red channel of every pixel, row by row.
inline std::vector<double> red_channel(const Film& f) {
  std::vector<double> v;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) v.push_back(f.at(x, y).rgb.x);
  return v;
}

struct MeanAndError {
  double mean = 0, standard_error = 0;
};

// Mean of independent values and its standard error.
inline MeanAndError mean_and_error(const std::vector<double>& v) {
  double s = 0, s2 = 0;
  for (double x : v) s += x, s2 += x * x;
  const double n = double(v.size()), mean = s / n;
  const double var = std::max(0.0, (s2 - n * mean * mean) / (n - 1));
  return {mean, std::sqrt(var / n)};
}

inline double rmse(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / double(a.size()));
}

// Least-squares slope of log(rmse) against log(spp), averaged over seeds, against a reference.
inline double convergence_slope(const Scene& scene, const std::vector<int>& spps, int seeds,
                                const std::vector<double>& reference, std::vector<double>* errors = nullptr) {
  std::vector<double> lx, ly;
  for (int spp : spps) {
    double e2 = 0;
    for (int s = 0; s < seeds; ++s) e2 += std::pow(rmse(red_channel(render_film(scene, spp, 100 + s)), reference), 2);
    const double e = std::sqrt(e2 / seeds);
    if (errors) errors->push_back(e);
    lx.push_back(std::log(double(spp)));
    ly.push_back(std::log(e));
  }
  const double n = double(lx.size());
  double mx = 0, my = 0;
  for (size_t i = 0; i < lx.size(); ++i) mx += lx[i] / n, my += ly[i] / n;
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < lx.size(); ++i) sxy += (lx[i] - mx) * (ly[i] - my), sxx += (lx[i] - mx) * (lx[i] - mx);
  return sxy / sxx;
}

// A small soft-shadow scene: a diffuse floor, a sphere over it and a square area light above.
inline std::string soft_shadow_scene(const std::string& integrator) {
  return R"({"film": {"width": 12, "height": 12, "filter": "box"},
    "camera": {"type": "pinhole", "position": [0, 4, 0.001], "look_at": [0, 0, 0], "fov": 40},
    "integrator": )" + integrator + R"(,
    "ambient_light": 0,
    "materials": {"white": {"type": "phong", "color": 0.7, "diffuse": 1, "ambient": 0}},
    "shapes": [{"type": "plane", "normal": [0, 1, 0], "material": "white"},
               {"type": "sphere", "center": [0.2, 0.6, 0], "radius": 0.4, "material": "white"}],
    "lights": [{"type": "rect", "center": [0, 2, 0], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1], "color": 3}]})";
}

}  // namespace glint::test
