// Bicubic Bezier patches (POV-Ray's bicubic_patch), tessellated into a triangle mesh.
//
// Why tessellate rather than intersect the patches directly (Bezier clipping, Newton on the
// bicubic): Embree then answers every ray query natively, which is the project's rule, and the
// error is bounded, not guessed. Over a parameter step h the distance between a cubic and its
// chord is at most h^2/8 max|P''|, and a Bezier's second derivative is bounded by 6 times the
// largest second difference of its control net (9 times the mixed one for d2P/dudv). Each patch
// gets the fewest steps that keep this bound under tolerance_pixels times the camera's pixel
// footprint at the patch (the smallest footprint of the point of its bounds nearest the camera
// and of their corners), so the triangles are within that many pixels of the true surface and
// the step count grows as sqrt(1 / tolerance). Without a footprint (the camera inside the
// bounds, or no camera) the tolerance is a thousandth of the patch's size.
//
// Watertight: patches that share a boundary curve take the same number of steps along it (no
// stitching needed), and boundary vertices are evaluated from the shared curve in one canonical
// direction, so both sides get the same bits. Tessellation happens after the transform: the
// transformed control net is the net of the transformed surface, and the bound is in world units.
//
// A "file" holds {"vertices": [[x, y, z], ...], "patches": [[16 indices from 0], ...]} (any
// other keys, such as a provenance note, are ignored), in JSON syntax; name it anything but .json so
// that a folder render does not take it for a scene; see scenes/assets/teapot.patches.
#include "bezier_tessellation.h"
#include "glint/contract/build_context.h"
#include "glint/contract/plugin.h"
#include "glint/kits/geometry/triangle_mesh.h"

#include <cstdio>
#include <filesystem>

namespace glint {
namespace {

constexpr int kMaxSteps = 256;
constexpr size_t kMaxTriangles = size_t(1) << 26;

std::vector<bezier::Patch> inline_patches(const Params& p) {
  const auto v = p.get_floats("points");
  if (v.empty() || v.size() % 48)
    p.fail("points", "must hold 16 control points (x, y, z) per patch, a multiple of 48 numbers (" +
                         std::to_string(v.size()) + " numbers)");
  std::vector<bezier::Patch> patches(v.size() / 48);
  for (size_t i = 0; i < v.size(); i += 3) patches[i / 48].points[(i % 48) / 3] = Vec3(v[i], v[i + 1], v[i + 2]);
  return patches;
}

std::vector<bezier::Patch> file_patches(const Params& p) {
  const std::filesystem::path path = p.get_path("file");
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) p.fail("file", path.string() + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec)) p.fail("file", path.string() + ": not a regular file");
  const auto doc = Document::parse_file(path);  // syntax errors name the patch file and line
  const Json& root = doc->root();
  auto fail = [&](const Json& at, const std::string& message) { throw SceneError(doc->location(at), message); };
  if (!root.is_object() || !root.contains("vertices") || !root.contains("patches"))
    fail(root, "a patch file is an object with \"vertices\" ([x, y, z] each) and \"patches\" (16 indices each)");
  const Json &vertices = root["vertices"], &indices = root["patches"];
  if (!vertices.is_array()) fail(vertices, "\"vertices\" must be an array of [x, y, z]");
  if (!indices.is_array() || indices.empty()) fail(indices, "\"patches\" must be a non-empty array");
  std::vector<Vec3> points;
  for (const Json& v : vertices) {
    if (!v.is_array() || v.size() != 3) fail(v, "a vertex must be [x, y, z]");
    Vec3 q;
    for (int k = 0; k < 3; ++k) {
      if (!v[size_t(k)].is_number()) fail(v[size_t(k)], "a vertex coordinate must be a number, not " + v[size_t(k)].dump());
      q[k] = v[size_t(k)].get<double>();
    }
    points.push_back(q);
  }
  std::vector<bezier::Patch> patches;
  for (const Json& patch : indices) {
    if (!patch.is_array() || patch.size() != 16) fail(patch, "a patch must list 16 vertex indices");
    bezier::Patch b;
    for (size_t k = 0; k < 16; ++k) {
      const Json& i = patch[k];
      if (!i.is_number_integer() || i.get<int64_t>() < 0 || i.get<int64_t>() >= int64_t(points.size()))
        fail(i, "patch index " + i.dump() + " is not a vertex (there are " + std::to_string(points.size()) + ")");
      b.points[k] = points[size_t(i.get<int64_t>())];
    }
    patches.push_back(b);
  }
  return patches;
}

// The world width of tolerance_pixels pixels at the patch, or a fixed share of its size.
double patch_tolerance(const bezier::Patch& patch, const Camera* camera, double pixels) {
  Bounds3 b;
  for (const Vec3& q : patch.points) b.extend(q);
  if (camera) {
    const Vec3 eye = camera->position();
    double footprint = camera->pixel_footprint(glm::clamp(eye, b.lo, b.hi));
    for (int c = 0; c < 8; ++c) footprint = std::min(footprint, camera->pixel_footprint(b.corner(c)));
    if (footprint > 0 && std::isfinite(footprint)) return pixels * footprint;
  }
  const double size = glm::length(b.hi - b.lo);
  return size > 0 ? 1e-3 * size : 1.0;
}

std::unique_ptr<Shape> make_bezier_patch(const Params& p) {
  if (p.has("file") == p.has("points"))
    p.fail(p.has("file") ? "points" : "file", "give either \"points\" (16 x, y, z per patch) or a patch \"file\"");
  const char* source = p.has("file") ? "file" : "points";
  std::vector<bezier::Patch> patches = p.has("file") ? file_patches(p) : inline_patches(p);
  const Transform to_world = p.get_transform("transform");
  for (size_t i = 0; i < patches.size(); ++i)
    for (Vec3& q : patches[i].points) {
      q = to_world.point(q);
      if (!is_finite(q) || max_component(glm::abs(q)) > kMaxCoordinate)
        p.fail(source, "patch " + std::to_string(i) + " has a control point that is not finite or lies beyond " +
                             kMaxCoordinateText);
    }

  std::vector<bezier::Steps> steps(patches.size());
  std::vector<double> tolerance(patches.size(), 0.0);
  if (p.has("subdivisions")) {
    const int n = p.get_int("subdivisions");
    for (auto& s : steps) s = {n, n};
  } else {
    const Camera* camera = p.context() ? p.context()->camera() : nullptr;
    const double pixels = p.get_float("tolerance_pixels");
    for (size_t i = 0; i < patches.size(); ++i) {
      tolerance[i] = patch_tolerance(patches[i], camera, pixels);
      steps[i] = bezier::steps_for_tolerance(bezier::curvature_bound(patches[i]), tolerance[i], kMaxSteps);
    }
    bezier::match_shared_edges(patches, steps);
    size_t coarse = 0;
    for (size_t i = 0; i < patches.size(); ++i)
      coarse += bezier::chord_error_bound(bezier::curvature_bound(patches[i]), steps[i].u, steps[i].v) > tolerance[i];
    if (coarse && p.context())
      p.context()->warn(p.location(source), std::to_string(coarse) + " patches would need more than " +
                                                std::to_string(kMaxSteps) + " steps to meet tolerance_pixels");
  }
  size_t triangles = 0;
  int fewest = kMaxSteps, most = 1;
  for (const auto& s : steps) {
    triangles += 2 * size_t(s.u) * size_t(s.v);
    fewest = std::min({fewest, s.u, s.v});
    most = std::max({most, s.u, s.v});
  }
  if (triangles > kMaxTriangles)
    p.fail(source, "the patches would tessellate into " + std::to_string(triangles) +
                       " triangles (at most 2^26); raise tolerance_pixels or lower subdivisions");
  char label[96];
  std::snprintf(label, sizeof label, "bezier_patch, %zu patches, %d to %d steps", patches.size(), fewest, most);
  return std::make_unique<TriangleMesh>(bezier::tessellate(patches, steps), Transform(), p, source, false, label);
}

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(
      Schema{"shape", "bezier_patch",
             "Bicubic Bezier patches (POV-Ray's bicubic_patch), tessellated within a tolerance in pixels.",
             {
                 {"points", ParamType::Floats, Default::none(),
                  "16 control points (x y z) per patch, row by row as POV-Ray's bicubic_patch lists them"},
                 {"file", ParamType::Path, Default::none(),
                  "JSON patch file: {\"vertices\": [[x, y, z], ...], \"patches\": [[16 indices from 0], ...]}"},
                 {"tolerance_pixels", ParamType::Float, 0.5,
                  "Largest distance from the triangles to the surface, in pixels at the patch", Range::positive()},
                 {"subdivisions", ParamType::Int, Default::none(),
                  "Steps per patch in u and in v, instead of the tolerance", Range::closed(1, 256)},
             }},
      [](const Params& p) { return make_bezier_patch(p); });
}
