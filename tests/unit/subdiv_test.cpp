// Subdivision surfaces against known limits: the Catmull-Clark cube's limit points, the uniform
// bicubic B-spline in regular regions, planes, sharp creases, Loop's closed smooth icosahedron,
// limit normals against finite differences, and the level chosen from the camera.
#include "test_util.h"

#include "glint/math/sampling.h"

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace glint::test {
namespace {

template <typename T>
std::string json_list(const std::vector<T>& v) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  return s.str() + "]";
}

// The cube [-1, 1]^3 as six quads wound counter-clockwise seen from outside.
const std::string kCube = R"("positions": [-1,-1,-1, 1,-1,-1, 1,1,-1, -1,1,-1, -1,-1,1, 1,-1,1, 1,1,1, -1,1,1],
  "face_counts": [4, 4, 4, 4, 4, 4],
  "face_indices": [0,3,2,1, 4,5,6,7, 0,1,5,4, 3,7,6,2, 0,4,7,3, 1,2,6,5])";

std::string cube(const std::string& extra) { return R"({"type": "subdiv", )" + kCube + extra + "}"; }

// One shape seen by a pinhole camera at (0, 0, distance) looking at the origin.
std::unique_ptr<Scene> seen_from(const std::string& shape, double distance, int width = 64) {
  return scene_from_json(R"({"film": {"width": )" + std::to_string(width) + R"(, "height": )" +
                         std::to_string(width) + R"(},
    "camera": {"type": "pinhole", "position": [0, 0, )" + std::to_string(distance) + R"(], "look_at": [0, 0, 0]},
    "shapes": [)" + shape + "]}");
}

Hit cast(const Scene& scene, const Vec3& o, const Vec3& d) {
  Hit h;
  EXPECT_TRUE(scene.intersect(ray(o, d), h)) << "from " << o.x << " " << o.y << " " << o.z;
  return h;
}

// Uniform cubic B-spline basis and its derivative at t in [0, 1].
double bspline(int i, double t) {
  const double s = 1 - t;
  const double b[4] = {s * s * s / 6, (3 * t * t * t - 6 * t * t + 4) / 6, (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6,
                       t * t * t / 6};
  return b[i];
}
double bspline_derivative(int i, double t) {
  const double d[4] = {-(1 - t) * (1 - t) / 2, (3 * t * t - 4 * t) / 2, (-3 * t * t + 2 * t + 1) / 2, t * t / 2};
  return d[i];
}

// A height field y = h(i, j) on the integer grid x = i, z = j (n by n vertices), quads facing +y.
struct Grid {
  int n;
  std::vector<double> height;
  int index(int i, int j) const { return j * n + i; }
  std::string cage() const {
    std::vector<double> pos;
    std::vector<int> counts, idx;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) pos.insert(pos.end(), {double(i), height[index(i, j)], double(j)});
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i) {
        counts.push_back(4);
        idx.insert(idx.end(), {index(i, j), index(i, j + 1), index(i + 1, j + 1), index(i + 1, j)});
      }
    return R"("positions": )" + json_list(pos) + R"(, "face_counts": )" + json_list(counts) +
           R"(, "face_indices": )" + json_list(idx);
  }
};

Grid random_grid(int n, uint64_t seed) {
  Pcg32 rng(seed);
  Grid g{n, {}};
  for (int k = 0; k < n * n; ++k) g.height.push_back(rng.next_double() * 2 - 1);
  return g;
}

TEST(Subdiv, CatmullClarkCubeReachesItsKnownLimitPoints) {
  // Limit points from the cube's masks: a corner (valence 3) goes to (1/2, 1/2, 1/2); a face
  // centre (a regular vertex after one step) to 68/81 along its axis.
  const Vec3 corner(0.5), face(0, 0, 68.0 / 81.0);
  for (int level = 1; level <= 6; ++level) {
    auto scene = single_shape(cube(R"(, "level": )" + std::to_string(level)));
    const Hit c = cast(*scene, Vec3(0.0), glm::normalize(Vec3(1.0)));
    const Hit f = cast(*scene, Vec3(0.0), Vec3(0, 0, 1));
    EXPECT_NEAR(glm::length(c.p - corner), 0, 1e-6) << "level " << level;
    EXPECT_NEAR(glm::length(f.p - face), 0, 1e-6) << "level " << level;
    EXPECT_NEAR(glm::length(c.ns - glm::normalize(Vec3(1.0))), 0, 1e-6);  // by symmetry
    EXPECT_NEAR(glm::length(f.ns - Vec3(0, 0, 1)), 0, 1e-6);
  }
  // The limit surface lies between those two radii (the tessellation inside, by its chords).
  auto scene = single_shape(cube(R"(, "level": 6)"));
  Pcg32 rng(3);
  double lo = 10, hi = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 d = glm::normalize(Vec3(rng.next_double() - 0.5, rng.next_double() - 0.5, rng.next_double() - 0.5));
    const double r = glm::length(cast(*scene, Vec3(0.0), d).p);
    lo = std::min(lo, r), hi = std::max(hi, r);
  }
  std::printf("cube limit at level 6: radius in [%.6f, %.6f]; corner %.6f, face centre %.6f\n", lo, hi,
              std::sqrt(0.75), 68.0 / 81.0);
  EXPECT_GE(lo, 68.0 / 81.0 - 1e-3);
  EXPECT_LE(hi, std::sqrt(0.75) + 1e-6);
}

TEST(Subdiv, RefinedPointsConvergeToTheLimit) {
  // With "limit": false the vertices are the refined control points: their distance to the limit
  // point shrinks by the subdivision matrix's largest eigenvalue below 1 that the point's
  // symmetric neighbourhood excites: 1/4 at a regular vertex (the face centre), 1/6 at the
  // valence-3 corner (the rotationally symmetric block of Catmull-Clark's matrix).
  double previous_corner = 0, previous_face = 0;
  for (int level = 1; level <= 6; ++level) {
    auto scene = single_shape(cube(R"(, "limit": false, "level": )" + std::to_string(level)));
    const double corner = glm::length(cast(*scene, Vec3(0.0), glm::normalize(Vec3(1.0))).p - Vec3(0.5));
    const double face = glm::length(cast(*scene, Vec3(0.0), Vec3(0, 0, 1)).p - Vec3(0, 0, 68.0 / 81.0));
    std::printf("level %d: corner %.3e from its limit, face centre %.3e\n", level, corner, face);
    if (level > 1) {
      EXPECT_NEAR(corner / previous_corner, 1.0 / 6, 0.002) << "level " << level;
      EXPECT_NEAR(face / previous_face, 0.25, 0.01) << "level " << level;
    }
    previous_corner = corner, previous_face = face;
  }
}

TEST(Subdiv, FlatCageStaysPlanar) {
  // Any cage in the plane y = 0 (jittered, with a triangle and a pentagon, so extraordinary
  // vertices too) subdivides within it: subdivision is affine-invariant.
  auto scene = seen_from(R"({"type": "subdiv", "level": 4,
    "positions": [0,0,0, 1.1,0,0.1, 2,0,-0.1, 0,0,1, 0.9,0,1.2, 2.1,0,0.9, 0.2,0,2, 1,0,2.1, 2,0,2, 3,0,1],
    "face_counts": [4, 4, 4, 5, 3], "face_indices": [0,3,4,1, 1,4,5,2, 3,6,7,4, 4,7,8,9,5, 2,5,9]})",
                          10);
  Pcg32 rng(1);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    Hit h;
    if (!scene->intersect(ray(Vec3(rng.next_double() * 3, 5, rng.next_double() * 2.2), Vec3(0, -1, 0)), h)) continue;
    ++hits;
    EXPECT_NEAR(h.p.y, 0, 1e-12);
    EXPECT_NEAR(std::abs(h.ns.y), 1, 1e-12);
  }
  EXPECT_GT(hits, 1000);
}

TEST(Subdiv, RegularRegionIsTheUniformBicubicBSpline) {
  const Grid g = random_grid(7, 11);
  auto scene = seen_from(R"({"type": "subdiv", "level": 3, )" + g.cage() + "}", 20);
  double worst_p = 0, worst_n = 0;
  // Faces whose 4x4 control points are all in the cage: x, z in [1, 5]. At level 3 the vertices
  // sit at eighths of each face.
  for (int a = 8; a <= 40; ++a)
    for (int b = 8; b <= 40; ++b) {
      const double x = a / 8.0, z = b / 8.0;
      const int i = std::min(int(x), 4), j = std::min(int(z), 4);
      const double u = x - i, v = z - j;
      double y = 0, dydu = 0, dydv = 0;
      for (int k = 0; k < 4; ++k)
        for (int l = 0; l < 4; ++l) {
          const double h = g.height[g.index(i - 1 + k, j - 1 + l)];
          y += bspline(k, u) * bspline(l, v) * h;
          dydu += bspline_derivative(k, u) * bspline(l, v) * h;
          dydv += bspline(k, u) * bspline_derivative(l, v) * h;
        }
      const Hit hit = cast(*scene, Vec3(x, 10, z), Vec3(0, -1, 0));
      worst_p = std::max(worst_p, std::abs(hit.p.y - y));
      worst_n = std::max(worst_n, glm::length(hit.ns - glm::normalize(Vec3(-dydu, 1, -dydv))));
    }
  std::printf("B-spline region: max |y - S(u,v)| %.3g, max |n - n_S| %.3g over 1089 vertices\n", worst_p, worst_n);
  EXPECT_LT(worst_p, 1e-6);
  EXPECT_LT(worst_n, 1e-6);
}

TEST(Subdiv, InfinitelySharpCreaseStaysStraight) {
  // A ridge y = 1 along z = 2 across a random height field, boundary to boundary.
  Grid g = random_grid(5, 7);
  for (int i = 0; i < 5; ++i) g.height[g.index(i, 2)] = 1;
  std::vector<double> creases;
  for (int i = 0; i < 4; ++i) creases.insert(creases.end(), {double(g.index(i, 2)), double(g.index(i + 1, 2)), 10});
  for (const bool sharp : {true, false}) {
    auto scene = seen_from(R"({"type": "subdiv", "level": 4, )" + g.cage() +
                               (sharp ? R"(, "creases": )" + json_list(creases) : std::string()) + "}",
                           20);
    double worst = 0;
    for (int a = 1; a < 64; ++a) worst = std::max(worst, std::abs(cast(*scene, Vec3(a / 16.0, 10, 2), Vec3(0, -1, 0)).p.y - 1));
    std::printf("%s ridge: max |y - 1| along it %.3g\n", sharp ? "creased" : "smooth", worst);
    if (sharp) EXPECT_LT(worst, 1e-6);
    else EXPECT_GT(worst, 0.05);  // the same ridge without the crease sags: the test can tell
  }
}

TEST(Subdiv, LoopIcosahedronIsClosedAndSmooth) {
  const double phi = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> v;
  for (double s : {-1.0, 1.0})
    for (double t : {-phi, phi}) v.insert(v.end(), {Vec3(0, s, t), Vec3(s, t, 0), Vec3(t, 0, s)});
  // The 20 faces are the triples of mutually adjacent vertices (edge length 2), wound outward.
  std::vector<int> idx;
  for (int a = 0; a < 12; ++a)
    for (int b = a + 1; b < 12; ++b)
      for (int c = b + 1; c < 12; ++c) {
        const auto adjacent = [&](int p, int q) { return std::abs(glm::length(v[p] - v[q]) - 2) < 1e-9; };
        if (!adjacent(a, b) || !adjacent(b, c) || !adjacent(a, c)) continue;
        const bool outward = glm::dot(glm::cross(v[b] - v[a], v[c] - v[a]), v[a] + v[b] + v[c]) > 0;
        idx.insert(idx.end(), {a, outward ? b : c, outward ? c : b});
      }
  ASSERT_EQ(idx.size(), 60u);
  std::vector<double> pos;
  for (const Vec3& p : v) pos.insert(pos.end(), {p.x, p.y, p.z});
  double previous_angle = 0;
  for (int level = 2; level <= 5; ++level) {
    auto scene = seen_from(R"({"type": "subdiv", "level": )" + std::to_string(level) + R"(, "positions": )" +
                               json_list(pos) + R"(, "indices": )" + json_list(idx) + "}",
                           10);
    const Shape& shape = *scene->shapes()[0];
    EXPECT_EQ(shape.triangle_count(), 20u << (2 * level));
    EXPECT_EQ(shape.summary().rfind("subdiv loop, level " + std::to_string(level) + " (fixed), 20 cage faces", 0), 0u)
        << shape.summary();
    Pcg32 rng(level);
    double lo = 10, hi = 0, angle = 0;
    for (int i = 0; i < 3000; ++i) {
      const Vec3 d = glm::normalize(Vec3(rng.next_double() - 0.5, rng.next_double() - 0.5, rng.next_double() - 0.5));
      Hit h;
      ASSERT_TRUE(scene->intersect(ray(Vec3(0.0), d), h)) << "a hole at level " << level;  // closed
      EXPECT_GT(glm::dot(h.ns, d), 0);  // limit normals point out
      lo = std::min(lo, glm::length(h.p)), hi = std::max(hi, glm::length(h.p));
      angle = std::max(angle, std::acos(std::min(1.0, glm::dot(h.ns, h.ng))));
    }
    std::printf("Loop icosahedron level %d: radius in [%.5f, %.5f], max angle(shading, facet) %.3f deg\n", level, lo,
                hi, angle * 180 / kPi);
    EXPECT_LT(hi / lo, 1.03);
    if (level > 2) EXPECT_LT(angle, 0.6 * previous_angle);  // facets flatten out: halves per level
    previous_angle = angle;
  }
  EXPECT_LT(previous_angle * 180 / kPi, 1.5);
}

TEST(Subdiv, LimitNormalsMatchFiniteDifferences) {
  // On the Catmull-Clark cube (extraordinary corners included): the normal from central
  // differences of hit points a small angle apart against the interpolated limit normal.
  auto scene = single_shape(cube(R"(, "level": 7)"));
  Pcg32 rng(9);
  double worst = 0;
  const double step = 0.03;
  for (int i = 0; i < 500; ++i) {
    const Vec3 d = glm::normalize(Vec3(rng.next_double() - 0.5, rng.next_double() - 0.5, rng.next_double() - 0.5));
    Vec3 t1, t2;
    orthonormal_basis(d, t1, t2);
    const auto at = [&](const Vec3& offset) { return cast(*scene, Vec3(0.0), glm::normalize(d + offset)).p; };
    const Vec3 n_fd = glm::normalize(glm::cross(at(step * t1) - at(-step * t1), at(step * t2) - at(-step * t2)));
    const Hit h = cast(*scene, Vec3(0.0), d);
    worst = std::max(worst, glm::length(h.ns - (glm::dot(n_fd, h.ns) < 0 ? -n_fd : n_fd)));
    EXPECT_GT(glm::dot(h.ns, d), 0);
  }
  std::printf("limit normals vs finite differences (step %.2f rad): max |difference| %.3g\n", step, worst);
  EXPECT_LT(worst, 3e-3);
}

TEST(Subdiv, LevelFollowsTheCameraDistance) {
  // A 64-pixel film, 45 degree field of view: a pixel is 2 tan(22.5 deg) / 64 per unit depth. The
  // nearest cage edges (length 2) have their midpoints at depth distance - 1, which doubles.
  const double per_depth = 2 * std::tan(radians(22.5)) / 64;
  int previous = -1;
  for (const double distance : {10.0, 19.0, 37.0}) {
    auto scene = seen_from(cube(""), distance);
    const Shape& shape = *scene->shapes()[0];
    const double pixels = 2 / ((distance - 1) * per_depth);
    const int level = int(std::ceil(std::log2(pixels)));
    char expected[128];
    std::snprintf(expected, sizeof expected, "subdiv catmull-clark, level %d (cage edges up to %.1f px), 6 cage faces",
                  level, pixels);
    EXPECT_EQ(shape.summary().rfind(expected, 0), 0u) << shape.summary() << " / " << expected;
    EXPECT_EQ(shape.triangle_count(), size_t(6 * 2) << (2 * level));
    if (previous >= 0) EXPECT_EQ(level, previous - 1) << "twice as deep, one level less";
    previous = level;
  }
  auto coarse = seen_from(cube(R"(, "edge_pixels": 4)"), 10);
  EXPECT_EQ(coarse->shapes()[0]->triangle_count(), size_t(12) << (2 * 3));  // 17.2 px / 2^3 <= 4
  std::printf("cube at 10: %s\n", seen_from(cube(""), 10)->shapes()[0]->summary().c_str());
}

TEST(Subdiv, NonQuadCagesRefineOnceForCatmullClark) {
  // A triangle and a pentagon become 3 and 5 quads at level 1: (3 + 5) * 4^(level-1) * 2 triangles.
  auto scene = single_shape(R"({"type": "subdiv", "level": 0, "scheme": "catmull-clark",
    "positions": [0,0,0, 1,0,0, 0,1,0, 2,0,0, 2,1,0, 1,1.5,0], "face_counts": [3, 5],
    "face_indices": [0,1,2, 1,3,4,5,2]})");
  EXPECT_EQ(scene->shapes()[0]->triangle_count(), 16u);
}

TEST(Subdiv, NonManifoldCagesWarn) {
  // An edge shared by three triangles: OpenSubdiv makes it sharp, glint says so.
  std::vector<std::string> warnings;
  auto scene = scene_from_json(R"({"camera": {"type": "pinhole"}, "shapes": [{"type": "subdiv", "level": 2,
    "positions": [0,0,0, 1,0,0, 0.5,1,0, 0.5,-1,0, 0.5,0,1], "indices": [0,1,2, 1,0,3, 0,1,4]}]})",
                               &warnings);
  const auto said = [&](const std::string& text) {
    return std::count_if(warnings.begin(), warnings.end(), [&](const auto& w) { return w.find(text) != w.npos; });
  };
  EXPECT_EQ(said("test.json:2: warning: 1 cage edges are non-manifold"), 1);
  EXPECT_EQ(said("non-manifold"), 1);
  EXPECT_EQ(scene->shapes()[0]->triangle_count(), 3u * 16);
}

std::string base64(const std::vector<uint8_t>& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t n = uint32_t(bytes[i]) << 16 | (i + 1 < bytes.size() ? bytes[i + 1] << 8 : 0) |
                       (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    const size_t present = std::min<size_t>(3, bytes.size() - i);  // bytes in this group
    for (size_t k = 0; k < 4; ++k) out += k <= present ? digits[(n >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

TEST(Subdiv, GltfTrianglesAreWeldedIntoOneLoopCage) {
  // A tetrahedron as glTF writes meshes with flat normals: three vertices of its own per face.
  // Unwelded, each face would subdivide alone, a flat triangle held by its boundary corners.
  const Vec3 c[4] = {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)};
  const int faces[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  std::vector<float> pos;
  for (const auto& f : faces)
    for (int k : f) pos.insert(pos.end(), {float(c[k].x), float(c[k].y), float(c[k].z)});
  std::vector<uint8_t> bytes(pos.size() * 4 + 12 * 2);
  std::memcpy(bytes.data(), pos.data(), pos.size() * 4);
  for (uint16_t i = 0; i < 12; ++i) std::memcpy(&bytes[pos.size() * 4 + 2 * i], &i, 2);
  const auto dir = std::filesystem::temp_directory_path() / ("glint_subdiv_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "tetra.gltf") << R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
    "buffers": [{"byteLength": 168, "uri": "data:application/octet-stream;base64,)" + base64(bytes) + R"("}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 144}, {"buffer": 0, "byteOffset": 144, "byteLength": 24}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 12, "type": "VEC3", "min": [-1, -1, -1], "max": [1, 1, 1]},
                  {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}]})";
  auto scene = single_shape(R"({"type": "subdiv", "level": 4, "file": ")" + (dir / "tetra.gltf").string() + R"("})");
  std::filesystem::remove_all(dir);
  const Shape& shape = *scene->shapes()[0];
  EXPECT_EQ(shape.summary(), "subdiv loop, level 4 (fixed), 4 cage faces -> 1,024 triangles");
  // Loop's limit of a valence-3 vertex: (1 - 3 chi) v + chi (sum of its neighbours), chi = 1/5,
  // and the neighbours sum to -v: the corner comes to v / 5. Unwelded faces keep their corners.
  EXPECT_NEAR(glm::length(cast(*scene, Vec3(0.0), glm::normalize(Vec3(1.0))).p - Vec3(0.2)), 0, 1e-6);
  Pcg32 rng(4);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 d = glm::normalize(Vec3(rng.next_double() - 0.5, rng.next_double() - 0.5, rng.next_double() - 0.5));
    Hit h;
    ASSERT_TRUE(scene->intersect(ray(Vec3(0.0), d), h)) << "a gap";
    EXPECT_GT(glm::dot(h.ns, d), 0);
  }
}

TEST(Subdiv, BadCagesAreSceneErrors) {
  const auto error = [](const std::string& shape) {
    return scene_error(R"({"camera": {"type": "pinhole"}, "shapes": [)" + shape + "]}");
  };
  EXPECT_NE(error(cube(R"(, "creases": [0, 6, 10])")).find("(0, 6) is not an edge of the cage"), std::string::npos);
  EXPECT_NE(error(cube(R"(, "corners": [8, 1])")).find("vertex 8 is not a vertex of the cage"), std::string::npos);
  EXPECT_NE(error(cube(R"(, "scheme": "loop")")).find("\"loop\" subdivides triangles only, and face 0 has 4"),
            std::string::npos);
  EXPECT_NE(error(R"({"type": "subdiv", "positions": [0,0,0, 1,0,0, 0,1,0], "indices": [0, 1, 1]})")
                .find("face 0 uses vertex 1 twice"),
            std::string::npos);
  EXPECT_NE(error(R"({"type": "subdiv", "positions": [0,0,0, 1,0,0, 0,1,0], "face_indices": [0, 1, 2]})")
                .find("needs \"face_counts\""),
            std::string::npos);
  EXPECT_NE(error(cube(R"(, "creases": [0, 1])")).find("must hold v0, v1, sharpness triples"), std::string::npos);
}

}  // namespace
}  // namespace glint::test
