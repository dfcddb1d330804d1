// The POV-Ray 3.7 front end: a .pov file runs through pov/pov_parser.h, and what it describes
// becomes a glint scene document that the ordinary builder builds like any JSON scene (so plugins,
// --set, hashing and validation are the same). docs/povray_import.md lists what maps to what and
// what is refused.
#pragma once

#include "glint/contract/document.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace glint {

struct PovImportOptions {
  std::vector<std::filesystem::path> include_dirs;  // before POV-Ray's own include folder
  bool lenient = false;  // unsupported features: a warning and a drop instead of an error
  double clock = 0;
  uint64_t max_steps = 20'000'000;  // tokens read before the scene counts as runaway
};

// .pov, in any case.
bool is_pov_path(const std::filesystem::path& path);

// POV-Ray's standard include folders on this machine (GLINT_POV_INCLUDE first, then the usual
// install places), those that exist.
std::vector<std::filesystem::path> standard_pov_include_dirs();
// What a .pov scene may read besides its own folder: the standard include folders and the
// folders their links point into.
std::vector<std::filesystem::path> standard_pov_read_roots();

struct PovScene {
  std::shared_ptr<Document> document;  // a glint scene; its values are located at .pov lines
  std::vector<std::string> warnings;   // #warning, #debug, lenient drops, approximations
  std::vector<std::filesystem::path> inputs;  // the scene and every file it included
};

// Throws SceneError naming the .pov file and line of the first error or (unless lenient) of the
// first feature glint does not translate.
PovScene translate_pov_scene(const std::filesystem::path& path, const PovImportOptions& options);
PovScene translate_pov_text(const std::string& text, const std::string& name, const std::filesystem::path& dir,
                            const PovImportOptions& options);

}  // namespace glint
