// POV-Ray's area lights (kits/shading/shadow_grid.h): the weights the quad-tree gives each grid
// point and the rays adaptive sampling spends, against POV-Ray 3.7 renders (docs/povray_model.md
// section 2); where circular and oriented grids put their points; jitter that repeats; and the
// point and spot lights' area parameters, through a whole render.
#include "integrator_test_util.h"
#include "test_util.h"

#include "glint/kits/shading/shadow_grid.h"

namespace glint::test {
namespace {

ShadowGrid square_grid(int n, int adaptive = 100) {
  ShadowGrid g;
  g.axis1 = Vec3(4, 0, 0);
  g.axis2 = Vec3(0, 0, 4);
  g.size1 = g.size2 = n;
  g.adaptive = adaptive;
  return g;
}

// The weight the quad-tree gives grid point (i, j): the shadow factor when only it is lit.
double weight_of(const ShadowGrid& g, int i, int j) {
  const auto coordinate = [](int k, int n) { return n > 1 ? double(k) / (n - 1) - 0.5 : 0.0; };
  const Vec3 lit = shadow_grid_point(g, Vec3(0), Vec3(0, -10, 0), coordinate(i, g.size1), coordinate(j, g.size2));
  return shadow_grid_transmittance(g, Vec3(0), Vec3(0, -10, 0), 0, [&](const Vec3& to) {
           return glm::length(to - lit) < 1e-9 ? Color(1.0) : Color(0.0);
         }).x;
}

TEST(ShadowGrid, WeightsAreThoseOfPovRaysQuadTree) {
  // Measured on POV-Ray 3.7 (a small opaque disc between an area light and a floor, one dip per
  // grid point): an odd grid shares its middle lines between halves, so its weights are the
  // products of 1/8, 1/4, 1/4, 1/4, 1/8 (5 x 5) or 1/4, 1/2, 1/4 (3 x 3); an even one splits its
  // middle cell, and 4 x 4 weighs every point 1/16.
  const double w5[5] = {1.0 / 8, 1.0 / 4, 1.0 / 4, 1.0 / 4, 1.0 / 8};
  const double w3[3] = {1.0 / 4, 1.0 / 2, 1.0 / 4};
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) EXPECT_NEAR(weight_of(square_grid(5), i, j), w5[i] * w5[j], 1e-12) << i << ", " << j;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(weight_of(square_grid(3), i, j), w3[i] * w3[j], 1e-12);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(weight_of(square_grid(4), i, j), 1.0 / 16, 1e-12);
  // A linear light (17 x 1) and an unlit grid.
  ShadowGrid line = square_grid(17);
  line.size2 = 1;
  double total = 0;
  for (int i = 0; i < 17; ++i) total += weight_of(line, i, 0);
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_EQ(shadow_grid_transmittance(square_grid(5), Vec3(0), Vec3(1), 0, [](const Vec3&) { return Color(0.0); }).x, 0);
}

TEST(ShadowGrid, AdaptiveSamplingSpendsTheDocumentedRays) {
  // POV-Ray's documentation: with the light in full view, adaptive 0 shoots 4 rays, 1 shoots 9,
  // 2 shoots 25, and never more than the grid has.
  const auto rays = [](int n, int adaptive) {
    int count = 0;
    const Color c = shadow_grid_transmittance(square_grid(n, adaptive), Vec3(0), Vec3(0, -5, 0), 0, [&](const Vec3&) {
      ++count;
      return Color(1.0);
    });
    EXPECT_EQ(c.x, 1.0);
    return count;
  };
  EXPECT_EQ(rays(17, 0), 4);
  EXPECT_EQ(rays(17, 1), 9);
  EXPECT_EQ(rays(17, 2), 25);
  EXPECT_EQ(rays(4, 3), 16);
  EXPECT_EQ(rays(17, 100), 17 * 17);
  // Corners that agree hide what lies between them at adaptive 0; one level of forced splits sees
  // the blocked middle, and corners that differ by more than 0.1 always split.
  const auto middle_blocked = [](const Vec3& to) { return glm::length(to) < 1e-9 ? Color(0.0) : Color(1.0); };
  EXPECT_EQ(shadow_grid_transmittance(square_grid(3, 0), Vec3(0), Vec3(0, -5, 0), 0, middle_blocked).x, 1.0);
  EXPECT_NEAR(shadow_grid_transmittance(square_grid(3, 1), Vec3(0), Vec3(0, -5, 0), 0, middle_blocked).x, 0.75, 1e-12);
  const auto half_blocked = [](const Vec3& to) { return to.x > 0 ? Color(0.0) : Color(1.0); };
  EXPECT_NEAR(shadow_grid_transmittance(square_grid(5, 0), Vec3(0), Vec3(0, -5, 0), 0, half_blocked).x,
              1.0 / 8 + 1.0 / 4 + 1.0 / 4, 1e-12);  // the columns at x = -2, -1 and 0
}

TEST(ShadowGrid, CircularGridsStretchRadiallyAndOrientedOnesFaceThePoint) {
  ShadowGrid g = square_grid(5);
  g.circular = true;
  // Measured on POV-Ray 3.7: the 5 x 5 circular grid's point (1, 0.5) of the unit square lies at
  // (0.895, 0.449) of the radius, on the rim along its own direction; (0.5, 0.5) at 0.707 x 0.5.
  const Vec3 edge = shadow_grid_point(g, Vec3(0), Vec3(0, -1, 0), 0.5, 0.25);
  EXPECT_NEAR(edge.x, 2 * 0.894427, 1e-5);
  EXPECT_NEAR(edge.z, 2 * 0.447214, 1e-5);
  const Vec3 inner = shadow_grid_point(g, Vec3(0), Vec3(0, -1, 0), 0.25, 0.25);
  EXPECT_NEAR(glm::length(inner), 1.0, 1e-12);
  EXPECT_EQ(shadow_grid_point(g, Vec3(1, 2, 3), Vec3(0), 0, 0), Vec3(1, 2, 3));
  // Oriented: every point keeps its distance from the centre and lies in the plane facing p.
  g.orient = true;
  const Vec3 center(1, 2, 3), p(4, -1, 7);
  for (double a : {-0.5, -0.2, 0.5})
    for (double b : {-0.5, 0.1, 0.5}) {
      const Vec3 q = shadow_grid_point(g, center, p, a, b);
      const Vec3 flat = shadow_grid_point(g, center, center + Vec3(0, -1, 0), a, b);
      EXPECT_NEAR(glm::dot(q - center, glm::normalize(p - center)), 0, 1e-12);
      EXPECT_NEAR(glm::length(q - center), glm::length(flat - center), 1e-12);
    }
}

TEST(ShadowGrid, JitterStaysInItsCellAndRepeatsForASeed) {
  ShadowGrid g = square_grid(5);
  g.jitter = true;
  std::vector<Vec3> first, again, other;
  const auto record = [](std::vector<Vec3>& out) {
    return [&out](const Vec3& to) {
      out.push_back(to);
      return Color(1.0);
    };
  };
  shadow_grid_transmittance(g, Vec3(0), Vec3(0, -5, 0), 7, record(first));
  shadow_grid_transmittance(g, Vec3(0), Vec3(0, -5, 0), 7, record(again));
  shadow_grid_transmittance(g, Vec3(0), Vec3(0, -5, 0), 8, record(other));
  ASSERT_EQ(first.size(), 25u);
  EXPECT_EQ(first, again);
  EXPECT_NE(first, other);
  for (const Vec3& q : first) {
    // Within half a cell (spacing 1) of a grid point.
    EXPECT_LE(std::abs(q.x - std::round(q.x)), 0.5);
    EXPECT_LE(std::abs(q.z - std::round(q.z)), 0.5);
    EXPECT_EQ(q.y, 0);
  }
}

// A white floor under an area light at height 10, half of whose light a wall at x = 0 stops.
std::string penumbra_scene(const std::string& light_extra, const std::string& integrator = "whitted") {
  return R"({"film": {"width": 1, "height": 1}, "integrator": {"type": ")" + integrator + R"("},
    "camera": {"type": "pinhole", "position": [0.5, 1, 0.0001], "look_at": [0.5, 0, 0], "fov": 0.01},
    "materials": {"white": {"type": "phong", "color": 1, "ambient": 0, "diffuse": 1}},
    "shapes": [{"type": "plane", "material": "white"},
               {"type": "box", "min": [0, 4.9, -50], "max": [50, 5, 50], "material": "white"}],
    "lights": [{"type": "point", "position": [0, 10, 0], "area_size": [5, 5], "area_axis1": [4, 0, 0],
                "area_axis2": [0, 0, 4])" + light_extra + R"(}]})";
}

TEST(ShadowGrid, AnAreaLightShadesFromItsCentreAndShadowsOverItsGrid) {
  // Seen from x = 0.5 the wall's edge (at x = 0, height 5) passes the grid's columns with
  // x < -0.5: -2 and -1, of weights 1/8 and 1/4. Shading is from the centre: cos = 10 / |(-0.5, 10)|.
  const double cos_center = 10 / std::sqrt(100.25);
  for (const char* integrator : {"whitted", "distributed"}) {
    auto scene = scene_from_json(penumbra_scene("", integrator));
    EXPECT_NEAR(render_film(*scene).at(0, 0).rgb.x, 0.375 * cos_center, 1e-6) << integrator;
  }
  // With area_illumination each point shades from its own direction; the shadow stays the grid's.
  auto spread = scene_from_json(penumbra_scene(R"(, "area_illumination": true)"));
  double shading = 0;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const Vec3 to = Vec3(i - 2.0, 10, j - 2.0) - Vec3(0.5, 0, 0);
      shading += to.y / glm::length(to) / 25;
    }
  EXPECT_NEAR(render_film(*spread).at(0, 0).rgb.x, 0.375 * shading, 1e-6);
}

TEST(ShadowGrid, AreaParametersAreCheckedAndSampledOverTheArea) {
  auto scene = scene_from_json(penumbra_scene(""));
  const Light& light = *scene->lights()[0];
  ASSERT_NE(light.shadow_grid(), nullptr);
  EXPECT_EQ(light.sample(Vec3(0), Vec2(0.5)).position, Vec3(0, 10, 0));
  EXPECT_EQ(light.sample(Vec3(0), Vec2(0, 1)).position, Vec3(-2, 10, 2));
  EXPECT_NE(scene_error(R"({"camera": {"type": "pinhole"}, "lights": [{"type": "point", "position": [0, 1, 0],
      "area_axis1": [1, 0, 0]}]})").find("area_size"), std::string::npos);
  EXPECT_NE(scene_error(R"({"camera": {"type": "pinhole"}, "lights": [{"type": "spot", "position": [0, 1, 0],
      "direction": [0, -1, 0], "area_size": [3, 3], "area_axis1": [1, 0, 0], "area_axis2": [0, 0, 1],
      "orient": true}]})").find("circular"), std::string::npos);
  EXPECT_NE(scene_error(R"({"camera": {"type": "pinhole"}, "lights": [{"type": "point", "position": [0, 1, 0],
      "area_size": [3, 3], "area_axis1": [1, 0, 0], "area_axis2": [0, 0, 2], "circular": true,
      "orient": true}]})").find("equal length"), std::string::npos);
}

}  // namespace
}  // namespace glint::test
