#include "interrupted_render.h"

#include "render_plan.h"

#include "glint/render/render.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace glint::cli {

namespace fs = std::filesystem;

std::string encode_tiles(const std::vector<uint8_t>& tiles) {
  std::string text;
  for (size_t i = 0; i < tiles.size();) {
    if (!tiles[i]) {
      ++i;
      continue;
    }
    size_t end = i;
    while (end + 1 < tiles.size() && tiles[end + 1]) ++end;
    if (!text.empty()) text += ',';
    text += std::to_string(i) + "-" + std::to_string(end);
    i = end + 1;
  }
  return text;
}

std::vector<uint8_t> decode_tiles(const std::string& text, size_t count) {
  std::vector<uint8_t> tiles(count, 0);
  const char* p = text.data();
  const char* end = p + text.size();
  size_t next_free = 0;  // ranges ascend and do not touch
  while (p < end) {
    size_t a = 0, b = 0;
    auto r = std::from_chars(p, end, a);
    if (r.ec != std::errc() || r.ptr == end || *r.ptr != '-') throw std::runtime_error("bad tile range");
    r = std::from_chars(r.ptr + 1, end, b);
    if (r.ec != std::errc() || a > b || b >= count || a < next_free) throw std::runtime_error("bad tile range");
    for (size_t i = a; i <= b; ++i) tiles[i] = 1;
    next_free = b + 2;
    p = r.ptr;
    if (p < end && *p++ != ',') throw std::runtime_error("bad tile list");
  }
  return tiles;
}

void save_interrupted(const fs::path& path, const FilmPart& part, const std::vector<uint8_t>& tiles,
                      Metadata metadata) {
  metadata.emplace_back("glint:tiles", encode_tiles(tiles));
  metadata.emplace_back("glint:tile_count", std::to_string(tiles.size()));
  write_film_part(part, path, metadata);
}

std::optional<InterruptedRender> load_interrupted(const fs::path& path, const std::string& scene_hash, uint64_t seed,
                                                  const FilmRegion& region, const std::string& settings,
                                                  std::string& why_not) {
  why_not.clear();
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  try {
    FilmPart part = read_film_part(path);
    if (!up_to_date({path}, settings)) {
      why_not = "its settings, build or inputs have changed since";
      return std::nullopt;
    }
    if (part.scene_hash != scene_hash || part.seed != seed || !(part.film.region() == region)) {
      why_not = "it is of another scene, seed or part of the image";
      return std::nullopt;
    }
    const size_t count = size_t(tile_count(region));
    if (read_image_attribute(path, "glint:tile_count") != std::to_string(count)) {
      why_not = "its tiles are not this render's";
      return std::nullopt;
    }
    InterruptedRender earlier{std::move(part.film), decode_tiles(read_image_attribute(path, "glint:tiles"), count)};
    if (std::find(earlier.tiles.begin(), earlier.tiles.end(), uint8_t(1)) == earlier.tiles.end()) {
      why_not = "it holds no tiles";  // one is saved only with a tile in it
      return std::nullopt;
    }
    return earlier;
  } catch (const std::exception& e) {
    why_not = e.what();
    return std::nullopt;
  }
}

}  // namespace glint::cli
