// Subdivision surfaces through OpenSubdiv: a control cage (Catmull-Clark or Loop) is refined
// uniformly to a level chosen from its size on screen, and the finest vertices are projected to
// the limit surface, whose exact first derivatives give the shading normals.
#include "glint/contract/build_context.h"
#include "glint/contract/plugin.h"
#include "glint/kits/geometry/triangle_mesh.h"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

namespace glint {
namespace {

namespace osd = OpenSubdiv;
using Descriptor = osd::Far::TopologyDescriptor;
using Refiner = osd::Far::TopologyRefiner;

constexpr int kMaxLevel = 8;
constexpr int kLevelWithoutCamera = 3;
constexpr size_t kMaxTriangles = 8'000'000;

// The control cage in object space, in OpenSubdiv's terms.
struct Cage {
  std::vector<Vec3> positions;
  std::vector<int> face_counts, face_indices;
  std::vector<int> crease_vertices, corner_vertices;  // pairs, singles
  std::vector<float> crease_sharpness, corner_sharpness;
  const char* source = "positions";  // the parameters that errors about vertices and faces name
  const char* faces = "face_indices";
};

// What PrimvarRefiner interpolates: a point, in double.
struct Point {
  Vec3 p{0.0};
  void Clear() { p = Vec3(0.0); }
  void AddWithWeight(const Point& src, double weight) { p += weight * src.p; }
};

std::string with_commas(size_t n) {
  std::string s = std::to_string(n);
  for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(size_t(i), ",");
  return s;
}

// OpenSubdiv reports problems through global callbacks; a build keeps the last message.
thread_local std::string osd_message;
void on_osd_error(osd::Far::ErrorType, const char* message) { osd_message = message; }
void on_osd_warning(const char* message) { osd_message = message; }

// glTF meshes repeat vertices along uv and normal seams: the cage welds exact duplicates, or
// every seam would subdivide as an open boundary.
Cage cage_from_gltf(const MeshData& mesh) {
  Cage cage;
  cage.source = cage.faces = "file";
  std::map<std::array<double, 3>, int> index_of;
  std::vector<int> remap(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const Vec3& v = mesh.positions[i];
    const auto [it, added] = index_of.try_emplace({v.x, v.y, v.z}, int(cage.positions.size()));
    if (added) cage.positions.push_back(v);
    remap[i] = it->second;
  }
  for (uint32_t i : mesh.indices) cage.face_indices.push_back(remap[i]);
  cage.face_counts.assign(mesh.indices.size() / 3, 3);
  return cage;
}

Cage cage_from_arrays(const Params& p) {
  Cage cage;
  const auto pos = p.get_floats("positions");
  if (pos.size() % 3 || pos.size() < 9)
    p.fail("positions", "must hold x, y, z for at least three vertices (" + std::to_string(pos.size()) + " numbers)");
  for (size_t i = 0; i < pos.size(); i += 3) cage.positions.emplace_back(pos[i], pos[i + 1], pos[i + 2]);
  if (p.has("indices") == p.has("face_indices"))
    p.fail(p.has("indices") ? "face_indices" : "positions",
           "give either \"indices\" (triangles) or \"face_counts\" and \"face_indices\"");
  const char* indices_key = cage.faces = p.has("indices") ? "indices" : "face_indices";
  for (int64_t i : p.get_ints(indices_key)) {
    if (size_t(i) >= cage.positions.size())
      p.fail(indices_key, "index " + std::to_string(i) + " is out of range (the cage has " +
                              std::to_string(cage.positions.size()) + " vertices)");
    cage.face_indices.push_back(int(i));
  }
  if (p.has("indices")) {
    if (p.has("face_counts")) p.fail("face_counts", "goes with \"face_indices\", not with \"indices\"");
    if (cage.face_indices.size() % 3) p.fail("indices", "must hold three indices per triangle");
    cage.face_counts.assign(cage.face_indices.size() / 3, 3);
    return cage;
  }
  if (!p.has("face_counts")) p.fail("face_indices", "needs \"face_counts\", the number of vertices of each face");
  size_t total = 0;
  for (int64_t n : p.get_ints("face_counts")) {
    if (n < 3)
      p.fail("face_counts", "face " + std::to_string(cage.face_counts.size()) + " has " + std::to_string(n) +
                                " vertices; a face needs at least 3");
    cage.face_counts.push_back(int(n));
    total += size_t(n);
  }
  if (total != cage.face_indices.size())
    p.fail("face_counts", "adds up to " + std::to_string(total) + " face vertices, but \"face_indices\" holds " +
                              std::to_string(cage.face_indices.size()));
  return cage;
}

// Each face's vertices are distinct, a Loop cage is all triangles; returns the cage's edges.
std::set<std::pair<int, int>> check_faces(const Cage& cage, bool loop, const Params& p) {
  std::set<std::pair<int, int>> edges;
  size_t first = 0;
  for (size_t f = 0; f < cage.face_counts.size(); ++f) {
    const int n = cage.face_counts[f];
    if (loop && n != 3)
      p.fail("scheme", "\"loop\" subdivides triangles only, and face " + std::to_string(f) + " has " +
                           std::to_string(n) + " vertices");
    for (int i = 0; i < n; ++i) {
      const int a = cage.face_indices[first + i], b = cage.face_indices[first + (i + 1) % n];
      for (int j = 0; j < i; ++j)
        if (cage.face_indices[first + j] == a)
          p.fail(cage.faces, "face " + std::to_string(f) + " uses vertex " + std::to_string(a) + " twice");
      edges.insert({std::min(a, b), std::max(a, b)});
    }
    first += size_t(n);
  }
  return edges;
}

// "creases": v0, v1, sharpness triples on cage edges; "corners": vertex, sharpness pairs.
void read_sharpness(Cage& cage, const std::set<std::pair<int, int>>& edges, const Params& p) {
  const auto vertex = [&](const char* key, double v) {
    if (v != std::floor(v) || v >= double(cage.positions.size())) {
      char text[64];
      std::snprintf(text, sizeof text, "%g", v);
      p.fail(key, std::string("vertex ") + text + " is not a vertex of the cage (it has " +
                      std::to_string(cage.positions.size()) + ")");
    }
    return int(v);
  };
  if (p.has("creases")) {
    const auto c = p.get_floats("creases");
    if (c.size() % 3) p.fail("creases", "must hold v0, v1, sharpness triples");
    for (size_t i = 0; i < c.size(); i += 3) {
      const int a = vertex("creases", c[i]), b = vertex("creases", c[i + 1]);
      if (!edges.count({std::min(a, b), std::max(a, b)}))
        p.fail("creases", "(" + std::to_string(a) + ", " + std::to_string(b) + ") is not an edge of the cage");
      cage.crease_vertices.insert(cage.crease_vertices.end(), {a, b});
      cage.crease_sharpness.push_back(float(c[i + 2]));
    }
  }
  if (p.has("corners")) {
    const auto c = p.get_floats("corners");
    if (c.size() % 2) p.fail("corners", "must hold vertex, sharpness pairs");
    for (size_t i = 0; i < c.size(); i += 2) {
      cage.corner_vertices.push_back(vertex("corners", c[i]));
      cage.corner_sharpness.push_back(float(c[i + 1]));
    }
  }
}

std::unique_ptr<Refiner> make_refiner(const Cage& cage, bool loop, const Params& p) {
  Descriptor d;
  d.numVertices = int(cage.positions.size());
  d.numFaces = int(cage.face_counts.size());
  d.numVertsPerFace = cage.face_counts.data();
  d.vertIndicesPerFace = cage.face_indices.data();
  d.numCreases = int(cage.crease_sharpness.size());
  d.creaseVertexIndexPairs = cage.crease_vertices.data();
  d.creaseWeights = cage.crease_sharpness.data();
  d.numCorners = int(cage.corner_sharpness.size());
  d.cornerVertexIndices = cage.corner_vertices.data();
  d.cornerWeights = cage.corner_sharpness.data();
  osd::Sdc::Options options;
  options.SetVtxBoundaryInterpolation(p.get_string("boundary") == "edge-only"
                                          ? osd::Sdc::Options::VTX_BOUNDARY_EDGE_ONLY
                                          : osd::Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  const auto scheme = loop ? osd::Sdc::SCHEME_LOOP : osd::Sdc::SCHEME_CATMARK;
  osd::Far::SetErrorCallback(on_osd_error);
  osd::Far::SetWarningCallback(on_osd_warning);
  osd_message.clear();
  std::unique_ptr<Refiner> refiner(
      osd::Far::TopologyRefinerFactory<Descriptor>::Create(d, {scheme, options}));
  if (!refiner) p.fail(cage.faces, "OpenSubdiv refused the cage: " + osd_message);
  return refiner;
}

// Triangles of the uniform refinement at a level: Catmull-Clark makes quads (an n-gon becomes n
// quads at level 1), each split in two; Loop makes four triangles of one.
size_t triangles_at(const Cage& cage, bool loop, int level) {
  const size_t grow = size_t(1) << (2 * level);
  if (loop) return cage.face_counts.size() * grow;
  size_t n = 0;
  for (int c : cage.face_counts) n += c == 4 ? 2 * grow : size_t(c) * 2 * (grow / 4);
  return n;
}

// The longest cage edge in pixels: its world length over the camera's pixel footprint at its
// midpoint (0 when the camera cannot say). The maximum, not a percentile: the longest edges are
// the nearest ones, where facets would show.
double longest_edge_pixels(const Cage& cage, const Refiner& refiner, const Transform& to_world,
                           const Camera* camera) {
  if (!camera) return 0;
  const auto& base = refiner.GetLevel(0);
  double longest = 0;
  for (int e = 0; e < base.GetNumEdges(); ++e) {
    const auto v = base.GetEdgeVertices(e);
    const Vec3 a = to_world.point(cage.positions[v[0]]), b = to_world.point(cage.positions[v[1]]);
    const double footprint = camera->pixel_footprint(0.5 * (a + b));
    if (footprint > 0 && std::isfinite(footprint)) longest = std::max(longest, glm::length(b - a) / footprint);
  }
  return longest;
}

// Area-weighted face normals, for the vertices where the limit tangents are parallel or vanish.
void patch_missing_normals(MeshData& mesh, const std::vector<bool>& missing) {
  std::vector<Vec3> sum(mesh.positions.size(), Vec3(0.0));
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    if (!missing[a] && !missing[b] && !missing[c]) continue;
    const Vec3 n = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
    sum[a] += n, sum[b] += n, sum[c] += n;
  }
  for (size_t i = 0; i < missing.size(); ++i)
    if (missing[i]) mesh.normals[i] = sum[i];  // zero only if every face around is degenerate
}

// Refines to level, projects to the limit (or keeps the refined points), and triangulates.
MeshData refine(const Cage& cage, Refiner& refiner, int level, bool to_limit) {
  if (level > 0) {
    Refiner::UniformOptions options(level);
    options.fullTopologyInLastLevel = true;  // the limit masks need every vertex's neighbourhood
    refiner.RefineUniform(options);
  }
  osd::Far::PrimvarRefinerReal<double> primvars(refiner);
  std::vector<Point> coarse(cage.positions.size());
  for (size_t i = 0; i < coarse.size(); ++i) coarse[i].p = cage.positions[i];
  for (int l = 1; l <= level; ++l) {
    std::vector<Point> fine(size_t(refiner.GetLevel(l).GetNumVertices()));
    primvars.Interpolate(l, coarse, fine);
    coarse.swap(fine);
  }
  std::vector<Point> limit(coarse.size()), du(coarse.size()), dv(coarse.size());
  primvars.Limit(coarse, limit, du, dv);

  MeshData mesh;
  mesh.positions.reserve(coarse.size());
  mesh.normals.reserve(coarse.size());
  std::vector<bool> missing(coarse.size(), false);
  for (size_t i = 0; i < coarse.size(); ++i) {
    mesh.positions.push_back(to_limit ? limit[i].p : coarse[i].p);
    const Vec3 n = glm::cross(du[i].p, dv[i].p);
    missing[i] = !is_finite(n) || glm::dot(n, n) == 0;
    mesh.normals.push_back(missing[i] ? Vec3(0.0) : n);
  }
  const auto& finest = refiner.GetLevel(level);
  for (int f = 0; f < finest.GetNumFaces(); ++f) {
    const auto v = finest.GetFaceVertices(f);
    const auto at = [&](int i) { return uint32_t(v[i]); };
    if (v.size() == 3) {
      mesh.indices.insert(mesh.indices.end(), {at(0), at(1), at(2)});
      continue;
    }
    // A quad (a Catmull-Clark cage face with 4 vertices at level 0) splits on its shorter diagonal.
    const auto& P = mesh.positions;
    if (glm::length(P[at(0)] - P[at(2)]) <= glm::length(P[at(1)] - P[at(3)]))
      mesh.indices.insert(mesh.indices.end(), {at(0), at(1), at(2), at(0), at(2), at(3)});
    else
      mesh.indices.insert(mesh.indices.end(), {at(0), at(1), at(3), at(1), at(2), at(3)});
  }
  if (std::find(missing.begin(), missing.end(), true) != missing.end()) patch_missing_normals(mesh, missing);
  return mesh;
}

class SubdivSurface : public TriangleMesh {
 public:
  SubdivSurface(const MeshData& data, const Transform& to_world, const Params& p, const char* source,
                std::string summary_head)
      : TriangleMesh(data, to_world, p, source, false, "subdiv"), head_(std::move(summary_head)) {}
  std::string summary() const override { return head_ + with_commas(triangle_count()) + " triangles"; }

 private:
  std::string head_;
};

std::unique_ptr<Shape> make_subdiv(const Params& p) {
  if (p.has("file") == p.has("positions"))
    p.fail(p.has("file") ? "positions" : "file", "give either \"file\" (glTF) or an inline cage (\"positions\")");
  Cage cage;
  if (p.has("file")) {
    const std::filesystem::path file = p.get_path("file");
    try {
      cage = cage_from_gltf(load_gltf_meshes(file));
    } catch (const std::exception& e) {
      p.fail("file", e.what());
    }
    for (const char* key : {"face_counts", "face_indices", "indices"})
      if (p.has(key)) p.fail(key, "belongs to an inline cage, not to \"file\"");
  } else {
    cage = cage_from_arrays(p);
  }
  const bool all_triangles =
      std::all_of(cage.face_counts.begin(), cage.face_counts.end(), [](int n) { return n == 3; });
  const std::string scheme = p.has("scheme") ? p.get_string("scheme") : all_triangles ? "loop" : "catmull-clark";
  const bool loop = scheme == "loop";
  read_sharpness(cage, check_faces(cage, loop, p), p);
  auto refiner = make_refiner(cage, loop, p);
  const Transform to_world = p.get_transform("transform");
  BuildContext* context = p.context();

  // Catmull-Clark's limit masks assume quads around each vertex: cages with other faces refine once.
  const int min_level = loop || std::all_of(cage.face_counts.begin(), cage.face_counts.end(),
                                            [](int n) { return n == 4; })
                            ? 0
                            : 1;
  int level = 0;
  char why[160];
  if (p.has("level")) {
    level = std::max(p.get_int("level"), min_level);
    std::snprintf(why, sizeof why, "fixed");
  } else if (const double pixels = longest_edge_pixels(cage, *refiner, to_world, context ? context->camera() : nullptr);
             pixels > 0) {
    const double target = p.get_float("edge_pixels");
    while (level < kMaxLevel && pixels / std::ldexp(1.0, level) > target) ++level;
    level = std::max(level, min_level);
    std::snprintf(why, sizeof why, "cage edges up to %.1f px%s", pixels,
                  pixels / std::ldexp(1.0, kMaxLevel) > target ? "; 8 is the highest level" : "");
  } else {
    level = std::max(kLevelWithoutCamera, min_level);
    std::snprintf(why, sizeof why, "the camera gives no pixel size");
    if (context) context->warn(p.location(), "the camera gives no pixel size; subdividing to level 3");
  }
  std::string reason = why;
  if (triangles_at(cage, loop, level) > kMaxTriangles) {
    const int wanted = level;
    while (level > min_level && triangles_at(cage, loop, level) > kMaxTriangles) --level;
    reason += "; capped at " + with_commas(kMaxTriangles) + " triangles";
    if (context)
      context->warn(p.location(), "level " + std::to_string(wanted) + " would make " +
                                      with_commas(triangles_at(cage, loop, wanted)) + " triangles; using level " +
                                      std::to_string(level));
  }

  const auto& base = refiner->GetLevel(0);
  size_t non_manifold = 0;
  for (int e = 0; e < base.GetNumEdges(); ++e) non_manifold += base.IsEdgeNonManifold(e);
  if (non_manifold && context)
    context->warn(p.location(cage.faces), std::to_string(non_manifold) +
                                               " cage edges are non-manifold (more than two faces, or faces wound "
                                               "against each other); OpenSubdiv makes them sharp");

  const MeshData mesh = refine(cage, *refiner, level, p.get_bool("limit"));
  const std::string head = "subdiv " + scheme + ", level " + std::to_string(level) + " (" + reason + "), " +
                           with_commas(cage.face_counts.size()) + " cage faces -> ";
  return std::make_unique<SubdivSurface>(mesh, to_world, p, cage.source, head);
}

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(
      Schema{"shape", "subdiv",
             "A subdivision surface (OpenSubdiv): a control cage refined to a level chosen from its size on screen, "
             "its vertices on the limit surface with exact limit normals.",
             {
                 {"scheme", ParamType::String, Default::none(),
                  "catmull-clark or loop (default: loop when every face is a triangle)", {},
                  {"catmull-clark", "loop"}},
                 {"file", ParamType::Path, Default::none(), "glTF 2.0 file whose triangles are the cage"},
                 {"positions", ParamType::Floats, Default::none(), "Inline cage vertices, x y z per vertex"},
                 {"face_counts", ParamType::Ints, Default::none(), "Vertices of each cage face (3 or more)",
                  Range::non_negative()},
                 {"face_indices", ParamType::Ints, Default::none(), "Vertex indices of every face, in order",
                  Range::non_negative()},
                 {"indices", ParamType::Ints, Default::none(), "Triangle cage: three indices per triangle",
                  Range::non_negative()},
                 {"creases", ParamType::Floats, Default::none(),
                  "Sharp cage edges: v0, v1, sharpness triples (10 or more: infinitely sharp)", Range::non_negative()},
                 {"corners", ParamType::Floats, Default::none(), "Sharp cage vertices: vertex, sharpness pairs",
                  Range::non_negative()},
                 {"boundary", ParamType::String, "edge-and-corner",
                  "Boundary interpolation: edge-only, or edge-and-corner (boundary corners stay sharp)", {},
                  {"edge-only", "edge-and-corner"}},
                 {"level", ParamType::Int, Default::none(), "Fixed refinement level (default: from the camera)",
                  Range::closed(0, 8)},
                 {"edge_pixels", ParamType::Float, 1.0, "Target edge length in pixels for the automatic level",
                  Range::positive()},
                 {"limit", ParamType::Bool, true,
                  "Place the vertices on the limit surface (false: the refined control points)"},
             }},
      [](const Params& p) { return make_subdiv(p); });
}
