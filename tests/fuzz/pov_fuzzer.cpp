// Fuzzes the POV-Ray front end: the language, the scene items and the writer to a glint scene.
// Any input must give a scene document or a SceneError (with a line): never a crash, a sanitizer
// report or a hang. The step budget is small so that a mutated loop ends in milliseconds.
#include "glint/frontend/pov/pov_parser.h"
#include "glint/frontend/pov_scene.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  glint::pov::Options options;
  options.max_steps = 200'000;
  options.include_dirs = glint::standard_pov_include_dirs();
  try {
    glint::pov::Parser(options).parse_text(text, "fuzz.pov", "/nonexistent-fuzz-dir");
  } catch (const glint::SceneError&) {
  }
  // And through the writer, leniently, as `glint convert --pov-lenient` would.
  glint::PovImportOptions lenient;
  lenient.lenient = true;
  lenient.max_steps = options.max_steps;
  try {
    glint::translate_pov_text(text, "fuzz.pov", "/nonexistent-fuzz-dir", lenient);
  } catch (const glint::SceneError&) {
  }
  return 0;
}
