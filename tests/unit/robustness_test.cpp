// Where intersection methods fail: rays aimed exactly at the shared edges and vertices of a
// closed mesh (watertightness), and hit-point precision as objects move far from the origin.
#include "test_util.h"

#include "glint/math/sampling.h"

#include <cstdio>
#include <map>

namespace glint::test {
namespace {

// An octahedron subdivided `levels` times and pushed onto the unit sphere: a closed, convex mesh
// with many shared edges and vertices.
void sphere_mesh(int levels, std::vector<Vec3>& v, std::vector<uint32_t>& f) {
  v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  f = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      if (auto it = mid.find(key); it != mid.end()) return it->second;
      v.push_back(glm::normalize(v[a] + v[b]));
      return mid[key] = uint32_t(v.size() - 1);
    };
    std::vector<uint32_t> g;
    for (size_t i = 0; i < f.size(); i += 3) {
      const uint32_t a = f[i], b = f[i + 1], c = f[i + 2];
      const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      g.insert(g.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
    }
    f = g;
  }
}

std::string mesh_json(const std::vector<Vec3>& v, const std::vector<uint32_t>& f) {
  std::string s = R"({"type": "mesh", "positions": [)";
  char buf[96];
  for (size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.9g,%.9g,%.9g", i ? "," : "", v[i].x, v[i].y, v[i].z);
    s += buf;
  }
  s += R"(], "indices": [)";
  for (size_t i = 0; i < f.size(); ++i) s += (i ? "," : "") + std::to_string(f[i]);
  return s + "]}";
}

TEST(Robustness, RaysAtSharedEdgesAndVerticesNeverPassThrough) {
  std::vector<Vec3> v;
  std::vector<uint32_t> f;
  sphere_mesh(3, v, f);  // 512 triangles
  for (Vec3& p : v) p = Vec3(glm::vec3(p));  // the vertices exactly as Embree holds them (float)
  auto scene = single_shape(mesh_json(v, f));
  Pcg32 rng(42);
  const int rays = 1000000;
  int misses = 0, cast = 0;
  for (int i = 0; cast < rays; ++i) {
    const size_t t = rng.next_u32() % (f.size() / 3);
    const Vec3 a = v[f[3 * t]], b = v[f[3 * t + 1 + rng.next_u32() % 2]];
    // Alternate between vertices, edge midpoints and random points along an edge.
    const double s = i % 3 == 0 ? 0.0 : i % 3 == 1 ? 0.5 : rng.next_double();
    const Vec3 target = a + s * (b - a);
    const Vec3 origin = 4.0 * sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double()));
    // Aim at points the origin sees at more than a grazing angle: a ray towards a silhouette
    // point may rightly miss by the rounding of the aim point itself.
    if (glm::dot(glm::normalize(origin - target), glm::normalize(target)) < 0.2) continue;
    Hit h;
    ++cast;
    if (!scene->intersect(ray(origin, target - origin), h)) ++misses;
  }
  std::printf("watertightness: %d misses of %d rays aimed at shared edges and vertices\n", misses, rays);
  EXPECT_EQ(misses, 0);
}

struct PrecisionCase {
  const char* name;
  std::string shape;  // placed at x = offset
};

// Hit-point error against a long-double reference, for a unit sphere as a sphere, as a quadric and
// as a mesh (a flat quad, whose reference is its plane), moved from the origin to 1e6.
TEST(Robustness, PrecisionFarFromTheOrigin) {
  std::printf("%-8s %-10s %-14s %-14s %s\n", "shape", "offset", "max |p - ref|", "relative", "self-hits");
  for (const double offset : {0.0, 1e2, 1e4, 1e6}) {
    const std::string at = R"(, "transform": [{"translate": [)" + std::to_string(offset) + ", 0, 0]}]}";
    const std::vector<PrecisionCase> cases = {
        {"sphere", R"({"type": "sphere", "radius": 1)" + at},
        {"quadric", R"({"type": "quadric", "coefficients": [1,1,1,0,0,0,0,0,0,-1])" + at},
        {"mesh", R"({"type": "mesh", "positions": [-1,-1,1, 1,-1,1, 1,1,1, -1,1,1], "indices": [0,1,2, 0,2,3])" + at},
    };
    for (const auto& c : cases) {
      auto scene = single_shape(c.shape);
      Pcg32 rng(3);
      long double worst = 0;
      int self_hits = 0, hits = 0;
      for (int i = 0; i < 3000; ++i) {
        const Vec3 eye(offset + 0.3, 0.2, 10);
        const Vec3 aim(offset + 1.6 * rng.next_double() - 0.8, 1.6 * rng.next_double() - 0.8, 0);
        const Ray r = ray(eye, glm::normalize(aim - eye));
        Hit h;
        if (!scene->intersect(r, h)) continue;
        ++hits;
        // Reference: the exact surface nearest the computed point, in long double.
        const long double x = (long double)h.p.x - offset, y = h.p.y, z = h.p.z;
        long double err;
        if (std::string(c.name) == "mesh") err = std::fabs(z - 1.0L);
        else err = std::fabs(std::sqrt(x * x + y * y + z * z) - 1.0L);
        worst = std::max(worst, err);
        // A ray leaving the surface towards the outside must not hit it again.
        const Ray out = h.spawn(glm::normalize(h.ng + Vec3(0.3, 0.1, 0)));
        Hit again;
        if (scene->intersect(out, again)) ++self_hits;
      }
      ASSERT_GT(hits, 500) << c.name;
      const double scale = std::max(1.0, offset);
      std::printf("%-8s %-10g %-14.3Lg %-14.3Lg %d\n", c.name, offset, worst, worst / scale, self_hits);
      EXPECT_EQ(self_hits, 0) << c.name << " at " << offset;
      // Analytic shapes keep double precision relative to the offset; the mesh, float precision
      // of its vertices.
      EXPECT_LE(double(worst), (std::string(c.name) == "mesh" ? 1e-7 : 1e-14) * scale * 4) << c.name << " " << offset;
    }
  }
}

}  // namespace
}  // namespace glint::test
