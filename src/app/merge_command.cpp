// glint merge: partial renders (--tile, --spp-range) of one scene into the whole image, bit for
// bit what a single render gives.
#include "cli.h"
#include "log.h"

#include "glint/render/color.h"
#include "glint/render/film_parts.h"
#include "glint/render/image_io.h"

#include <cstdio>
#include <sstream>

namespace glint::cli {

int merge(int argc, char** argv) {
  Args args(argc, argv, 2);
  const auto output = args.value("--output", "-o");
  const std::string formats = args.value("--format").value_or("exr,png");
  const std::string display = args.value("--display").value_or("");
  const std::string view = args.value("--view").value_or("");
  const auto parts = args.positional();
  if (!output) throw UsageError("merge needs -o OUT (a file, or a stem for --format)");
  if (parts.empty()) throw UsageError("merge needs the parts to merge");
  std::vector<std::filesystem::path> paths(parts.begin(), parts.end());
  const Film film = merge_film_parts(paths);  // first: it names a part it cannot read
  // Two builds may sample differently: their parts would add up to an image neither renders.
  const std::string version = read_image_attribute(paths.front(), "glint:version");
  for (const auto& p : paths)
    if (const std::string v = read_image_attribute(p, "glint:version"); v != version)
      throw std::runtime_error("the parts come from different glint builds: " + paths.front().string() + " from " +
                               (version.empty() ? "an unnamed build" : version) + ", " + p.string() + " from " +
                               (v.empty() ? "an unnamed build" : v) + "; render them again with one build");
  const ColorManager colors;
  std::vector<std::filesystem::path> outputs;
  if (std::filesystem::path(*output).has_extension()) outputs.emplace_back(*output);
  else
    for (std::stringstream list(formats); !list.eof();) {
      std::string f;
      std::getline(list, f, ',');
      if (!f.empty()) outputs.emplace_back(*output + "." + f);
    }
  for (const auto& out : outputs)
    for (const auto& p : paths) {
      std::error_code ec;
      if (std::filesystem::weakly_canonical(out, ec) == std::filesystem::weakly_canonical(p, ec))
        throw UsageError("the output " + out.string() + " is one of the parts to merge; name another");
    }
  for (const auto& out : outputs) {
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
    write_film(film, out, colors, display, view, {{"glint:version", version_string()}});
    log_info(format("glint: merged %zu parts -> %s", parts.size(), out.c_str()));
  }
  return kExitOk;
}

}  // namespace glint::cli
