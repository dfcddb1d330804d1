// Fuzzes the POV-Ray front end: the language, the scene items and the writer to a glint scene.
// Any input must give a scene document or a SceneError (with a line): never a crash, a sanitizer
// report or a hang. The step budget is small so that a mutated loop ends in milliseconds.
#include "glint/frontend/pov_scene.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  glint::PovImportOptions options;
  options.max_steps = 200'000;
  // Strict, and for short inputs lenient too (it drops items and goes on: other paths).
  for (const bool lenient : {false, true}) {
    if (lenient && size > 2048) break;
    options.lenient = lenient;
    try {
      glint::translate_pov_text(text, "fuzz.pov", "/nonexistent-fuzz-dir", options);
    } catch (const glint::SceneError&) {
    }
  }
  return 0;
}
