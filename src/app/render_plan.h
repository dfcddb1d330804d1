// What a render command does to each scene: the scene files a command line names, the part of
// each image it renders (--tile, --spp-range), and whether its outputs are up to date (--resume).
#pragma once

#include "glint/contract/plugin.h"
#include "glint/frontend/builder.h"
#include "glint/render/film.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace glint::cli {

struct Job {
  std::filesystem::path scene;
  std::filesystem::path output_stem;  // OUTDIR/<path relative to the folder given, without extension>
};

// Every scene file named, and every *.json under a folder named (sorted), with its output stem.
std::vector<Job> collect_jobs(const std::vector<std::string>& paths, const std::filesystem::path& outdir);

// What one render command covers of each scene's image: a tile of rows, a range of samples.
struct Part {
  int tile = -1, tiles = 0;                // --tile I/N
  int sample_begin = -1, sample_end = -1;  // --spp-range A:B
  bool partial() const { return tiles > 0 || sample_begin >= 0; }
  std::string suffix() const;  // ".tile-I-of-N", ".spp-A-B"
  std::string label() const;   // "tile I/N", "samples A-B"
  FilmRegion region(const FilmSettings& film) const;
  std::vector<std::string> args() const;  // the glint render options that render this part
};

Part parse_part(const std::optional<std::string>& tile, const std::optional<std::string>& range);
// How a farm splits one scene: N tiles of rows, or N passes over its spp samples (at most one a
// sample); the whole image when neither is asked for.
std::vector<Part> split_parts(int tiles, int passes, int spp);

class Args;
// --spp, --seed and --resolution: what a command line overrides of every scene's film.
BuildOverrides parse_overrides(Args& args);
// --integrator NAME, --set KEY=VALUE (repeatable), --pov-include DIR (repeatable), --pov-lenient.
SceneReadOptions parse_read_options(Args& args);
// A UsageError when --integrator names no loaded integrator plugin.
void check_integrator_choice(const SceneReadOptions& options, const Registry& registry);
// The read options as command-line text, for the settings an output records.
std::string describe_read_options(const SceneReadOptions& options);

// A scene's outputs are up to date when each exists and is newer than every file the render that
// wrote it read (listed in its glint:inputs), and was written with the same settings by this build.
bool up_to_date(const std::vector<std::filesystem::path>& outputs, const std::string& settings);

}  // namespace glint::cli
