// LDR-FLIP (Andersson et al. 2020, docs/flip.md): how different two images look when shown one
// after the other, per pixel in [0, 1], for a viewer at a given number of pixels per degree.
#pragma once

#include "glint/render/rgb_image.h"

#include <vector>

namespace glint {

struct FlipResult {
  std::vector<float> error;  // width * height, top row first
  double mean = 0;
};

// 67 pixels per degree: a 0.7 m wide 3840-pixel display seen from 0.7 m, FLIP's default.
constexpr double kFlipDefaultPixelsPerDegree = 67.0;

// Both images are linear light (Rec.709), of the same size; values are clipped to [0, 1] first (what an
// sRGB display shows).
FlipResult ldr_flip(const RgbImage& reference, const RgbImage& test,
                    double pixels_per_degree = kFlipDefaultPixelsPerDegree);

}  // namespace glint
