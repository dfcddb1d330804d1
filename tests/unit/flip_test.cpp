// LDR-FLIP against what follows from its definition (docs/flip.md); the agreement with the
// authors' implementation is checked in tests/cli.
#include "glint/render/flip.h"

#include <gtest/gtest.h>

#include <cmath>

namespace glint {
namespace {

RgbImage uniform(int w, int h, float r, float g, float b) {
  RgbImage im{w, h, {}};
  for (int i = 0; i < w * h; ++i) im.rgb.insert(im.rgb.end(), {r, g, b});
  return im;
}

RgbImage pattern(int w, int h, int shift) {
  RgbImage im = uniform(w, h, 0.1f, 0.1f, 0.1f);
  for (int y = 10; y < 30; ++y)
    for (int x = 12 + shift; x < 28 + shift; ++x)
      for (int c = 0; c < 3; ++c) im.rgb[(size_t(y) * w + x) * 3 + c] = c == 0 ? 0.8f : 0.3f;
  return im;
}

TEST(FlipTest, IdenticalImagesScoreZero) {
  const RgbImage a = pattern(40, 40, 0);
  const FlipResult f = ldr_flip(a, a);
  EXPECT_EQ(f.mean, 0.0);
  for (const float e : f.error) EXPECT_EQ(e, 0.0f);
}

TEST(FlipTest, SymmetricAndLargestAtTheMovedEdges) {
  const RgbImage a = pattern(40, 40, 0), b = pattern(40, 40, 2);
  const FlipResult ab = ldr_flip(a, b), ba = ldr_flip(b, a);
  EXPECT_NEAR(ab.mean, ba.mean, 1e-12);
  EXPECT_GT(ab.mean, 0.01);
  // A pixel the shift moves an edge across differs more than one far inside the square.
  EXPECT_GT(ab.error[20 * 40 + 13], 0.5f);
  EXPECT_LT(ab.error[20 * 40 + 20], ab.error[20 * 40 + 13]);
}

// Uniform images have no edges or points, so FLIP is the colour term alone. Black against white is
// a HyAB distance of 100 (lightness only); the largest, green against blue, is 203.3 from the
// primaries' CIELAB values (87.73, -86.18, 83.18) and (32.30, 79.19, -107.86) with Hunt's
// scaling. 100^0.7 lies above 0.4 of 203.3^0.7, in the last 5 % of the range.
TEST(FlipTest, UniformImagesScoreTheColourTermAlone) {
  const double cmax = std::pow(55.43 + std::hypot(0.8773 * -86.18 - 0.3230 * 79.19, 0.8773 * 83.18 + 0.3230 * 107.86), 0.7);
  const double dc = std::pow(100.0, 0.7);
  const double expected = 0.95 + (dc - 0.4 * cmax) / (cmax - 0.4 * cmax) * 0.05;
  const FlipResult f = ldr_flip(uniform(24, 16, 0, 0, 0), uniform(24, 16, 1, 1, 1));
  EXPECT_NEAR(f.mean, expected, 1e-3);
  for (const float e : f.error) EXPECT_NEAR(e, f.mean, 1e-6);
  // Values beyond the display's range count as its ends.
  EXPECT_NEAR(ldr_flip(uniform(24, 16, -1, 0, 0), uniform(24, 16, 5, 9, 1)).mean, f.mean, 1e-9);
}

TEST(FlipTest, RefusesImagesOfDifferentSizes) {
  EXPECT_THROW(ldr_flip(uniform(4, 4, 0, 0, 0), uniform(4, 5, 0, 0, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace glint
