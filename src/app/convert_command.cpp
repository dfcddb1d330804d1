// glint convert: any scene file glint reads (.pov, .gltf/.glb, .json) written as the glint JSON
// scene its front end makes of it, so a POV-Ray user can migrate and anyone can see what an
// import produced.
#include "cli.h"
#include "log.h"
#include "render_plan.h"

#include "glint/contract/files.h"
#include "glint/frontend/builder.h"

#include <cstdio>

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
    log_error(printable(describe(e)));
    return kExitFailed;
  }
  for (const auto& w : scene.warnings) log_warning(printable(w));
  const Json& root = scene.description.document->root();

  // Atomically, like every output; bytes that are not UTF-8 (a .pov string) become U+FFFD.
  try {
    write_file_atomically(*output, root.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
  } catch (const std::exception& e) {
    log_error("glint convert: " + printable(e.what()));
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace glint::cli
