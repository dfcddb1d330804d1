// glint compare: RMSE and PSNR in linear light between two images, and a difference image.
#include "cli.h"

#include "glint/render/image_io.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace glint::cli {

int compare(int argc, char** argv) {
  Args args(argc, argv, 2);
  const auto diff_path = args.value("--diff");
  const auto threshold = args.value("--threshold");
  const auto paths = args.positional();
  if (paths.size() != 2) throw UsageError("compare needs two images");
  const Image a = read_image(paths[0]), b = read_image(paths[1]);
  if (a.width != b.width || a.height != b.height)
    throw std::runtime_error("the images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                             " and " + std::to_string(b.width) + "x" + std::to_string(b.height));
  if (a.channels < 3 || b.channels < 3) throw std::runtime_error("both images need RGB channels");

  double sum = 0, worst = 0;
  Image diff{a.width, a.height, 3, {"R", "G", "B"}, std::vector<float>(size_t(a.width) * a.height * 3)};
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const double d = double(a.at(x, y, c)) - double(b.at(x, y, c));
        sum += d * d;
        worst = std::max(worst, std::abs(d));
        diff.pixels[(size_t(y) * a.width + x) * 3 + c] = float(std::abs(d));
      }
  const double rmse = std::sqrt(sum / (double(a.width) * a.height * 3));
  const double psnr = rmse > 0 ? 20 * std::log10(1.0 / rmse) : INFINITY;
  std::printf("rmse %.6g\npsnr %.2f dB\nmax_abs %.6g\n", rmse, psnr, worst);
  // With the same channels, also count the values that differ in any bit (AOVs included).
  if (a.channel_names == b.channel_names) {
    size_t differing = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i)
      differing += std::memcmp(&a.pixels[i], &b.pixels[i], sizeof(float)) != 0;
    std::printf("channels %d\nvalues_differing %zu\n", a.channels, differing);
  }
  if (diff_path) write_image(diff, *diff_path);
  if (threshold) {
    const double t = std::stod(*threshold);
    if (rmse > t) {
      std::printf("FAIL: rmse %.6g > threshold %.6g\n", rmse, t);
      return kExitFailed;
    }
  }
  return kExitOk;
}

}  // namespace glint::cli
