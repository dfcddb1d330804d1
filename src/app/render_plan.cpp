#include "render_plan.h"

#include "cli.h"

#include "glint/contract/suggestion.h"
#include "glint/frontend/gltf_scene.h"
#include "glint/frontend/pov_scene.h"
#include "glint/render/film_parts.h"
#include "glint/render/image_io.h"

#include <algorithm>
#include <map>
#include <sstream>

namespace glint::cli {

namespace fs = std::filesystem;

std::vector<Job> collect_jobs(const std::vector<std::string>& paths, const fs::path& outdir) {
  std::vector<Job> jobs;
  for (const auto& p : paths) {
    const fs::path path(p);
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      std::vector<fs::path> found;
      for (auto it = fs::recursive_directory_iterator(path, fs::directory_options::skip_permission_denied, ec);
           it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (ec) break;
        if (!it->is_regular_file(ec)) continue;
        // A glTF file without a camera renders too, framed by a default camera.
        if (it->path().extension() == ".json" || is_pov_path(it->path()) || is_gltf_path(it->path()))
          found.push_back(it->path());
      }
      std::sort(found.begin(), found.end());
      for (const auto& f : found) jobs.push_back({f, outdir / fs::relative(f, path).replace_extension()});
    } else {
      jobs.push_back({path, outdir / path.stem()});
    }
  }
  // One output per scene: two that map to one name would overwrite each other's images.
  std::map<fs::path, const Job*> by_output;
  for (const auto& job : jobs) {
    const auto [it, fresh] = by_output.emplace(job.output_stem.lexically_normal(), &job);
    if (fresh) continue;
    const fs::path& other = it->second->scene;
    std::error_code ec;
    if (fs::equivalent(other, job.scene, ec))
      throw UsageError(job.scene.string() + " is given twice (it would render over its own image)");
    throw UsageError(other.string() + " and " + job.scene.string() + " would both write " +
                     job.output_stem.string() + ".*; render them into different -o folders");
  }
  return jobs;
}

std::string Part::suffix() const {
  std::string s;
  if (tiles > 0) s += ".tile-" + std::to_string(tile) + "-of-" + std::to_string(tiles);
  if (sample_begin >= 0) s += ".spp-" + std::to_string(sample_begin) + "-" + std::to_string(sample_end);
  return s;
}

std::string Part::label() const {
  std::string s;
  if (tiles > 0) s = "tile " + std::to_string(tile) + "/" + std::to_string(tiles);
  if (sample_begin >= 0)
    s += (s.empty() ? "" : ", ") + std::string("samples ") + std::to_string(sample_begin) + "-" +
         std::to_string(sample_end - 1);
  return s;
}

FilmRegion Part::region(const FilmSettings& film) const {
  FilmRegion r = tiles > 0 ? tile_region(film, tile, tiles) : Film::whole(film);
  if (sample_begin >= 0) {
    if (sample_end > film.spp)
      throw std::runtime_error("--spp-range " + std::to_string(sample_begin) + ":" + std::to_string(sample_end) +
                               " goes past the scene's " + std::to_string(film.spp) + " samples per pixel");
    r.sample_begin = sample_begin;
    r.sample_end = sample_end;
  }
  return r;
}

BuildOverrides parse_overrides(Args& args) {
  BuildOverrides overrides;
  if (auto v = args.value("--spp")) overrides.spp = parse_int("--spp", *v, 1, 1 << 20);
  if (auto v = args.value("--seed")) overrides.seed = uint64_t(parse_int("--seed", *v, 0, 1L << 31));
  if (auto v = args.value("--resolution")) {
    const auto x = v->find('x');
    if (x == std::string::npos) throw UsageError("--resolution takes WxH, e.g. 640x480");
    overrides.width = parse_int("--resolution", v->substr(0, x), 1, 32768);
    overrides.height = parse_int("--resolution", v->substr(x + 1), 1, 32768);
  }
  return overrides;
}

SceneReadOptions parse_read_options(Args& args) {
  SceneReadOptions options;
  // --integrator NAME replaces the scene's whole integrator block (its old parameters would not
  // fit the new one); --set integrator.KEY=V after it still tunes the new one.
  if (const auto name = args.value("--integrator")) {
    if (name->empty() || name->find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
      throw UsageError("--integrator needs a plugin name such as path or whitted, not \"" + *name + "\"");
    options.integrator = *name;
    options.assignments.push_back("integrator={\"type\": \"" + *name + "\"}");
  }
  for (auto& a : args.values("--set")) options.assignments.push_back(std::move(a));
  if (const auto camera = args.value("--camera")) {
    if (camera->empty()) throw UsageError("--camera needs a camera's index or name");
    options.camera = *camera;
  }
  for (const auto& dir : args.values("--pov-include")) options.pov.include_dirs.emplace_back(dir);
  for (const auto& dir : args.values("--allow-path")) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) throw UsageError("--allow-path " + dir + ": not a folder");
    options.allow_paths.push_back(std::filesystem::absolute(dir));
  }
  options.pov.lenient = args.flag("--pov-lenient");
  return options;
}

void check_integrator_choice(const SceneReadOptions& options, const Registry& registry) {
  if (options.integrator.empty() || registry.find(PluginKind::Integrator, options.integrator)) return;
  std::vector<std::string> names;
  std::string known;
  for (const auto* e : registry.entries())
    if (e->kind == PluginKind::Integrator) {
      names.push_back(e->schema.name);
      known += (known.empty() ? "" : ", ") + e->schema.name;
    }
  throw UsageError("--integrator: unknown integrator \"" + options.integrator + "\"" +
                   did_you_mean(options.integrator, names) + " (known: " + known + ")");
}

std::string describe_read_options(const SceneReadOptions& options) {
  std::string s;
  for (const auto& a : options.assignments) s += "--set " + a + " ";
  for (const auto& d : options.pov.include_dirs) s += "--pov-include " + d.string() + " ";
  if (options.pov.lenient) s += "--pov-lenient ";
  if (!options.camera.empty()) s += "--camera " + options.camera + " ";
  return s;
}

std::vector<Part> split_parts(int tiles, int passes, int spp) {
  std::vector<Part> parts;
  for (int i = 0; i < tiles; ++i) parts.push_back(Part{i, tiles});
  const int n = std::min(passes, spp);
  for (int i = 0; i < n; ++i) {
    Part p;
    p.sample_begin = int(int64_t(i) * spp / n);
    p.sample_end = int(int64_t(i + 1) * spp / n);
    parts.push_back(p);
  }
  if (parts.empty()) parts.push_back(Part{});
  return parts;
}

std::vector<std::string> Part::args() const {
  std::vector<std::string> a;
  if (tiles > 0) a = {"--tile", std::to_string(tile) + "/" + std::to_string(tiles)};
  if (sample_begin >= 0) {
    a.push_back("--spp-range");
    a.push_back(std::to_string(sample_begin) + ":" + std::to_string(sample_end));
  }
  return a;
}

Part parse_part(const std::optional<std::string>& tile, const std::optional<std::string>& range) {
  Part p;
  if (tile) {
    const auto slash = tile->find('/');
    if (slash == std::string::npos) throw UsageError("--tile takes I/N, e.g. 0/4 (tiles are numbered from 0)");
    p.tiles = parse_int("--tile", tile->substr(slash + 1), 1, 32768);
    p.tile = parse_int("--tile", tile->substr(0, slash), 0, p.tiles - 1);
  }
  if (range) {
    const auto colon = range->find(':');
    if (colon == std::string::npos) throw UsageError("--spp-range takes A:B, samples A to B-1");
    p.sample_begin = parse_int("--spp-range", range->substr(0, colon), 0, (1 << 20) - 1);
    p.sample_end = parse_int("--spp-range", range->substr(colon + 1), p.sample_begin + 1, 1 << 20);
  }
  return p;
}

bool up_to_date(const std::vector<fs::path>& outputs, const std::string& settings) {
  std::error_code ec;
  fs::file_time_type oldest = fs::file_time_type::max();
  for (const auto& out : outputs) {
    if (!fs::is_regular_file(out, ec)) return false;
    oldest = std::min(oldest, fs::last_write_time(out, ec));
  }
  if (read_image_attribute(outputs[0], "glint:settings") != settings) return false;
  if (read_image_attribute(outputs[0], "glint:version") != version_string()) return false;  // another build's
  const std::string inputs = read_image_attribute(outputs[0], "glint:inputs");
  if (inputs.empty()) return false;
  std::stringstream list(inputs);
  for (std::string input; std::getline(list, input);)
    if (!fs::exists(input, ec) || fs::last_write_time(input, ec) > oldest) return false;
  return true;
}

}  // namespace glint::cli
