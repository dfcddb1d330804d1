// glint render: one scene file, or every scene under a folder; a bad scene is reported and the
// rest still render.
#include "cli.h"

#include "glint/builder.h"
#include "glint/color.h"
#include "glint/film_parts.h"
#include "glint/image_io.h"
#include "glint/scene.h"

#include <tbb/global_control.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <sstream>

namespace glint::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Job {
  fs::path scene;
  fs::path output_stem;  // OUTDIR/<path relative to the folder given, without extension>
};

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
        if (it->is_regular_file(ec) && it->path().extension() == ".json") found.push_back(it->path());
      }
      std::sort(found.begin(), found.end());
      for (const auto& f : found) jobs.push_back({f, outdir / fs::relative(f, path).replace_extension()});
    } else {
      jobs.push_back({path, outdir / path.stem()});
    }
  }
  return jobs;
}

// A one-line progress display with an ETA, on a terminal only.
class Progress {
 public:
  Progress(std::string label, bool enabled) : label_(std::move(label)), enabled_(enabled), start_(Clock::now()) {}
  void update(double fraction) {
    if (!enabled_) return;
    std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(200) && fraction < 1) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    std::fprintf(stderr, "\r  %s %3d%%  ETA %.1fs   ", label_.c_str(), int(fraction * 100), eta);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_) std::fprintf(stderr, "\r\033[K");
  }

 private:
  std::string label_;
  bool enabled_;
  Clock::time_point start_, last_;
  std::mutex mutex_;
};

// What one render command covers of each scene's image: a tile of rows, a range of samples.
struct Part {
  int tile = -1, tiles = 0;  // --tile I/N
  int sample_begin = -1, sample_end = -1;  // --spp-range A:B
  bool partial() const { return tiles > 0 || sample_begin >= 0; }
  std::string suffix() const {
    std::string s;
    if (tiles > 0) s += ".tile-" + std::to_string(tile) + "-of-" + std::to_string(tiles);
    if (sample_begin >= 0) s += ".spp-" + std::to_string(sample_begin) + "-" + std::to_string(sample_end);
    return s;
  }
  std::string label() const {
    std::string s;
    if (tiles > 0) s = "tile " + std::to_string(tile) + "/" + std::to_string(tiles);
    if (sample_begin >= 0) s += (s.empty() ? "" : ", ") + std::string("samples ") + std::to_string(sample_begin) + "-" +
                                std::to_string(sample_end - 1);
    return s;
  }
  FilmRegion region(const FilmSettings& film) const {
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
};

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

// A scene's outputs are up to date when each exists and is newer than every file the render
// that wrote it read (listed in its glint:inputs), and was written with the same settings.
bool up_to_date(const std::vector<fs::path>& outputs, const std::string& settings) {
  std::error_code ec;
  fs::file_time_type oldest = fs::file_time_type::max();
  for (const auto& out : outputs) {
    if (!fs::is_regular_file(out, ec)) return false;
    oldest = std::min(oldest, fs::last_write_time(out, ec));
  }
  if (read_image_attribute(outputs[0], "glint:settings") != settings) return false;
  const std::string inputs = read_image_attribute(outputs[0], "glint:inputs");
  if (inputs.empty()) return false;
  std::stringstream list(inputs);
  for (std::string input; std::getline(list, input);)
    if (!fs::exists(input, ec) || fs::last_write_time(input, ec) > oldest) return false;
  return true;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  for (std::stringstream in(s); std::getline(in, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

int render(int argc, char** argv) {
  Args args(argc, argv, 2);
  const fs::path outdir = args.value("--output", "-o").value_or("out");
  BuildOverrides overrides;
  if (auto v = args.value("--spp")) overrides.spp = parse_int("--spp", *v, 1, 1 << 20);
  if (auto v = args.value("--seed")) overrides.seed = uint64_t(parse_int("--seed", *v, 0, 1L << 31));
  if (auto v = args.value("--resolution")) {
    const auto x = v->find('x');
    if (x == std::string::npos) throw UsageError("--resolution takes WxH, e.g. 640x480");
    overrides.width = parse_int("--resolution", v->substr(0, x), 1, 32768);
    overrides.height = parse_int("--resolution", v->substr(x + 1), 1, 32768);
  }
  const auto threads_arg = args.value("--threads");
  const int threads = threads_arg ? parse_int("--threads", *threads_arg, 1, 1024) : 0;
  const auto assignments = args.values("--set");
  const auto plugin_paths = args.values("--plugin-path");
  const std::string display = args.value("--display").value_or("");
  const std::string view = args.value("--view").value_or("");
  const auto formats = split(args.value("--format").value_or("exr,png"), ',');
  const bool quiet = args.flag("--quiet");
  const bool resume = args.flag("--resume");
  const Part part = parse_part(args.value("--tile"), args.value("--spp-range"));
  const auto paths = args.positional();
  if (paths.empty()) throw UsageError("render needs a scene file or folder");

  std::optional<tbb::global_control> limit;
  if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, size_t(threads));

  Registry& reg = registry(plugin_paths);
  for (const auto& e : reg.load_errors()) std::fprintf(stderr, "glint: warning: plugin %s\n", e.c_str());
  const ColorManager colors;
  if (!quiet) std::fprintf(stderr, "glint: colour: %s\n", colors.description().c_str());

  const auto jobs = collect_jobs(paths, outdir);
  if (jobs.empty()) throw UsageError("no scene files (*.json) found");
  std::vector<std::pair<fs::path, std::string>> failures;
  const bool tty = isatty(STDERR_FILENO) && !quiet;

  // What decides the image besides the files: the command line's overrides.
  std::string settings;
  for (const auto& a : assignments) settings += "--set " + a + " ";
  if (overrides.spp) settings += "--spp " + std::to_string(*overrides.spp) + " ";
  if (overrides.width) settings += "--resolution " + std::to_string(*overrides.width) + "x" + std::to_string(*overrides.height) + " ";
  if (overrides.seed) settings += "--seed " + std::to_string(*overrides.seed) + " ";
  size_t skipped = 0;

  for (const auto& job : jobs) {
    const auto start = Clock::now();
    std::vector<fs::path> outputs;
    for (const auto& format : part.partial() ? std::vector<std::string>{"exr"} : formats)
      outputs.push_back(fs::path(job.output_stem.string() + part.suffix() + "." + format));
    if (resume && up_to_date(outputs, settings)) {
      ++skipped;
      if (!quiet) std::fprintf(stderr, "glint: %s: up to date, skipped\n", job.scene.c_str());
      continue;
    }
    try {
      std::vector<std::string> warnings;
      auto scene = load_scene(job.scene, reg, assignments, overrides, &warnings);
      for (const auto& w : warnings) std::fprintf(stderr, "%s\n", w.c_str());
      const auto loaded = Clock::now();
      Film film(scene->film, part.region(scene->film));
      Progress progress(job.scene.string(), tty);
      RenderOptions options;
      options.seed = scene->seed;
      options.spp = scene->film.spp;
      options.progress = [&](double f) { progress.update(f); };
      try {
        scene->integrator().render(*scene, film, options);
      } catch (const std::exception& e) {
        throw std::runtime_error("integrator \"" + scene->integrator().name() + "\" failed while rendering: " + e.what());
      }
      progress.finish();
      if (const auto nan = film.nonfinite_summary(); !nan.empty())
        std::fprintf(stderr, "%s: warning: %s\n", job.scene.c_str(), nan.c_str());
      const auto rendered = Clock::now();
      fs::create_directories(job.output_stem.parent_path());
      std::string inputs;
      for (const auto& input : scene->inputs) inputs += fs::absolute(input).string() + "\n";
      const Metadata metadata{{"glint:scene_hash", scene->hash}, {"glint:inputs", inputs}, {"glint:settings", settings}};
      std::string written;
      for (const auto& out : outputs) {
        if (part.partial()) write_film_part({scene->hash, scene->seed, part.label(), std::move(film)}, out, metadata);
        else write_film(film, out, colors, display, view, metadata);
        written += (written.empty() ? "" : ", ") + out.string();
      }
      const auto secs = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
      if (!quiet)
        std::fprintf(stderr, "glint: %s -> %s (%dx%d, %d spp, %s; load %.2fs, render %.2fs)\n",
                     job.scene.c_str(), written.c_str(), scene->film.width, scene->film.height, scene->film.spp,
                     scene->integrator().name().c_str(), secs(start, loaded), secs(loaded, rendered));
    } catch (const std::exception& e) {
      std::string message = e.what();
      if (!dynamic_cast<const SceneError*>(&e)) message = job.scene.string() + ": " + message;
      std::fprintf(stderr, "glint: error: %s\n", message.c_str());
      failures.emplace_back(job.scene, message);
    }
  }

  if (jobs.size() > 1 || !failures.empty()) {
    std::fprintf(stderr, "glint: rendered %zu of %zu scenes", jobs.size() - failures.size() - skipped, jobs.size());
    if (skipped) std::fprintf(stderr, " (%zu up to date)", skipped);
    if (failures.empty()) std::fprintf(stderr, "\n");
    else {
      std::fprintf(stderr, "; failed:\n");
      for (const auto& [scene, why] : failures) std::fprintf(stderr, "  %s\n", why.c_str());
    }
  }
  return failures.empty() ? kExitOk : kExitFailed;
}

}  // namespace glint::cli
