// Three floats a pixel: what texture synthesis and image metrics work on.
#pragma once

#include <cstddef>
#include <vector>

namespace glint {

struct Image;

struct RgbImage {
  int width = 0, height = 0;
  std::vector<float> rgb;  // 3 floats a pixel, top row first
  const float* pixel(int x, int y) const { return &rgb[(std::size_t(y) * width + x) * 3]; }
  float* pixel(int x, int y) { return &rgb[(std::size_t(y) * width + x) * 3]; }
};

// The colour of an image read by image_io: RGB as it is, grey (with or without alpha) repeated.
RgbImage rgb_image(const Image& image);
Image to_image(const RgbImage& image);

}  // namespace glint
