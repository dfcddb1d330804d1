// Partial renders for farms: a film covering a tile of rows or a range of samples is written as
// an EXR with its exact fixed-point sums and what it covers (window, samples, scene hash, seed),
// so that parts rendered anywhere merge into the image one machine would have rendered, bit for
// bit, whatever the thread counts.
#pragma once

#include "glint/render/film.h"

#include <filesystem>
#include <string>
#include <vector>

namespace glint {

struct FilmPart {
  std::string scene_hash;
  uint64_t seed = 0;
  std::string label;  // "tile 2/4", "samples 0-15", for messages
  Film film;
};

// Tile `index` of `count`: a band of rows, rows [index * H / count, (index + 1) * H / count).
FilmRegion tile_region(const FilmSettings& settings, int index, int count);

void write_film_part(const FilmPart& part, const std::filesystem::path& path,
                     const std::vector<std::pair<std::string, std::string>>& metadata = {});
// Throws std::runtime_error naming the file when it is not a glint part or is damaged.
FilmPart read_film_part(const std::filesystem::path& path);
// Checks that the parts belong to one scene and seed and cover every pixel's samples exactly
// once, then adds them in the order given. Throws std::runtime_error naming the offending part.
Film merge_film_parts(const std::vector<std::filesystem::path>& paths);

}  // namespace glint
