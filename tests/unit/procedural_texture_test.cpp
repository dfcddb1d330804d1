// 2D and 3D procedural patterns: the box-filtered value against the exact average of the point-
// sampled pattern over the same box, point sampling at zero footprint, and alias error at the
// horizon against a many-sample reference.
#include "test_util.h"

#include "glint/kits/texturing/filtered_pattern.h"
#include "glint/math/sampling.h"
#include "glint/render/render.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

namespace glint::test {
namespace {

// The exact average over [lo, hi] (per axis) of a piecewise-constant pattern whose value changes
// only across the given planes: the mean of point samples at the cell midpoints, weighted by
// cell volume. Only point samples of the pattern enter, never its closed form.
double piecewise_average(const std::function<double(const Vec3&)>& point, const Vec3& lo, const Vec3& hi,
                         const std::array<std::vector<double>, 3>& breaks) {
  std::array<std::vector<double>, 3> edges;
  for (int a = 0; a < 3; ++a) {
    edges[a] = {lo[a]};
    for (double b : breaks[a])
      if (b > lo[a] && b < hi[a]) edges[a].push_back(b);
    edges[a].push_back(hi[a]);
    std::sort(edges[a].begin(), edges[a].end());
  }
  double sum = 0, volume = 0;
  for (size_t i = 0; i + 1 < edges[0].size(); ++i)
    for (size_t j = 0; j + 1 < edges[1].size(); ++j)
      for (size_t k = 0; k + 1 < edges[2].size(); ++k) {
        const Vec3 a(edges[0][i], edges[1][j], edges[2][k]), b(edges[0][i + 1], edges[1][j + 1], edges[2][k + 1]);
        const Vec3 size = b - a;
        double w = 1;
        for (int c = 0; c < 3; ++c) w *= hi[c] > lo[c] ? size[c] : 1.0;
        sum += w * point(0.5 * (a + b));
        volume += w;
      }
  return sum / volume;
}

// Positions k * period + offset near [lo, hi].
std::vector<double> lattice(double lo, double hi, double period, std::initializer_list<double> offsets) {
  std::vector<double> out;
  for (double k = std::floor(lo / period) - 1; k * period <= hi + period; ++k)
    for (double o : offsets) out.push_back(k * period + o);
  return out;
}

// A hit whose footprint box is [uv - h, uv + h] in uv and [p - d, p + d] in object space: the
// pixel steps are uv (2h.x, 0) and (0, 2h.y), and dp/du, dp/dv carry them into object space.
Hit footprint_hit(const Vec2& uv, const Vec2& h, const Vec3& p, const Vec3& dpdu, const Vec3& dpdv) {
  Hit hit;
  hit.uv = uv;
  hit.p = hit.p_object = p;
  hit.dpdu = hit.dpdu_object = dpdu;
  hit.dpdv = hit.dpdv_object = dpdv;
  hit.dudx = 2 * h.x;
  hit.dvdy = 2 * h.y;
  return hit;
}

TEST(ProceduralTexture, StripesAverageTheirPointSamplesOverTheFootprint) {
  const auto filtered = make_texture(R"({"type": "stripes", "width": 0.3, "uv_scale": [3, 1]})");
  const auto point = make_texture(R"({"type": "stripes", "width": 0.3, "uv_scale": [3, 1], "aa": false})");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> centre(-20, 20), width(0, 2);
  for (int i = 0; i < 200; ++i) {
    const Vec2 uv(centre(rng), centre(rng)), h(width(rng), width(rng));
    const double got = filtered->evaluate(footprint_hit(uv, h, Vec3(0.0), Vec3(1, 0, 0), Vec3(0, 1, 0))).x;
    // In s = 3u the box is [3(u - h), 3(u + h)]; stripe edges at k and k + 0.3.
    const auto sample = [&](const Vec3& q) {
      Hit hit;
      hit.uv = Vec2(q.x / 3, q.y);
      return point->evaluate(hit).x;
    };
    const double s0 = 3 * (uv.x - h.x), s1 = 3 * (uv.x + h.x);
    const double want =
        piecewise_average(sample, Vec3(s0, uv.y, 0), Vec3(s1, uv.y, 0), {lattice(s0, s1, 1, {0, 0.3}), {}, {}});
    ASSERT_NEAR(got, want, 1e-6) << "uv " << uv.x << " h " << h.x;
  }
  // One case by brute force, independent of where the edges are: 2e6 midpoint samples.
  const Vec2 uv(1.234, 0), h(0.77, 0);
  double sum = 0;
  const int n = 2000000;
  for (int i = 0; i < n; ++i) {
    Hit hit;
    hit.uv = Vec2(uv.x - h.x + 2 * h.x * (i + 0.5) / n, 0);
    sum += point->evaluate(hit).x;
  }
  EXPECT_NEAR(filtered->evaluate(footprint_hit(uv, h, Vec3(0.0), Vec3(1, 0, 0), Vec3(0, 1, 0))).x, sum / n, 1e-6);
}

TEST(ProceduralTexture, GridAveragesItsPointSamplesOverTheFootprint) {
  const std::string params = R"("line_width": 0.15, "uv_rotate": 90, "uv_offset": [0.2, 0.1])";
  const auto filtered = make_texture(R"({"type": "grid", "color1": 1, "color2": 0, )" + params + "}");
  const auto point = make_texture(R"({"type": "grid", "color1": 1, "color2": 0, "aa": false, )" + params + "}");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> centre(-10, 10), width(0, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Vec2 uv(centre(rng), centre(rng)), h(width(rng), width(rng));
    const double got = filtered->evaluate(footprint_hit(uv, h, Vec3(0.0), Vec3(1, 0, 0), Vec3(0, 1, 0))).x;
    // A quarter turn maps the box to st and keeps it axis-aligned; lines at k +- 0.075 in s and
    // t, i.e. (s - 0.2) = -v and (t - 0.1) = u.
    const auto sample = [&](const Vec3& q) {
      Hit hit;
      hit.uv = Vec2(q.x, q.y);
      return point->evaluate(hit).x;
    };
    const Vec3 lo(uv.x - h.x, uv.y - h.y, 0), hi(uv.x + h.x, uv.y + h.y, 0);
    std::vector<double> u_breaks, v_breaks;
    for (double b : lattice(lo.x + 0.1, hi.x + 0.1, 1, {-0.075, 0.075})) u_breaks.push_back(b - 0.1);
    for (double b : lattice(0.2 - hi.y, 0.2 - lo.y, 1, {-0.075, 0.075})) v_breaks.push_back(0.2 - b);
    const double want = piecewise_average(sample, lo, hi, {u_breaks, v_breaks, {}});
    ASSERT_NEAR(got, want, 1e-6) << "uv " << uv.x << ", " << uv.y;
  }
}

TEST(ProceduralTexture, CheckerAveragesItsPointSamplesOverTheObjectSpaceBox) {
  const auto filtered = make_texture(R"({"type": "checker", "color1": 1, "color2": 0, "size": 0.5, "aa": true})");
  const auto point = make_texture(R"({"type": "checker", "color1": 1, "color2": 0, "size": 0.5})");
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> centre(-5, 5), width(0, 0.8);
  for (int i = 0; i < 200; ++i) {
    const Vec3 p(centre(rng), centre(rng), centre(rng));
    // A tilted surface: the box spans all three axes.
    const Vec3 dpdu(width(rng), 0.3 * width(rng), 0), dpdv(0, width(rng), width(rng));
    const Hit hit = footprint_hit(Vec2(0.0), Vec2(0.5), p, dpdu, dpdv);  // pixel steps are dpdu and dpdv
    const Vec3 h = 0.5 * (glm::abs(dpdu) + glm::abs(dpdv));
    const auto sample = [&](const Vec3& q) {
      Hit s;
      s.p_object = q;
      return point->evaluate(s).x;
    };
    std::array<std::vector<double>, 3> breaks;
    for (int a = 0; a < 3; ++a) breaks[a] = lattice(p[a] - h[a], p[a] + h[a], 0.5, {-0.5e-10});
    ASSERT_NEAR(filtered->evaluate(hit).x, piecewise_average(sample, p - h, p + h, breaks), 1e-6);
  }
}

TEST(ProceduralTexture, ACheckersTransformPlacesItsCells) {
  // Cells stretched 2 along x and turned 90 degrees about z: (1.5, 0.5, 0.5) turns back to
  // (0.5, -1.5, 0.5) and unstretches to (0.25, -1.5, 0.5): floor sum -2, even.
  const auto plain = make_texture(R"({"type": "checker", "color1": 1, "color2": 0})");
  const auto placed = make_texture(R"({"type": "checker", "color1": 1, "color2": 0,
      "transform": [{"scale": [2, 1, 1]}, {"rotate": {"axis": [0, 0, 1], "angle": 90}}]})");
  Hit hit;
  hit.p_object = Vec3(1.5, 0.5, 0.5);
  EXPECT_EQ(plain->evaluate(hit).x, 0.0);  // floor sum 1: odd
  EXPECT_EQ(placed->evaluate(hit).x, 1.0);
  hit.p_object = Vec3(0.5, 1.5, 0.5);  // back to (1.5, -0.5, 0.5), unstretched (0.75, -0.5, 0.5): odd
  EXPECT_EQ(placed->evaluate(hit).x, 0.0);
}

TEST(ProceduralTexture, HexagonsOfSideOneTileInThreeColours) {
  // POV-Ray's documentation: color1's hexagon at the origin, color2's next to it in +z, color3's
  // to either side, side 1 (so the neighbours' centres are sqrt 3 away), rods along y.
  const auto hex = make_texture(R"({"type": "hexagon", "color1": 0, "color2": 1, "color3": 2})");
  const auto at = [&](double x, double z, double y = 0) {
    Hit hit;
    hit.p_object = Vec3(x, y, z);
    return hex->evaluate(hit).x;
  };
  const double s3 = std::sqrt(3.0);
  EXPECT_EQ(at(0, 0), 0);
  EXPECT_EQ(at(0, 0, 100), 0);
  EXPECT_EQ(at(0, s3), 1);
  EXPECT_EQ(at(1.5, s3 / 2), 2);
  EXPECT_EQ(at(-1.5, s3 / 2), 2);
  // The hexagon's corners lie 1 from its centre on the x axis, its edges sqrt 3 / 2 away in z.
  EXPECT_EQ(at(0.99, 0), 0);
  EXPECT_EQ(at(0, 0.86), 0);
  EXPECT_EQ(at(0, 0.87), 1);
  EXPECT_EQ(at(0.49, 0.86), 0);
  // Every neighbour of every hexagon differs from it, far from the origin too.
  const Vec3 steps[6] = {{0, 0, s3}, {0, 0, -s3}, {1.5, 0, s3 / 2}, {1.5, 0, -s3 / 2}, {-1.5, 0, s3 / 2}, {-1.5, 0, -s3 / 2}};
  for (int i = -7; i <= 7; ++i)
    for (int j = -7; j <= 7; ++j) {
      const Vec3 c = double(i) * Vec3(0, 0, s3) + double(j) * Vec3(1.5, 0, s3 / 2);
      for (const Vec3& d : steps) EXPECT_NE(at(c.x, c.z), at(c.x + d.x, c.z + d.z)) << i << " " << j;
    }
}

TEST(ProceduralTexture, ShapePatternsFollowPovRaysDefinitions) {
  // POV-Ray's documentation gives each as a formula; a map from 0 to 1 shows the value itself.
  const auto value = [](const std::string& type, const Vec3& q) {
    const auto t = make_texture(R"({"type": ")" + type + R"(", "color_map": [[0, 0], [1, 1]]})");
    Hit hit;
    hit.p_object = q;
    return t->evaluate(hit).x;
  };
  EXPECT_NEAR(value("onion", Vec3(0, 2.3, 0)), 0.3, 1e-12);
  EXPECT_NEAR(value("onion", Vec3(0.6, 0, 0.8)), 0.0, 1e-12);  // |q| = 1: the next shell begins
  EXPECT_NEAR(value("spherical", Vec3(0.3, 0, 0.4)), 0.5, 1e-12);
  EXPECT_NEAR(value("spherical", Vec3(3, 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(value("cylindrical", Vec3(0.6, 9, 0)), 0.4, 1e-12);
  EXPECT_NEAR(value("planar", Vec3(5, -0.25, 7)), 0.75, 1e-12);
  EXPECT_NEAR(value("boxed", Vec3(0.1, -0.7, 0.2)), 0.3, 1e-12);
  // radial turns from +x (0) through -z (0.25), -x (0.5) and +z (0.75).
  EXPECT_NEAR(value("radial", Vec3(1, 3, 0)), 0.0, 1e-12);
  EXPECT_NEAR(value("radial", Vec3(0, 0, -2)), 0.25, 1e-12);
  EXPECT_NEAR(value("radial", Vec3(-1, 0, 0)), 0.5, 1e-12);
  EXPECT_NEAR(value("radial", Vec3(0, 0, 1)), 0.75, 1e-12);
  const double s = (std::sin(1.0) + std::sin(-2.0) + std::sin(0.5)) / 3;
  EXPECT_NEAR(value("leopard", Vec3(1, -2, 0.5)), s * s, 1e-12);
  // spiral1 (one arm, under its default triangle wave): r + z + theta / 2 pi + 1/4 is 0.4 at
  // (0, -0.3, 0.1), where theta = -pi / 2, and 0.8 after the fold; a quarter turn on, 0.65 ->
  // 0.7.
  EXPECT_NEAR(value("spiral1", Vec3(0, -0.3, 0.1)), 0.8, 1e-9);
  EXPECT_NEAR(value("spiral1", Vec3(0.3, 0, 0.1)), 0.7, 1e-9);
}


// A colour map's stop may be a texture (POV-Ray's pigment_map): between two stops the pattern
// blends the two textures' colours at the same point, as it blends colours.
TEST(ProceduralTexture, ColourMapStopsMayBeTextures) {
  const auto t = make_texture(R"({"type": "gradient", "color_map": [
      [0.2, {"type": "checker", "color1": [1, 0, 0], "color2": [0, 0, 1]}],
      [0.6, [0, 1, 0]],
      [0.6, {"type": "gradient", "direction": [0, 1, 0], "color_map": [[0, 0], [1, 4]]}]]})");
  auto at = [&](const Vec3& q) {
    Hit hit;
    hit.p_object = q;
    return t->evaluate(hit);
  };
  // Below the first stop: the checker itself (even cell red, odd cell blue).
  EXPECT_EQ(at(Vec3(0.1, 0.5, 0.5)), Color(1, 0, 0));
  EXPECT_EQ(at(Vec3(0.1, 1.5, 0.5)), Color(0, 0, 1));
  // Halfway from the checker to green: half of each.
  const Color mid = at(Vec3(0.4, 1.5, 0.5));
  EXPECT_NEAR(mid.x, 0.0, 1e-12);
  EXPECT_NEAR(mid.y, 0.5, 1e-12);
  EXPECT_NEAR(mid.z, 0.5, 1e-12);
  // Past the sharp step at 0.6: the nested gradient along y, its value 0.25 * 4.
  EXPECT_NEAR(at(Vec3(0.8, 0.25, 0)).x, 1.0, 1e-12);
  // A texture stop that is not a texture is refused by its own schema.
  EXPECT_THROW(make_texture(R"({"type": "gradient", "color_map": [[0, {"type": "nothing"}]]})"), SceneError);
  EXPECT_THROW(make_texture(R"({"type": "gradient", "color_map": [[0, "red"]]})"), SceneError);
}
// A function texture computes its expression at the pattern point and reads its inputs at the
// points the expression names; a bad expression is refused with the character it stops at.
TEST(ProceduralTexture, FunctionEvaluatesItsExpressionAndInputs) {
  const auto t = make_texture(R"J({"type": "function", "frequency": 0, "scale": 2,
      "expression": "x * y + input(0, 1, z, 0, 0)",
      "inputs": [{"type": "gradient", "color_map": [[0, [0, 0, 0]], [1, [0, 0.5, 0]]]}],
      "color_map": [[0, 0], [1, 1]]})J");
  Hit hit;
  hit.p_object = Vec3(1, 0.8, 1.2);  // the pattern point is half of it: (0.5, 0.4, 0.6)
  // 0.5 * 0.4 + the gradient's green at x = 0.6: 0.3.
  EXPECT_NEAR(t->evaluate(hit).x, 0.2 + 0.3, 1e-12);
  try {
    make_texture(R"J({"type": "function", "expression": "x + * y"})J");
    ADD_FAILURE() << "a bad expression was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("\"expression\": unexpected \"*\" (at character 5)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_texture(R"J({"type": "function", "expression": "input(1, 0, x, y, z)", "inputs": [1]})J"), SceneError);
}

TEST(ProceduralTexture, BrickAveragesItsPointSamplesOverTheObjectSpaceBox) {
  const std::string params = R"("color1": 0, "color2": 1, "brick_size": [2, 0.7, 1.3], "mortar": 0.1)";
  const auto filtered = make_texture(R"({"type": "brick", )" + params + "}");
  const auto point = make_texture(R"({"type": "brick", "aa": false, )" + params + "}");
  const double shift = 0.1, W = 2, H = 0.7, D = 1.3, m = 0.1;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> centre(-6, 6), width(0, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Vec3 p(centre(rng), centre(rng), centre(rng));
    const Vec3 dpdu(width(rng), 0.5 * width(rng), 0), dpdv(0, width(rng), width(rng));
    const Hit hit = footprint_hit(Vec2(0.0), Vec2(0.5), p, dpdu, dpdv);
    const Vec3 h = 0.5 * (glm::abs(dpdu) + glm::abs(dpdv));
    const auto sample = [&](const Vec3& q) {
      Hit s;
      s.p_object = q;
      return point->evaluate(s).x;
    };
    std::array<std::vector<double>, 3> breaks = {
        lattice(p.x - h.x, p.x + h.x, W, {-shift, m - shift, 0.5 * W - shift, 0.5 * W + m - shift}),
        lattice(p.y - h.y, p.y + h.y, H, {-shift, m - shift}),
        lattice(p.z - h.z, p.z + h.z, D, {-shift, m - shift, 0.5 * D - shift, 0.5 * D + m - shift})};
    ASSERT_NEAR(filtered->evaluate(hit).x, piecewise_average(sample, p - h, p + h, breaks), 1e-6);
  }
}

TEST(ProceduralTexture, ZeroFootprintPointSamplesExactly) {
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {R"({"type": "stripes", "uv_rotate": 30})", R"({"type": "stripes", "uv_rotate": 30, "aa": false})"},
      {R"({"type": "grid"})", R"({"type": "grid", "aa": false})"},
      {R"({"type": "brick"})", R"({"type": "brick", "aa": false})"},
      {R"({"type": "checker", "aa": true})", R"({"type": "checker"})"},
  };
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(-30, 30);
  for (const auto& [a, b] : pairs) {
    const auto filtered = make_texture(a), point = make_texture(b);
    for (int i = 0; i < 10000; ++i) {
      Hit hit;
      hit.uv = Vec2(x(rng), x(rng));
      hit.p_object = Vec3(x(rng), x(rng), x(rng));
      hit.dpdu_object = Vec3(1, 0, 0);
      ASSERT_EQ(filtered->evaluate(hit), point->evaluate(hit)) << a;
    }
  }
}

// Stripes on a plane to the horizon: 1 sample per pixel with and without the box filter, against
// 256 samples per pixel of the point-sampled pattern, all through a box pixel filter.
std::string horizon_scene(bool aa) {
  return R"({"film": {"width": 96, "height": 64, "filter": "box"},
    "camera": {"type": "pinhole", "position": [0, 1, 0], "look_at": [0, 0.6, -10], "fov": 50},
    "ambient_light": 1,
    "materials": {"floor": {"type": "phong", "ambient": 1, "diffuse": 0,
      "color": {"type": "stripes", "color1": 1, "color2": 0, "uv_scale": [4, 4], "uv_rotate": 20, "aa": )" +
         std::string(aa ? "true" : "false") + R"(}}},
    "shapes": [{"type": "plane", "normal": [0, 1, 0], "material": "floor"}]})";
}

double rmse(const Film& a, const Film& b) {
  double sum = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) sum += sqr(a.at(x, y).rgb.x - b.at(x, y).rgb.x);
  return std::sqrt(sum / (a.width() * a.height()));
}

Film render(const Scene& scene, int spp) {
  FilmSettings settings = scene.film;
  settings.spp = spp;
  return render_image(scene, settings, Film::whole(settings));
}

TEST(ProceduralTexture, BoxFilteringRemovesMostAliasingAtTheHorizon) {
  auto filtered = scene_from_json(horizon_scene(true)), point = scene_from_json(horizon_scene(false));
  const Film reference = render(*point, 256);
  const double with_aa = rmse(render(*filtered, 1), reference), without = rmse(render(*point, 1), reference);
  std::printf("stripes to the horizon, RMSE against 256 spp: box-filtered %.4f, point-sampled %.4f (1 spp)\n",
              with_aa, without);
  EXPECT_LT(with_aa, 0.4 * without);
}

}  // namespace
}  // namespace glint::test
