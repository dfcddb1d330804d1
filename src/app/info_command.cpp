// glint info: what a scene holds, without rendering it.
#include "cli.h"

#include "glint/accel.h"
#include "glint/builder.h"
#include "glint/scene.h"

#include <cstdio>

namespace glint::cli {

namespace {
std::string vec(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%g, %g, %g)", v.x, v.y, v.z);
  return buf;
}
}  // namespace

int info(int argc, char** argv) {
  Args args(argc, argv, 2);
  const auto assignments = args.values("--set");
  const auto plugin_paths = args.values("--plugin-path");
  const auto paths = args.positional();
  if (paths.size() != 1) throw UsageError("info needs one scene file");
  Registry& reg = registry(plugin_paths);
  std::vector<std::string> warnings;
  auto scene = load_scene(paths[0], reg, assignments, {}, &warnings);
  for (const auto& w : warnings) std::printf("%s\n", w.c_str());

  const auto& f = scene->film;
  std::printf("scene: %s\n", scene->source.c_str());
  std::printf("film: %dx%d, %d spp, seed %llu\n", f.width, f.height, f.spp, (unsigned long long)scene->seed);
  std::printf("integrator: %s\n", scene->integrator().name().c_str());
  std::printf("camera: at %s\n", vec(scene->camera().position()).c_str());
  std::printf("materials: %zu named\n", scene->materials.size());
  for (const auto& [name, m] : scene->materials) std::printf("  %s\n", name.c_str());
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
    std::printf("  %s at %s\n", l->is_delta() ? "delta light" : "area light", vec(l->position()).c_str());
  const Bounds3 b = scene->bounds();
  std::printf("bounds: %s - %s\n", vec(b.lo).c_str(), vec(b.hi).c_str());
  std::printf("triangles: %zu\n", triangles);
  std::printf("acceleration: %s\n", embree_description().c_str());
  return kExitOk;
}

}  // namespace glint::cli
