// A render stopped by a signal is saved beside its outputs as OUTPUT.interrupted.exr: a film part
// (exact sums, see film_parts.h) with the tiles it holds ("glint:tiles"). `glint render --resume`
// renders only the other tiles into it, which gives the same bits as an uninterrupted render.
#pragma once

#include "glint/render/film.h"
#include "glint/render/film_parts.h"
#include "glint/render/image_io.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace glint::cli {

struct InterruptedRender {
  Film film;
  std::vector<uint8_t> tiles;  // 1 for each tile the film holds (RenderOptions::tiles)
};

// Written atomically, with the metadata an output carries (settings, inputs, version).
void save_interrupted(const std::filesystem::path& path, const FilmPart& part, const std::vector<uint8_t>& tiles,
                      Metadata metadata);

// The interrupted render at `path` if it is one of this scene, film part, settings and build and
// no input changed since; otherwise nullopt, with the reason in `why_not` ("" when there is none).
std::optional<InterruptedRender> load_interrupted(const std::filesystem::path& path, const std::string& scene_hash,
                                                  uint64_t seed, const FilmRegion& region,
                                                  const std::string& settings, std::string& why_not);

// "0-11,14-20": tile ranges, and back; decode_tiles throws std::runtime_error on bad text.
std::string encode_tiles(const std::vector<uint8_t>& tiles);
std::vector<uint8_t> decode_tiles(const std::string& text, size_t count);

}  // namespace glint::cli
