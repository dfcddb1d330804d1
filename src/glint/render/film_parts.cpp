#include "glint/render/film_parts.h"

#include "glint/contract/files.h"
#include "glint/render/exr_file.h"

#include <algorithm>
#include <climits>
#include <cstring>
#include <stdexcept>

namespace glint {
namespace {

// Channel layout of a part: each 128-bit sum as four 32-bit words (least significant first),
// then the sample count and whether sample 0 is here, then depth and normal as floats.
const char* const kSumNames[] = {"R", "G", "B"};
constexpr int kWords = 4;
constexpr int kUintChannels = 2 * 3 * kWords + 2;  // rgb and albedo sums, count, first
constexpr int kChannels = kUintChannels + 4;       // + Z, N.X, N.Y, N.Z

std::vector<ExrChannel> part_channels() {
  std::vector<ExrChannel> channels;
  for (const char* prefix : {"sum", "albedo_sum"})
    for (const char* c : kSumNames)
      for (int w = 0; w < kWords; ++w) channels.push_back({std::string(prefix) + "." + c + "." + std::to_string(w), true});
  for (const char* name : {"count", "first"}) channels.push_back({name, true});
  for (const char* name : {"Z", "N.X", "N.Y", "N.Z"}) channels.push_back({name, false});
  return channels;
}

void put_words(uint32_t* out, __int128 v) {
  const auto u = static_cast<unsigned __int128>(v);
  for (int w = 0; w < kWords; ++w) out[w] = uint32_t(u >> (32 * w));
}

__int128 get_words(const uint32_t* in) {
  unsigned __int128 u = 0;
  for (int w = 0; w < kWords; ++w) u |= static_cast<unsigned __int128>(in[w]) << (32 * w);
  return static_cast<__int128>(u);
}

// What `samples` samples of at most 2^62 each (PixelSum::to_fixed) can add to.
bool sums_possible(const PixelSum& p, int samples) {
  if (p.count > uint32_t(samples)) return false;
  const __int128 bound = static_cast<__int128>(p.count) << 62;
  for (int c = 0; c < 3; ++c)
    if (p.rgb[c] > bound || p.rgb[c] < -bound || p.albedo[c] > bound || p.albedo[c] < -bound) return false;
  return true;
}

std::string region_text(const FilmRegion& r) {
  return "pixels (" + std::to_string(r.x0) + ", " + std::to_string(r.y0) + ") - (" + std::to_string(r.x1) + ", " +
         std::to_string(r.y1) + "), samples " + std::to_string(r.sample_begin) + "-" + std::to_string(r.sample_end - 1);
}

bool overlap(const FilmRegion& a, const FilmRegion& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1 && a.sample_begin < b.sample_end &&
         b.sample_begin < a.sample_end;
}

}  // namespace

FilmRegion tile_region(const FilmSettings& s, int index, int count) {
  if (count < 1 || count > s.height)
    throw std::invalid_argument("the film has " + std::to_string(s.height) + " rows: it splits into 1 to " +
                                std::to_string(s.height) + " tiles, not " + std::to_string(count));
  if (index < 0 || index >= count)
    throw std::invalid_argument("tile " + std::to_string(index) + " of " + std::to_string(count) +
                                " does not exist (tiles are numbered 0 to " + std::to_string(count - 1) + ")");
  FilmRegion r = Film::whole(s);
  r.y0 = int(int64_t(index) * s.height / count);
  r.y1 = int(int64_t(index + 1) * s.height / count);
  return r;
}

void write_film_part(const FilmPart& part, const std::filesystem::path& path,
                     const std::vector<std::pair<std::string, std::string>>& metadata) {
  const Film& film = part.film;
  const FilmRegion& r = film.region();
  const FilmSettings& s = film.settings();
  const ExrLayout layout{r.width(), r.height(), r.x0, r.y0, s.width, s.height, part_channels()};
  Metadata attributes = metadata;
  attributes.insert(attributes.end(),
                    {{"glint:scene_hash", part.scene_hash},
                     {"glint:seed", std::to_string(part.seed)},
                     {"glint:label", part.label},
                     {"glint:samples", std::to_string(r.sample_begin) + " " + std::to_string(r.sample_end)},
                     {"glint:film", std::to_string(s.spp) + " " + std::to_string(int(s.filter)) + " " +
                                        std::to_string(s.aov_depth) + std::to_string(s.aov_normal) +
                                        std::to_string(s.aov_albedo)}});
  std::vector<uint32_t> data(size_t(r.width()) * r.height() * kChannels);
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const PixelSum p = film.sum(x, y);
      uint32_t* d = &data[(size_t(y - r.y0) * r.width() + (x - r.x0)) * kChannels];
      for (int c = 0; c < 3; ++c) put_words(d + c * kWords, p.rgb[c]);
      for (int c = 0; c < 3; ++c) put_words(d + (3 + c) * kWords, p.albedo[c]);
      d[24] = p.count;
      d[25] = p.has_first;
      std::memcpy(d + 26, &p.depth, 4);
      std::memcpy(d + 27, p.normal, 12);
    }
  // Atomically, like every output: encoded in memory, then through an exclusive temporary.
  write_file_atomically(path, encode_exr(layout, data.data(), attributes));
}

FilmPart read_film_part(const std::filesystem::path& path) {
  const ExrHeader header = read_exr_header(path);
  const auto attribute = [&](const char* name) {
    const auto it = header.strings.find(name);
    return it == header.strings.end() ? std::string() : it->second;
  };
  const std::string hash = attribute("glint:scene_hash");
  // Every channel of a part, each of its type (EXR keeps them sorted by name).
  const std::vector<ExrChannel> wanted = part_channels();
  bool ours = !hash.empty() && header.layout.channels.size() == wanted.size();
  for (const ExrChannel& c : wanted)
    ours = ours && std::any_of(header.layout.channels.begin(), header.layout.channels.end(),
                               [&](const ExrChannel& f) { return f.name == c.name && f.uint == c.uint; });
  if (!ours) throw std::runtime_error(path.string() + ": not a glint partial render (rendered with --tile or --spp-range)");
  const auto damaged = [&](const std::string& what) {
    throw std::runtime_error(path.string() + ": damaged part metadata (" + what + ")");
  };
  const ExrLayout& l = header.layout;
  FilmSettings s;
  s.width = l.full_width;
  s.height = l.full_height;
  check_image_size(path, s.width, s.height, kChannels);
  int filter = 0, aovs = 0;
  if (std::sscanf(attribute("glint:film").c_str(), "%d %d %d", &s.spp, &filter, &aovs) != 3 || s.spp < 1 || s.spp > PixelSum::kMaxSpp ||
      filter < 0 || filter > int(PixelFilter::Gaussian) || aovs < 0 || aovs > 111)
    damaged("glint:film");
  s.filter = PixelFilter(filter);
  s.aov_depth = aovs / 100 % 10, s.aov_normal = aovs / 10 % 10, s.aov_albedo = aovs % 10;
  FilmRegion r{l.x, l.y, int(std::min<int64_t>(int64_t(l.x) + l.width, INT32_MAX)),
               int(std::min<int64_t>(int64_t(l.y) + l.height, INT32_MAX)), 0, 0};
  if (std::sscanf(attribute("glint:samples").c_str(), "%d %d", &r.sample_begin, &r.sample_end) != 2 ||
      r.sample_begin < 0 || r.sample_begin >= r.sample_end || r.sample_end > s.spp)
    damaged("glint:samples");
  if (r.x0 < 0 || r.y0 < 0 || r.x0 >= r.x1 || r.y0 >= r.y1 || r.x1 > s.width || r.y1 > s.height)
    throw std::runtime_error(path.string() + ": its pixels (" + std::to_string(r.x0) + "," + std::to_string(r.y0) +
                             " to " + std::to_string(r.x1) + "," + std::to_string(r.y1) + ") lie outside its " +
                             std::to_string(s.width) + "x" + std::to_string(s.height) + " image");
  const std::string seed_text = header.strings.count("glint:seed") ? attribute("glint:seed") : "0";
  char* seed_end = nullptr;
  const unsigned long long seed = std::strtoull(seed_text.c_str(), &seed_end, 10);
  if (seed_text.empty() || *seed_end || seed_text[0] == '-') damaged("glint:seed");
  FilmPart part{hash, seed, attribute("glint:label"), Film(s, r)};
  const std::vector<uint32_t> data =
      read_exr_pixels(path, ExrLayout{l.width, l.height, l.x, l.y, l.full_width, l.full_height, wanted});
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      PixelSum p{};
      const uint32_t* d = &data[(size_t(y - r.y0) * r.width() + (x - r.x0)) * kChannels];
      for (int c = 0; c < 3; ++c) p.rgb[c] = get_words(d + c * kWords);
      for (int c = 0; c < 3; ++c) p.albedo[c] = get_words(d + (3 + c) * kWords);
      p.count = d[24];
      p.has_first = d[25] != 0;
      std::memcpy(&p.depth, d + 26, 4);
      std::memcpy(p.normal, d + 27, 12);
      if (!sums_possible(p, r.sample_end - r.sample_begin))
        damaged("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") holds sums its samples cannot add to");
      part.film.set_sum(x, y, p);
    }
  return part;
}

Film merge_film_parts(const std::vector<std::filesystem::path>& paths) {
  if (paths.empty()) throw std::runtime_error("no parts to merge");
  std::vector<FilmPart> parts;
  for (const auto& p : paths) parts.push_back(read_film_part(p));
  const FilmPart& first = parts[0];
  const FilmSettings& s = first.film.settings();
  for (size_t i = 1; i < parts.size(); ++i) {
    const FilmPart& p = parts[i];
    const std::string name = paths[i].string();
    if (p.scene_hash != first.scene_hash)
      throw std::runtime_error(name + " is from another scene (scene hash " + p.scene_hash + "; " +
                               paths[0].string() + " has " + first.scene_hash + ")");
    if (p.seed != first.seed)
      throw std::runtime_error(name + " was rendered with seed " + std::to_string(p.seed) + ", " +
                               paths[0].string() + " with seed " + std::to_string(first.seed));
    const FilmSettings& o = p.film.settings();
    if (o.width != s.width || o.height != s.height || o.spp != s.spp)
      throw std::runtime_error(name + " is a part of a " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                               " image at " + std::to_string(o.spp) + " spp, " + paths[0].string() + " of " +
                               std::to_string(s.width) + "x" + std::to_string(s.height) + " at " +
                               std::to_string(s.spp) + " spp");
    for (size_t j = 0; j < i; ++j)
      if (overlap(p.film.region(), parts[j].film.region()))
        throw std::runtime_error(name + " (" + p.label + ") covers what " + paths[j].string() + " (" +
                                 parts[j].label + ") covers: " + region_text(p.film.region()));
  }
  // No two parts overlap, so a pixel is complete when its parts' sample ranges add up to spp.
  std::vector<int64_t> covered(size_t(s.width) * s.height, 0);
  for (const FilmPart& p : parts) {
    const FilmRegion& r = p.film.region();
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) covered[size_t(y) * s.width + x] += r.sample_end - r.sample_begin;
  }
  // Parts that are all tiles of one split can name the tiles that are missing.
  int tiles = 0;
  std::vector<bool> present;
  for (const FilmPart& p : parts) {
    int i = -1, n = 0;
    if (std::sscanf(p.label.c_str(), "tile %d/%d", &i, &n) != 2 || (tiles && n != tiles) || n < 1 || i < 0 || i >= n) {
      tiles = -1;
      break;
    }
    tiles = n;
    present.resize(size_t(n), false);
    present[size_t(i)] = true;
  }
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      if (const int64_t n = covered[size_t(y) * s.width + x]; n != s.spp && tiles > 0) {
        std::string missing;
        for (int i = 0; i < tiles; ++i)
          if (!present[size_t(i)]) missing += (missing.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(tiles);
        throw std::runtime_error("the parts do not cover the image: tile " + missing + " is missing");
      } else if (n != s.spp)
        throw std::runtime_error("the parts do not cover the image: pixel (" + std::to_string(x) + ", " +
                                 std::to_string(y) + ") has " + std::to_string(n) + " of its " +
                                 std::to_string(s.spp) + " samples (is a part missing?)");
  Film merged(s);
  for (const FilmPart& p : parts) {  // in the order given; integer sums make the order immaterial
    const FilmRegion& r = p.film.region();
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) {
        PixelSum sum = merged.sum(x, y);
        sum.merge(p.film.sum(x, y));
        merged.set_sum(x, y, sum);
      }
  }
  return merged;
}

}  // namespace glint
