// glint maketx IN OUT: a tiled, MIP-mapped, linear OpenEXR texture of any image, which the
// texture system then reads without converting or building MIP levels at render time.
#include "cli.h"
#include "log.h"

#include "glint/kits/texturing/texture_system.h"

#include <cstdio>

namespace glint::cli {

int maketx(int argc, char** argv) {
  Args args(argc, argv, 2);
  const std::string colorspace = args.value("--colorspace").value_or("auto");
  const bool environment = args.flag("--environment");
  const auto paths = args.positional();
  if (paths.size() != 2) throw UsageError("maketx needs an input image and an output file (IN OUT)");
  make_texture_file(paths[0], paths[1], colorspace, environment);
  log_info(format("glint: %s -> %s (%s, tiled, MIP-mapped, linear half float)", paths[0].c_str(), paths[1].c_str(),
                  environment ? "lat-long environment" : "texture"));
  return kExitOk;
}

}  // namespace glint::cli
