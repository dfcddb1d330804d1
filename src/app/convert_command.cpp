// glint convert: any scene file glint reads (.pov, .gltf/.glb, .json) written as the glint JSON
// scene its front end makes of it, so a POV-Ray user can migrate and anyone can see what an
// import produced.
#include "cli.h"
#include "render_plan.h"

#include "glint/frontend/builder.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>

namespace glint::cli {

namespace fs = std::filesystem;

int convert(int argc, char** argv) {
  Args args(argc, argv, 2);
  const auto output = args.value("--output", "-o");
  const SceneReadOptions read = parse_read_options(args);
  const auto paths = args.positional();
  if (paths.size() != 1) throw UsageError("convert needs one scene file");
  if (!output) throw UsageError("convert needs -o OUT.json");

  SceneFile scene;
  try {
    scene = read_scene_file(paths[0], read);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitFailed;
  }
  for (const auto& w : scene.warnings) std::fprintf(stderr, "%s\n", w.c_str());
  const Json& root = scene.description.document->root();

  // Atomically: a temporary beside the target, then a rename.
  const fs::path out(*output);
  const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  const fs::path tmp = dir / ("." + out.filename().string() + ".tmp-" + std::to_string(getpid()));
  {
    std::ofstream f(tmp, std::ios::binary);
    f << root.dump(2) << "\n";
    f.close();
    if (!f) {
      std::error_code ec;
      fs::remove(tmp, ec);
      std::fprintf(stderr, "glint convert: cannot write %s\n", out.c_str());
      return kExitFailed;
    }
  }
  std::error_code ec;
  fs::rename(tmp, out, ec);
  if (ec) {
    fs::remove(tmp, ec);
    std::fprintf(stderr, "glint convert: cannot write %s: %s\n", out.c_str(), ec.message().c_str());
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace glint::cli
