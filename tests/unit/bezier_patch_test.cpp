// Bezier patch tessellation against known surfaces: planes, a polynomial graph, the teapot.
#include "test_util.h"

#include "../../plugins/shapes/bezier_tessellation.h"
#include "glint/math/sampling.h"

#include <fstream>
#include <map>
#include <regex>

namespace glint::test {
namespace {

using bezier::Patch;

// z = a u^2 + b v^2 + c u v over x = L u, y = L v, written exactly as a bicubic net: the Bernstein
// coefficients of u, u^2 and u v are i/3, i(i-1)/6 and (i/3)(j/3).
constexpr double kL = 2.0, kA = 0.8, kB = -0.5, kC = 0.6;
double graph(double u, double v) { return kA * u * u + kB * v * v + kC * u * v; }
Patch graph_patch() {
  Patch p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      p.points[size_t(4 * i + j)] =
          Vec3(kL * i / 3.0, kL * j / 3.0, kA * i * (i - 1) / 6.0 + kB * j * (j - 1) / 6.0 + kC * i * j / 9.0);
  return p;
}

std::vector<Patch> teapot() {
  std::ifstream in(std::string(GLINT_SOURCE_DIR) + "/scenes/assets/teapot.patches");
  const Json doc = Json::parse(in);
  std::vector<Vec3> v;
  for (const Json& q : doc["vertices"]) v.emplace_back(q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
  std::vector<Patch> patches;
  for (const Json& idx : doc["patches"]) {
    Patch p;
    for (size_t k = 0; k < 16; ++k) p.points[k] = v[idx[k].get<size_t>()];
    patches.push_back(p);
  }
  return patches;
}

TEST(BezierPatch, FlatNetReproducesThePlaneExactly) {
  // A plane z = 0.3 x - 0.2 y + 1 with unevenly spaced control points: the parametrisation
  // bends, the surface does not.
  const double xs[4] = {0, 0.2, 1.1, 2}, ys[4] = {0, 0.9, 1.3, 2};
  Patch p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p.points[size_t(4 * i + j)] = Vec3(xs[i], ys[j], 0.3 * xs[i] - 0.2 * ys[j] + 1);
  const bezier::Steps s = bezier::steps_for_tolerance(bezier::curvature_bound(p), 1e-3, 256);
  const MeshData m = bezier::tessellate({p}, {s});
  const Vec3 n = glm::normalize(Vec3(-0.3, 0.2, 1));
  for (size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(m.positions[i].z, 0.3 * m.positions[i].x - 0.2 * m.positions[i].y + 1, 1e-15);
    EXPECT_NEAR(glm::length(m.normals[i] - n), 0, 1e-14);
  }
  // A uniformly spaced flat net has no second differences: one cell.
  Patch even;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) even.points[size_t(4 * i + j)] = Vec3(i, j, 0.5 * i - j);
  const bezier::Steps one = bezier::steps_for_tolerance(bezier::curvature_bound(even), 1e-9, 256);
  EXPECT_EQ(one.u, 1);
  EXPECT_EQ(one.v, 1);
  EXPECT_EQ(bezier::tessellate({even}, {one}).triangle_count(), 2u);
}

TEST(BezierPatch, VerticesLieOnTheSurfaceAndTheChordErrorIsBounded) {
  const Patch p = graph_patch();
  for (const double tolerance : {1e-2, 1e-3, 1e-4}) {
    const bezier::Steps s = bezier::steps_for_tolerance(bezier::curvature_bound(p), tolerance, 256);
    const MeshData m = bezier::tessellate({p}, {s});
    ASSERT_EQ(m.triangle_count(), 2u * s.u * s.v);
    for (size_t i = 0; i < m.positions.size(); ++i) {
      const Vec2 uv = m.uvs[i];
      EXPECT_NEAR(glm::length(m.positions[i] - Vec3(kL * uv.x, kL * uv.y, graph(uv.x, uv.y))), 0, 1e-14);
    }
    // x and y are linear in (u, v), so the triangles' vertical distance to the graph is their
    // distance at the same parameters: what the bound bounds.
    double worst = 0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
      const Vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
      for (const Vec3& q : {(a + b + c) / 3.0, (a + b) / 2.0, (b + c) / 2.0, (c + a) / 2.0})
        worst = std::max(worst, std::abs(q.z - graph(q.x / kL, q.y / kL)));
    }
    EXPECT_LE(worst, tolerance);
    EXPECT_GT(worst, 0.2 * tolerance) << "the bound should not be wildly pessimistic";
    std::printf("tolerance %g: %d x %d steps, measured chord error %.3g\n", tolerance, s.u, s.v, worst);
  }
}

TEST(BezierPatch, StepsGrowAsTheSquareRootOfOneOverTheTolerance) {
  // Curved in u only (a parabolic cylinder): n = ceil(sqrt(max|Puu| / (4 tol))), so four times
  // the tolerance (the camera four times as far) halves n.
  Patch p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p.points[size_t(4 * i + j)] = Vec3(i, j, i * (i - 1) / 6.0);
  for (const double tol : {1e-2, 1e-3, 1e-4, 1e-5}) {
    const bezier::Steps near = bezier::steps_for_tolerance(bezier::curvature_bound(p), tol, 4096);
    const bezier::Steps far = bezier::steps_for_tolerance(bezier::curvature_bound(p), 4 * tol, 4096);
    EXPECT_EQ(near.v, 1);
    EXPECT_EQ(near.u, int(std::ceil(std::sqrt(2.0 / (4 * tol)))));  // |Puu| = 6 * 1/3
    EXPECT_LE(std::abs(near.u - 2 * far.u), 2);
  }
}

// The camera `distance` above the highest control point (z = 2), the nearest point of the bounds.
int most_steps(double distance) {
  auto scene = scene_from_json(R"({"film": {"width": 160, "height": 120},
    "camera": {"type": "pinhole", "position": [1, 1, )" + std::to_string(2 + distance) + R"(], "look_at": [1, 1, 0]},
    "materials": {"m": {"type": "phong"}},
    "shapes": [{"type": "bezier_patch", "material": "m", "points": [0,0,0, 0,1,1, 0,2,1, 0,3,0, 1,0,1, 1,1,2, 1,2,2,
      1,3,1, 2,0,1, 2,1,2, 2,2,2, 2,3,1, 3,0,0, 3,1,1, 3,2,1, 3,3,0]}]})");
  const std::string summary = scene->shapes()[0]->summary();
  std::smatch m;
  EXPECT_TRUE(std::regex_search(summary, m, std::regex("1 patches, (\\d+) to (\\d+) steps"))) << summary;
  return std::stoi(m[2]);
}

TEST(BezierPatch, TheCameraFourTimesFartherHalvesTheSteps) {
  const int near = most_steps(4), far = most_steps(16);
  EXPECT_GT(near, 8);
  EXPECT_LE(std::abs(near - 2 * far), 2) << near << " steps at 4, " << far << " at 16";
}

TEST(BezierPatch, NormalsMatchFiniteDifferencesOfTheSurface) {
  const std::vector<Patch> patches = teapot();
  Pcg32 rng(3);
  for (const Patch& p : patches)
    for (int k = 0; k < 20; ++k) {
      const double u = 0.05 + 0.9 * rng.next_double(), v = 0.05 + 0.9 * rng.next_double(), h = 1e-6;
      const Vec3 du = (bezier::evaluate(p, u + h, v) - bezier::evaluate(p, u - h, v)) / (2 * h);
      const Vec3 dv = (bezier::evaluate(p, u, v + h) - bezier::evaluate(p, u, v - h)) / (2 * h);
      const bezier::Derivatives d = bezier::derivatives(p, u, v);
      EXPECT_NEAR(glm::length(d.du - du), 0, 1e-7 * (1 + glm::length(du)));
      EXPECT_NEAR(glm::length(d.dv - dv), 0, 1e-7 * (1 + glm::length(dv)));
      const Vec3 cross = glm::cross(du, dv);
      if (glm::length(cross) < 1e-3) continue;  // the knob's collapsed interior row
      EXPECT_NEAR(glm::length(bezier::normal(p, u, v) - glm::normalize(cross)), 0, 1e-6);
    }
}

TEST(BezierPatch, CollapsedEdgesGetTheLimitNormal) {
  // Lid (patches 20-23) and bottom (28-31) collapse their u = 0 row to a point on the z axis.
  const std::vector<Patch> patches = teapot();
  for (const size_t i : {20, 21, 22, 23, 28, 29, 30, 31})
    for (double v = 0; v <= 1; v += 0.125) {
      const Vec3 n = bezier::normal(patches[i], 0, v);
      ASSERT_TRUE(is_finite(n));
      EXPECT_NEAR(glm::length(n), 1, 1e-12);
      EXPECT_NEAR(std::abs(n.z), 1, 1e-9) << "patch " << i << " v " << v;  // along the axis
      EXPECT_GT(glm::dot(n, bezier::normal(patches[i], 1e-3, v)), 0.999);  // continuous into the patch
    }
}

// Mesh edges (by vertex position, either order) used by only one triangle.
size_t boundary_edges(const MeshData& m) {
  using Key = std::array<double, 6>;
  std::map<Key, int> uses;
  for (size_t t = 0; t < m.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      Vec3 a = m.positions[m.indices[t + e]], b = m.positions[m.indices[t + (e + 1) % 3]];
      if (std::tie(b.x, b.y, b.z) < std::tie(a.x, a.y, a.z)) std::swap(a, b);
      ++uses[{a.x, a.y, a.z, b.x, b.y, b.z}];
    }
  size_t once = 0;
  for (const auto& [key, n] : uses) once += n == 1;
  return once;
}

// Boundary curves that no other patch shares and that are not a point: the surface's true edge.
size_t open_boundary_edges(const std::vector<Patch>& patches, const std::vector<bezier::Steps>& steps) {
  std::map<std::array<double, 12>, std::vector<int>> curves;  // canonical curve -> steps along it
  for (size_t p = 0; p < patches.size(); ++p) {
    const int rows[4][4] = {{0, 1, 2, 3}, {12, 13, 14, 15}, {0, 4, 8, 12}, {3, 7, 11, 15}};
    for (int c = 0; c < 4; ++c) {
      std::array<Vec3, 4> q;
      for (int k = 0; k < 4; ++k) q[size_t(k)] = patches[p].points[size_t(rows[c][k])];
      if (q[0] == q[1] && q[1] == q[2] && q[2] == q[3]) continue;
      std::array<Vec3, 4> r{q[3], q[2], q[1], q[0]};
      std::array<double, 12> a, b;
      for (int k = 0; k < 12; ++k) a[size_t(k)] = q[size_t(k / 3)][k % 3], b[size_t(k)] = r[size_t(k / 3)][k % 3];
      curves[std::min(a, b)].push_back(c < 2 ? steps[p].v : steps[p].u);
    }
  }
  size_t open = 0;
  for (const auto& [key, n] : curves)
    if (n.size() == 1) open += size_t(n[0]);
  return open;
}

TEST(BezierPatch, TheTeapotIsWatertightWherePatchesMeet) {
  const std::vector<Patch> patches = teapot();
  ASSERT_EQ(patches.size(), 32u);
  // Tolerances that differ from patch to patch, so that neighbours want different step counts.
  std::vector<bezier::Steps> steps;
  for (size_t i = 0; i < patches.size(); ++i)
    steps.push_back(bezier::steps_for_tolerance(bezier::curvature_bound(patches[i]), 2e-4 * (1 + i % 5), 256));
  const std::vector<bezier::Steps> unmatched = steps;
  bezier::match_shared_edges(patches, steps);
  const MeshData m = bezier::tessellate(patches, steps);
  const size_t open = open_boundary_edges(patches, steps);
  EXPECT_GT(open, 0u);  // the spout's and handle's ends, the rim and the lid's edge
  EXPECT_EQ(boundary_edges(m), open);
  // Without matching the step counts the same check finds the cracks.
  EXPECT_GT(boundary_edges(bezier::tessellate(patches, unmatched)), open_boundary_edges(patches, unmatched));
  for (size_t i = 0; i < m.positions.size(); ++i) ASSERT_TRUE(is_finite(m.normals[i]) && is_finite(m.positions[i]));
}

const char* kScene = R"({"film": {"width": 160, "height": 120},
  "camera": {"type": "pinhole", "position": [4, 5, 9], "look_at": [0, 1, 0]},
  "materials": {"m": {"type": "phong"}}, "shapes": [%s]})";

std::string with_shape(const std::string& shape) {
  char text[2048];
  std::snprintf(text, sizeof text, kScene, shape.c_str());
  return text;
}

TEST(BezierPatch, ThePluginTessellatesTheTeapotFileAndHitsItsSurface) {
  const std::string file = std::string(GLINT_SOURCE_DIR) + "/scenes/assets/teapot.patches";
  auto scene = scene_from_json(with_shape(R"({"type": "bezier_patch", "material": "m", "file": ")" + file +
                                          R"(", "transform": [{"rotate": {"axis": [1, 0, 0], "angle": -90}}]})"));
  const Shape& s = *scene->shapes()[0];
  EXPECT_NE(s.summary().find("bezier_patch, 32 patches"), std::string::npos) << s.summary();
  EXPECT_GT(s.triangle_count(), 1000u);
  // Down the axis onto the lid's apex, at y = 3.15 (z up became y up).
  Hit h;
  ASSERT_TRUE(scene->intersect(ray(Vec3(0, 10, 0), Vec3(0, -1, 0)), h));
  EXPECT_NEAR(h.p.y, 3.15, 1e-6);
  EXPECT_NEAR(std::abs(h.ns.y), 1, 1e-6);
}

TEST(BezierPatch, BadInputIsAnErrorAtItsParameter) {
  EXPECT_NE(scene_error(with_shape(R"({"type": "bezier_patch", "material": "m", "points": [0, 0, 0]})"))
                .find("\"points\": must hold 16 control points (x, y, z) per patch"),
            std::string::npos);
  EXPECT_NE(scene_error(with_shape(R"({"type": "bezier_patch", "material": "m", "file": "no/such.json"})"))
                .find("no/such.json: no such file"),
            std::string::npos);
  EXPECT_NE(scene_error(with_shape(R"({"type": "bezier_patch", "material": "m"})")).find("give either"),
            std::string::npos);
  std::string far = "[";
  for (int i = 0; i < 48; ++i) far += std::string(i ? ", " : "") + (i == 7 ? "1e5" : "0");
  EXPECT_NE(scene_error(with_shape(R"({"type": "bezier_patch", "material": "m", "points": )" + far +
                                   R"(], "transform": [{"scale": 1e15}]})"))
                .find("not finite or lies beyond 1e18"),
            std::string::npos);
}

}  // namespace
}  // namespace glint::test
