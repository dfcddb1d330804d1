// glint render: one scene file, or every scene under a folder; a bad scene is reported and the
// rest still render.
#include "cli.h"
#include "interrupt.h"
#include "interrupted_render.h"
#include "log.h"
#include "progress.h"
#include "render_plan.h"

#include "glint/frontend/builder.h"
#include "glint/kits/texturing/texture_system.h"
#include "glint/render/color.h"
#include "glint/render/film_parts.h"
#include "glint/render/image_io.h"
#include "glint/render/render.h"
#include "glint/render/scene.h"

#include <sys/resource.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

namespace glint::cli {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  for (std::stringstream in(s); std::getline(in, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

// What --stats reports of one scene: time per phase, sample and ray rates, peak memory, texture
// cache.
struct RenderStats {
  double load_s, render_s, samples;
  Scene::LoadTimes load;
  RayCounts rays;  // traced by the render

  static double peak_mib() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024.0;  // Linux gives KiB
  }
  double per_second(double n) const { return render_s > 0 ? n / render_s : 0.0; }
  Json json() const {
    const TextureStats t = TextureSystem::shared().stats();
    return {{"load_seconds", load_s}, {"parse_seconds", load.parse}, {"build_seconds", load.build},
            {"bvh_seconds", load.bvh}, {"prepass_seconds", load.prepass}, {"prepass_rays", load.prepass_rays.total()},
            {"render_seconds", render_s}, {"samples", samples}, {"samples_per_second", per_second(samples)},
            {"closest_hit_rays", rays.closest}, {"shadow_rays", rays.shadow},
            {"rays_per_second", per_second(double(rays.total()))},
            {"rays_per_sample", samples > 0 ? double(rays.total()) / samples : 0.0}, {"peak_memory_mib", peak_mib()},
            {"texture_files", t.files}, {"texture_tiles", t.tiles}, {"texture_mib_read", double(t.bytes_read) / (1 << 20)}};
  }
  std::string text() const {
    std::string prepass;
    if (load.prepass_rays.total() > 0)
      prepass = format(" (%llu rays)", static_cast<unsigned long long>(load.prepass_rays.total()));
    return format("load %.3fs (parse %.3fs, build %.3fs, BVH %.3fs, pre-pass %.3fs%s), render %.3fs, %.0f samples "
                  "(%.0f samples/s), %llu closest-hit and %llu shadow rays (%.0f rays/s, %.2f a sample), "
                  "peak memory %.1f MiB",
                  load_s, load.parse, load.build, load.bvh, load.prepass, prepass.c_str(), render_s, samples,
                  per_second(samples), static_cast<unsigned long long>(rays.closest),
                  static_cast<unsigned long long>(rays.shadow), per_second(double(rays.total())),
                  samples > 0 ? double(rays.total()) / samples : 0.0, peak_mib());
  }
};

// Every output option is checked before any scene loads, not found wrong after a long render.
void check_output_options(const std::vector<std::string>& formats, const std::string& display,
                          const std::string& view, const ColorManager& colors) {
  if (formats.empty()) throw UsageError("--format needs a list of image formats, e.g. exr,png");
  bool display_image = false;
  try {
    for (const auto& f : formats) {
      check_output_format(f);
      display_image = display_image || !is_linear_format("image." + f);
    }
    if (display_image || !display.empty() || !view.empty()) colors.check_display_view(display, view);
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
}

}  // namespace

int render(int argc, char** argv) {
  Args args(argc, argv, 2);
  const fs::path outdir = args.value("--output", "-o").value_or("out");
  const BuildOverrides overrides = parse_overrides(args);
  const auto threads_arg = args.value("--threads");
  const int threads = threads_arg ? parse_int("--threads", *threads_arg, 1, 1024) : 0;
  const SceneReadOptions read = parse_read_options(args);
  const auto plugin_paths = args.values("--plugin-path");
  const std::string display = args.value("--display").value_or("");
  const std::string view = args.value("--view").value_or("");
  const auto formats = split(args.value("--format").value_or("exr,png"), ',');
  const bool quiet = log_level() == LogLevel::Quiet;
  const bool resume = args.flag("--resume");
  const bool texture_stats = args.flag("--texture-stats");
  const bool stats = args.flag("--stats");
  std::optional<int> time_limit;
  if (auto v = args.value("--time-limit")) time_limit = parse_int("--time-limit", *v, 1, 100'000'000);
  if (auto v = args.value("--texture-cache-mb"))
    TextureSystem::shared().set_max_memory_mb(parse_int("--texture-cache-mb", *v, 1, 1 << 20));
  const Part part = parse_part(args.value("--tile"), args.value("--spp-range"));
  const auto paths = args.positional();
  if (paths.empty()) throw UsageError("render needs a scene file or folder");

  std::optional<tbb::global_control> limit;
  if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, size_t(threads));

  Registry& reg = registry(plugin_paths);
  for (const auto& e : reg.load_errors()) log_warning("glint: warning: plugin " + e);
  const ColorManager colors;
  log_info("glint: colour: " + colors.description());
  check_output_options(formats, display, view, colors);
  check_integrator_choice(read, reg);

  const auto jobs = collect_jobs(paths, outdir);
  if (jobs.empty()) throw UsageError("no scene files (*.json, *.pov, *.gltf/*.glb with a camera) found");
  std::vector<std::pair<fs::path, std::string>> failures;
  const auto progress_mode = quiet                      ? Progress::Mode::Off
                             : isatty(STDERR_FILENO) ? Progress::Mode::Terminal
                                                     : Progress::Mode::Lines;

  // What decides the image besides the files: the command line's overrides.
  std::string settings = describe_read_options(read);
  if (overrides.spp) settings += "--spp " + std::to_string(*overrides.spp) + " ";
  if (overrides.width) settings += "--resolution " + std::to_string(*overrides.width) + "x" + std::to_string(*overrides.height) + " ";
  if (overrides.seed) settings += "--seed " + std::to_string(*overrides.seed) + " ";
  size_t skipped = 0, finished = 0;
  const StopOnSignal stop;

  for (const auto& job : jobs) {
    if (stop.requested()) break;
    const auto start = Clock::now();
    std::vector<fs::path> outputs;
    for (const auto& format : part.partial() ? std::vector<std::string>{"exr"} : formats)
      outputs.push_back(fs::path(job.output_stem.string() + part.suffix() + "." + format));
    const fs::path interrupted(job.output_stem.string() + part.suffix() + ".interrupted.exr");
    if (resume && up_to_date(outputs, settings)) {
      ++skipped;
      log_info("glint: " + job.scene.string() + ": up to date, skipped");
      continue;
    }
    try {
      const auto secs = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
      std::vector<std::string> warnings;
      auto scene = load_scene(job.scene, reg, read, overrides, &warnings);
      for (const auto& w : warnings) log_warning(printable(w));
      const auto loaded = Clock::now();
      const FilmRegion region = part.region(scene->film);
      const double samples = double(region.width()) * region.height() * (region.sample_end - region.sample_begin);
      InterruptedRender earlier{Film(scene->film, region), {}};
      std::string why_not;
      if (resume) {
        if (auto saved = load_interrupted(interrupted, scene->hash, scene->film.seed, region, settings, why_not)) {
          earlier = std::move(*saved);
          log_info("glint: " + job.scene.string() + ": going on from " + interrupted.string());
        } else if (!why_not.empty()) {
          log_warning("glint: " + job.scene.string() + ": warning: not going on from " + printable(interrupted.string()) +
                      " (" + printable(why_not) + "); rendering it all");
        }
      }
      Film& film = earlier.film;
      std::vector<uint8_t>& tiles = earlier.tiles;
      Progress progress(job.scene.string(), progress_mode, samples);
      RenderOptions options;
      options.progress = [&](double f) { progress.update(f); };
      options.tiles = &tiles;
      bool timed_out = false;
      RayCounts rays;
      {
        const RenderWatch watch(stop, time_limit);
        options.cancel = &watch.cancel();
        const RayCounts before = ray_counts();
        render_into(*scene, film, options);
        rays = ray_counts() - before;
        timed_out = watch.timed_out();
      }
      progress.finish();
      if (const auto nan = film.nonfinite_summary(); !nan.empty())
        log_warning(job.scene.string() + ": warning: " + nan);
      const auto rendered = Clock::now();
      fs::create_directories(job.output_stem.parent_path());
      std::string inputs;
      for (const auto& input : scene->inputs) inputs += fs::absolute(input).string() + "\n";
      Metadata metadata{{"glint:scene_hash", scene->hash}, {"glint:inputs", inputs}, {"glint:settings", settings},
                        {"glint:version", version_string()}, {"glint:seed", std::to_string(scene->film.seed)}};
      const size_t tiles_done = size_t(std::count(tiles.begin(), tiles.end(), uint8_t(1)));
      const int sig = stop.signal_number();
      if ((sig || timed_out) && (tiles.empty() || tiles_done < tiles.size())) {
        std::string saved = "nothing saved: integrator \"" + scene->integrator().name() + "\" cannot go on later";
        if (!tiles.empty() && tiles_done == 0) saved = "no tile had finished, nothing saved";
        if (tiles_done > 0) {
          save_interrupted(interrupted, {scene->hash, scene->film.seed, part.label(), std::move(film)}, tiles, metadata);
          saved = "saved " + std::to_string(tiles_done) + " of " + std::to_string(tiles.size()) + " tiles to " +
                  interrupted.string() + "; the same command with --resume goes on from there";
        }
        if (sig) {
          log_warning("glint: " + job.scene.string() + ": interrupted by " + StopOnSignal::name(sig) + "; " +
                      printable(saved));
          break;
        }
        // Over its time: this scene failed, the batch goes on.
        throw std::runtime_error("stopped at its --time-limit of " + std::to_string(*time_limit) + " s; " + saved);
      }
      const RenderStats render_stats{secs(start, loaded), secs(loaded, rendered), samples, scene->load_times, rays};
      if (stats) metadata.emplace_back("glint:stats", render_stats.json().dump());
      std::string written;
      for (const auto& out : outputs) {
        if (part.partial()) write_film_part({scene->hash, scene->film.seed, part.label(), std::move(film)}, out, metadata);
        else write_film(film, out, colors, display, view, metadata);
        written += (written.empty() ? "" : ", ") + out.string();
      }
      std::error_code no_file;
      fs::remove(interrupted, no_file);  // finished: what it saved is in the outputs now
      ++finished;
      const bool verbose = log_level() == LogLevel::Verbose;
      if (stats || verbose)
        (stats ? log_warning : log_detail)(format("glint: stats: %s, write %.3fs", render_stats.text().c_str(),
                                                  secs(rendered, Clock::now())));
      log_info(format("glint: %s -> %s (%dx%d, %d spp, %s; load %.2fs, render %.2fs)", job.scene.c_str(),
                      written.c_str(), scene->film.width, scene->film.height, scene->film.spp,
                      scene->integrator().name().c_str(), secs(start, loaded), secs(loaded, rendered)));
      if (texture_stats || verbose) {
        const TextureStats t = TextureSystem::shared().stats();
        (texture_stats ? log_warning : log_detail)(
            format("glint: textures: %d files, %d tiles, %.1f MiB read, cache %.2f MiB in use (limit %.0f MiB)", t.files,
                   t.tiles, double(t.bytes_read) / (1024.0 * 1024.0), t.memory_mb, t.max_memory_mb));
      }
    } catch (const std::exception& e) {
      std::string message = printable(describe(e));
      if (!dynamic_cast<const SceneError*>(&e)) message = printable(job.scene.string()) + ": " + message;
      log_error("glint: error: " + message);
      failures.emplace_back(job.scene, message);
    }
  }

  if (jobs.size() > 1 || !failures.empty()) {
    std::string summary = format("glint: rendered %zu of %zu scenes", finished, jobs.size());
    if (skipped) summary += format(" (%zu up to date)", skipped);
    if (!failures.empty()) summary += "; failed:";
    for (const auto& [scene, why] : failures) summary += "\n  " + why;
    (failures.empty() ? log_info : log_error)(summary);
  }
  // Stopped by a signal: the shell's convention, 128 + its number (130 for SIGINT, 143 SIGTERM).
  if (const int sig = stop.signal_number()) {
    log_warning(std::string("glint: stopped by ") + StopOnSignal::name(sig));
    return 128 + sig;
  }
  return failures.empty() ? kExitOk : kExitFailed;
}

}  // namespace glint::cli
