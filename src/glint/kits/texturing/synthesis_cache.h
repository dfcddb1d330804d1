// Synthesized textures kept on disk between runs, keyed by everything the result depends on: the
// example file's bytes, every synthesis option and the algorithm's version. The folder is
// $GLINT_CACHE_DIR when set, else $XDG_CACHE_HOME/glint/synth, else ~/.cache/glint/synth (else a
// private folder in the temporary folder); an entry is used only while its seal matches.
#pragma once

#include "glint/kits/texturing/texture_synthesis.h"

#include <filesystem>
#include <string>

namespace glint {

// Bump when a change to texture_synthesis.cpp changes its results: old entries are then unused.
inline constexpr int kSynthesisVersion = 1;

std::filesystem::path synthesis_cache_folder();

// The cache key of an example's bytes and the options (16 hex digits).
std::string synthesis_cache_key(const std::string& example_bytes, const SynthesisOptions& options);

struct CachedSynthesis {
  std::filesystem::path file;  // a linear float OpenEXR of the result, in the example's encoding
  bool generated = false;      // false: an existing entry was reused
};

// The cached result for this example and these options; synthesized and written (atomically)
// when the entry is missing or unreadable (a corrupt entry is made again). Throws
// std::runtime_error naming the example when it cannot be read, and the folder when it cannot
// be written; std::invalid_argument for options synthesize_texture refuses.
CachedSynthesis cached_synthesis(const std::filesystem::path& example, const SynthesisOptions& options,
                                 const SynthesisProgress& progress = {});

}  // namespace glint
