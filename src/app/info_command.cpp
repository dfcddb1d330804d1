// glint info: what a scene holds, without rendering it.
#include "cli.h"
#include "render_plan.h"

#include "glint/frontend/builder.h"
#include "glint/frontend/gltf_scene.h"
#include "glint/frontend/resolve.h"
#include "glint/render/accel.h"
#include "glint/render/image_io.h"
#include "glint/render/scene.h"
#include "glint/render/signature.h"

#include <cmath>
#include <cstdio>
#include <set>

namespace glint::cli {

namespace {
std::string vec(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%g, %g, %g)", v.x, v.y, v.z);
  return buf;
}
// Size, channels and per-channel statistics of an image.
int image_info(const std::string& path) {
  const Image image = read_image(path);
  std::printf("image: %s\nsize: %dx%d\nchannels: %d\n", path.c_str(), image.width, image.height, image.channels);
  const size_t pixels = size_t(image.width) * image.height;
  for (int c = 0; c < image.channels; ++c) {
    double lo = INFINITY, hi = -INFINITY, sum = 0;
    for (size_t i = 0; i < pixels; ++i) {
      const double v = image.pixels[i * image.channels + c];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      sum += v;
    }
    const std::string name = c < int(image.channel_names.size()) ? image.channel_names[c] : std::to_string(c);
    std::printf("  %-10s min %.9g mean %.9g max %.9g\n", name.c_str(), lo, sum / pixels, hi);
  }
  return kExitOk;
}

// One scene as data: the resolved film, integrator, signature, parts, inputs, and where `glint
// render` with the same options writes it. A scene that fails to build carries its error.
Json scene_json(const Job& job, Registry& reg, const SceneReadOptions& read,
                const BuildOverrides& overrides, int tiles, int passes, bool resolve, bool geometry) {
  Json out = {{"scene", job.scene.string()}, {"output_stem", job.output_stem.string()}};
  try {
    std::vector<std::string> warnings;
    auto scene = load_scene(job.scene, reg, read, overrides, &warnings);
    const FilmSettings& f = scene->film;
    const TransportSignature sig = transport_signature(*scene);
    Json features = Json::array();
    for (unsigned bit = 1; bit; bit <<= 1)
      if (sig.features & bit) features.push_back(transport_feature_name(bit));
    out["warnings"] = warnings;
    out["film"] = {{"width", f.width}, {"height", f.height}, {"spp", f.spp}, {"seed", f.seed},
                   {"aov_depth", f.aov_depth}, {"aov_normal", f.aov_normal}, {"aov_albedo", f.aov_albedo}};
    out["integrator"] = scene->integrator().plugin_name();
    out["signature"] = {{"paths", sig.paths}, {"features", features}};
    out["camera"] = scene->camera().plugin_name();
    out["hash"] = scene->hash;
    Json inputs = Json::array();
    for (const auto& i : scene->inputs) inputs.push_back(i.string());
    out["inputs"] = inputs;
    out["parts"] = Json::array();
    for (const Part& part : split_parts(tiles, passes, f.spp))
      out["parts"].push_back({{"args", part.args()}, {"suffix", part.suffix()},
                              {"file", job.output_stem.string() + part.suffix() + ".exr"}});
    if (geometry) {  // one entry per top-level shape: its triangles, or null
      out["geometry"] = Json::array();
      for (const auto& shape : scene->shapes()) out["geometry"].push_back(shape->geometry_json());
    }
    if (resolve) out["resolved"] = resolve_scene(read_scene_file(job.scene, read).description, reg, overrides);
  } catch (const std::exception& e) {
    out["error"] = describe(e);
  }
  return out;
}

// glint info --json PATH...: files and folders found as `glint render` finds them.
int info_json(Args& args) {
  const SceneReadOptions read = parse_read_options(args);
  const auto plugin_paths = args.values("--plugin-path");
  const std::filesystem::path outdir = args.value("--output", "-o").value_or("out");
  const BuildOverrides overrides = parse_overrides(args);
  const auto tiles_arg = args.value("--tiles"), passes_arg = args.value("--passes");
  const int tiles = tiles_arg ? parse_int("--tiles", *tiles_arg, 1, 32768) : 0;
  const int passes = passes_arg ? parse_int("--passes", *passes_arg, 1, 1 << 20) : 0;
  if (tiles && passes) throw UsageError("--tiles and --passes split a scene two ways; give one");
  const bool resolve = args.flag("--resolve"), geometry = args.flag("--geometry");
  const auto paths = args.positional();
  if (paths.empty()) throw UsageError("info --json needs scene files or folders");
  Registry& reg = registry(plugin_paths);
  Json scenes = Json::array();
  for (const Job& job : collect_jobs(paths, outdir))
    scenes.push_back(scene_json(job, reg, read, overrides, tiles, passes, resolve, geometry));
  std::printf("%s\n", Json{{"scenes", scenes}}.dump(1).c_str());
  return kExitOk;
}

}  // namespace

int info(int argc, char** argv) {
  Args args(argc, argv, 2);
  if (args.flag("--json")) return info_json(args);
  const SceneReadOptions read = parse_read_options(args);
  const auto plugin_paths = args.values("--plugin-path");
  const auto paths = args.positional();
  if (paths.size() != 1) throw UsageError("info needs one scene or image file");
  const std::filesystem::path path(paths[0]);
  if (path.extension() != ".json" && !is_gltf_path(path) && !is_pov_path(path)) return image_info(paths[0]);
  Registry& reg = registry(plugin_paths);
  std::vector<std::string> warnings;
  auto scene = load_scene(paths[0], reg, read, {}, &warnings);
  for (const auto& w : warnings) std::printf("%s\n", printable(w).c_str());

  const auto& f = scene->film;
  std::printf("scene: %s\n", scene->source.c_str());
  std::printf("film: %dx%d, %d spp, seed %llu\n", f.width, f.height, f.spp, (unsigned long long)f.seed);
  std::printf("integrator: %s\n", scene->integrator().plugin_name().c_str());
  std::printf("signature: %s\n", transport_signature(*scene).describe().c_str());
  std::printf("camera: %s at %s\n", scene->camera().plugin_name().c_str(), vec(scene->camera().position()).c_str());
  std::printf("materials: %zu named\n", scene->materials.size());
  for (const auto& [name, m] : scene->materials) std::printf("  %s: %s\n", name.c_str(), m->plugin_name().c_str());
  size_t triangles = 0;
  std::printf("shapes: %zu\n", scene->shapes().size());
  for (const auto& s : scene->shapes()) {
    const Bounds3 b = s->bounds();
    std::printf("  %s%s%s, bounds %s - %s\n", s->name().empty() ? "" : s->name().c_str(),
                s->name().empty() ? "" : ": ", s->summary().c_str(), vec(b.lo).c_str(), vec(b.hi).c_str());
    triangles += s->triangle_count();
  }
  std::printf("lights: %zu\n", scene->lights().size());
  for (const auto& l : scene->lights())
    std::printf("  %s (%s) at %s\n", l->plugin_name().c_str(), l->is_delta() ? "delta" : "area",
                vec(l->position()).c_str());
  const Bounds3 b = scene->bounds();
  std::printf("bounds: %s - %s\n", vec(b.lo).c_str(), vec(b.hi).c_str());
  std::printf("triangles: %zu\n", triangles);
  std::printf("acceleration: %s\n", embree_description().c_str());
  std::printf("plugins used:\n");
  std::vector<const Object*> used{&scene->camera(), &scene->integrator()};
  for (const auto& s : scene->shapes()) used.push_back(s.get());
  for (const auto& l : scene->lights()) used.push_back(l.get());
  for (const auto& [name, m] : scene->materials) used.push_back(m.get());
  std::set<std::pair<std::string, std::string>> seen;
  for (const Object* o : used)
    if (seen.insert({o->plugin_name(), o->plugin_library()}).second)
      std::printf("  %-12s %s\n", o->plugin_name().c_str(), o->plugin_library().c_str());
  return kExitOk;
}

}  // namespace glint::cli
