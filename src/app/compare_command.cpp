// glint compare: RMSE and PSNR in linear light between two images, and a difference image; with
// --metric flip also LDR-FLIP, the difference a viewer sees (render/flip.h).
// Display images (png, jpg, ...) hold sRGB-encoded values: they are decoded before comparing, so
// that a difference means the same at every brightness. A linear image and a display image are not
// the same picture (the display one went through a view transform and was clipped), so comparing
// them takes --mixed.
#include "cli.h"

#include "glint/math/srgb.h"
#include "glint/render/flip.h"
#include "glint/render/image_io.h"
#include "glint/render/rgb_image.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

namespace glint::cli {

int compare(int argc, char** argv) {
  Args args(argc, argv, 2);
  const auto diff_path = args.value("--diff");
  const auto threshold_text = args.value("--threshold");
  const auto metric = args.value("--metric").value_or("rmse");
  const auto ppd_text = args.value("--ppd");
  const bool mixed = args.flag("--mixed");
  const auto paths = args.positional();
  if (paths.size() != 2) throw UsageError("compare needs two images");
  if (metric != "rmse" && metric != "flip")
    throw UsageError("--metric is rmse or flip, not \"" + metric + "\"");
  const bool flip = metric == "flip";
  auto number = [](const std::optional<std::string>& text, const char* option, const char* what) {
    char* end = nullptr;
    const double v = std::strtod(text->c_str(), &end);
    if (text->empty() || *end || !(v >= 0) || !std::isfinite(v))
      throw UsageError(std::string(option) + " needs " + what + ", not \"" + *text + "\"");
    return v;
  };
  const double threshold = threshold_text ? number(threshold_text, "--threshold", flip ? "a mean FLIP of 0 or more"
                                                                                          : "an RMSE of 0 or more")
                                          : INFINITY;
  if (ppd_text && !flip) throw UsageError("--ppd sets FLIP's viewing distance: it needs --metric flip");
  const double ppd = ppd_text ? number(ppd_text, "--ppd", "a positive number of pixels per degree")
                              : kFlipDefaultPixelsPerDegree;
  if (!(ppd > 0)) throw UsageError("--ppd needs a positive number of pixels per degree, not \"" + *ppd_text + "\"");
  const bool linear_a = is_linear_format(paths[0]), linear_b = is_linear_format(paths[1]);
  if (linear_a != linear_b && !mixed) {
    const auto& [lin, disp] = linear_a ? std::pair(paths[0], paths[1]) : std::pair(paths[1], paths[0]);
    throw std::runtime_error(lin + " is linear and " + disp +
                             " is sRGB-encoded for display, so they are not the same picture (a display "
                             "image went through a view transform and was clipped); compare like with "
                             "like, or pass --mixed to decode " + disp + " to linear and compare anyway");
  }
  Image a = read_image(paths[0]), b = read_image(paths[1]);
  if (a.width != b.width || a.height != b.height)
    throw std::runtime_error("the images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                             " and " + std::to_string(b.width) + "x" + std::to_string(b.height));
  if (a.channels < 3 || b.channels < 3) throw std::runtime_error("both images need RGB channels");
  std::string decoded;
  for (auto [image, path, linear] : {std::tuple(&a, &paths[0], linear_a), std::tuple(&b, &paths[1], linear_b)}) {
    if (linear) continue;
    for (size_t i = 0; i < image->pixels.size(); ++i)
      if (int(i % image->channels) < 3) image->pixels[i] = float(srgb_to_linear(image->pixels[i]));
    decoded += " " + *path;
  }

  // A NaN or infinite value is a difference whatever the other image holds (NaN against NaN
  // included): it is counted apart, fails any threshold, and stays out of the RMSE.
  double sum = 0, worst = 0;
  size_t nonfinite = 0;
  Image diff{a.width, a.height, 3, {"R", "G", "B"}, std::vector<float>(size_t(a.width) * a.height * 3)};
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const double d = double(a.at(x, y, c)) - double(b.at(x, y, c));
        if (!std::isfinite(d)) {
          ++nonfinite;
          diff.pixels[(size_t(y) * a.width + x) * 3 + c] = 1.0f;
          continue;
        }
        sum += d * d;
        worst = std::max(worst, std::abs(d));
        diff.pixels[(size_t(y) * a.width + x) * 3 + c] = float(std::abs(d));
      }
  const double rmse = std::sqrt(sum / std::max(1.0, double(a.width) * a.height * 3 - double(nonfinite)));
  const double psnr = rmse > 0 ? 20 * std::log10(1.0 / rmse) : INFINITY;
  if (!decoded.empty()) std::printf("decoded from sRGB:%s\n", decoded.c_str());
  std::printf("rmse %.6g\npsnr %.2f dB\nmax_abs %.6g\n", rmse, psnr, worst);
  if (nonfinite) std::printf("nonfinite %zu (NaN or infinite in either image; not in the rmse)\n", nonfinite);
  // With the same channels, also count the values that differ in any bit (AOVs included).
  if (a.channel_names == b.channel_names) {
    size_t differing = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i)
      differing += std::memcmp(&a.pixels[i], &b.pixels[i], sizeof(float)) != 0;
    std::printf("channels %d\nvalues_differing %zu\n", a.channels, differing);
  }
  double score = rmse;
  if (flip) {
    // FLIP's error map replaces |A - B| as the difference image (grey, 0 to 1).
    const FlipResult f = ldr_flip(rgb_image(a), rgb_image(b), ppd);
    score = f.mean;
    std::printf("flip %.6g (LDR-FLIP, mean; %g pixels per degree; values clipped to [0, 1])\n", f.mean, ppd);
    for (size_t i = 0; i < f.error.size(); ++i)
      for (int c = 0; c < 3; ++c) diff.pixels[i * 3 + c] = f.error[i];
  }
  if (diff_path) write_image(diff, *diff_path);
  if (threshold_text && nonfinite) {
    std::printf("FAIL: %zu values are NaN or infinite\n", nonfinite);
    return kExitFailed;
  }
  if (threshold_text && !(score <= threshold)) {
    std::printf("FAIL: %s %.6g > threshold %.6g\n", metric.c_str(), score, threshold);
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace glint::cli
