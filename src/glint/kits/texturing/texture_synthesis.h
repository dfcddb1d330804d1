// Texture optimisation (Kwatra, Essa, Bobick and Kwatra, "Texture Optimization for Example-based
// Synthesis", SIGGRAPH 2005): an output texture x is grown from an example by minimising
//   E(x, {z_p}) = sum_p rho(|x_p - z_p|^2)
// over the output's neighbourhoods x_p (w x w, on a grid spaced w/4 apart) and example
// neighbourhoods z_p, alternating an exact nearest-neighbour search of every z_p (E-step) with a
// least-squares blend of the matched neighbourhoods into x (M-step). rho(t) = t^(r/2) with r = 0.8
// is Kwatra's robust norm; the M-step minimises it by iteratively reweighted least squares, each
// neighbourhood weighted by |x_p - z_p|^(r-2). Multi-resolution (Gaussian pyramid of the example,
// coarse to fine) and several neighbourhood sizes per level, largest first.
//
// Both steps never increase E (the E-step picks the minimum; rho is concave in t, so the weighted
// average minimises a majoriser of E), so the energy logged per iteration is non-increasing within
// one (level, size) stage up to float rounding. Deterministic in the seed at any thread count.
#pragma once

#include "glint/render/rgb_image.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace glint {

struct SynthesisOptions {
  int width = 256, height = 256;
  uint64_t seed = 0;
  bool tileable = false;                    // neighbourhoods wrap around the output's edges
  int levels = 3;                           // Gaussian pyramid levels
  int iterations = 4;                       // E/M alternations per neighbourhood size and level
  int blend_iterations = 2;                 // reweightings (IRLS) per M-step
  std::vector<int> patch_sizes{32, 16, 8};  // at the finest level, halved per coarser level
  double robust_exponent = 0.8;             // r in |x_p - z_p|^r
};

// One E/M iteration: energy after its E-step (matched) and after its M-step (blended).
struct SynthesisStep {
  int level = 0, levels = 0, patch_size = 0, iteration = 0;
  double matched_energy = 0, energy = 0;
};

struct SynthesisResult {
  RgbImage image;
  std::vector<SynthesisStep> steps;
};

// Called after every iteration with the fraction of the estimated work done.
using SynthesisProgress = std::function<void(const SynthesisStep&, double fraction)>;

// Throws std::invalid_argument for an empty example, a non-positive size, or more levels than the
// example (at least 8 px at the coarsest) or the output (at least 4 px) allows.
SynthesisResult synthesize_texture(const RgbImage& example, const SynthesisOptions& options,
                                   const SynthesisProgress& progress = {});

// The size x size neighbourhood with top-left corner (x, y), row by row (3 floats a pixel); with
// wrap it continues across the image's edges, else it must lie inside.
void copy_patch(const RgbImage& image, int x, int y, int size, bool wrap, float* out);

struct PatchMatch {
  int x = 0, y = 0;  // top-left corner in the example
  double ssd = 0;    // sum of squared differences over the size * size * 3 values
};

// The example neighbourhood nearest to `patch` by SSD: an exact search over every neighbourhood
// lying inside the example ((W - size + 1)(H - size + 1) of them, 3 size^2 operations each, a
// candidate dropped as soon as its partial sum exceeds the best so far). The first in scan order
// wins ties.
PatchMatch find_nearest_patch(const RgbImage& example, const float* patch, int size);

}  // namespace glint
