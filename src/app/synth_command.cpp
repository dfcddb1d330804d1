// glint synth EXAMPLE -o OUT --size WxH: a texture grown from an example image by texture
// optimisation (Kwatra et al. 2005), written atomically. Values keep the example's encoding: an
// 8-bit PNG example gives a PNG of the same kind; an EXR output holds the same numbers as floats.
#include "cli.h"
#include "log.h"

#include "glint/kits/texturing/texture_synthesis.h"
#include "glint/render/image_io.h"

#include <chrono>
#include <cstdio>
#include <unistd.h>

namespace glint::cli {
namespace {

std::pair<int, int> parse_size(const std::string& text) {
  const size_t x = text.find('x');
  if (x == std::string::npos) throw UsageError("--size needs WxH (e.g. 256x256), not \"" + text + "\"");
  return {parse_int("--size width", text.substr(0, x), 1, 8192), parse_int("--size height", text.substr(x + 1), 1, 8192)};
}

}  // namespace

int synth(int argc, char** argv) {
  Args args(argc, argv, 2);
  const auto out = args.value("-o", "--output");
  const auto size = args.value("--size");
  const auto seed = args.value("--seed");
  const auto levels = args.value("--levels");
  const auto iterations = args.value("--iterations");
  const bool tileable = args.flag("--tileable");
  const bool quiet = log_level() == LogLevel::Quiet;
  const auto paths = args.positional();
  if (paths.size() != 1) throw UsageError("synth needs one example image (synth EXAMPLE -o OUT --size WxH)");
  if (!out) throw UsageError("synth needs an output file (-o OUT)");
  if (!size) throw UsageError("synth needs --size WxH");

  SynthesisOptions options;
  std::tie(options.width, options.height) = parse_size(*size);
  if (seed) options.seed = uint64_t(parse_int("--seed", *seed, 0, 2147483647));
  if (levels) options.levels = parse_int("--levels", *levels, 1, 8);
  if (iterations) options.iterations = parse_int("--iterations", *iterations, 1, 50);
  options.tileable = tileable;

  const RgbImage example = rgb_image(read_image(paths[0]));
  const bool tty = isatty(STDERR_FILENO) && !quiet;
  const auto start = std::chrono::steady_clock::now();
  SynthesisResult result;
  try {
    result = synthesize_texture(example, options, [&](const SynthesisStep& s, double fraction) {
      if (!tty) return;
      std::fprintf(stderr, "\r\033[K  level %d/%d  size %2d  iteration %d  energy %.6g  %3d%%", s.level + 1, s.levels,
                   s.patch_size, s.iteration + 1, s.energy, int(fraction * 100));
      std::fflush(stderr);
    });
  } catch (const std::invalid_argument& e) {
    if (tty) std::fprintf(stderr, "\r\033[K");
    throw UsageError(e.what());
  }
  if (tty) std::fprintf(stderr, "\r\033[K");
  write_image(to_image(result.image), *out);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  log_info(format("glint: %s (%dx%d) -> %s (%dx%d%s), %d levels, final energy %.6g, %.2fs", paths[0].c_str(),
                  example.width, example.height, out->c_str(), options.width, options.height,
                  tileable ? ", tileable" : "", options.levels, result.steps.back().energy, seconds));
  return kExitOk;
}

}  // namespace glint::cli
