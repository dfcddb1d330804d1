// Ear clipping against areas known in closed form, and the text shape against a font's glyph:
// its placement, caps, walls and holes.
#include "test_util.h"

#include "../../plugins/shapes/polygon_triangulation.h"

#include <filesystem>

namespace glint::test {
namespace {

double area_of(const std::vector<Vec2>& pts, const std::vector<std::array<uint32_t, 3>>& triangles, int* clockwise) {
  double sum = 0;
  for (const auto& t : triangles) {
    const double a2 = signed_area2({pts[t[0]], pts[t[1]], pts[t[2]]});
    if (a2 < 0) ++*clockwise;
    sum += a2 / 2;
  }
  return sum;
}

TEST(Triangulation, ASquareWithTwoHolesIsCoveredExactlyOnce) {
  const std::vector<Vec2> outline = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  const std::vector<std::vector<Vec2>> holes = {{{0.5, 0.5}, {0.5, 2.5}, {1.5, 2.5}, {1.5, 0.5}},
                                                {{2.5, 1}, {2.5, 2}, {3.5, 2}, {3.5, 1}}};
  std::vector<Vec2> pts = outline;
  for (const auto& h : holes) pts.insert(pts.end(), h.begin(), h.end());
  const auto triangles = triangulate_polygon(outline, holes);
  int clockwise = 0;
  EXPECT_NEAR(area_of(pts, triangles, &clockwise), 12 - 2 - 1, 1e-12);
  EXPECT_EQ(clockwise, 0);
  EXPECT_EQ(triangles.size(), pts.size() + 2 * holes.size() - 2);  // n + 2h - 2 for a polygon with holes
}

TEST(Triangulation, ConcaveOutlinesKeepTheirArea) {
  // A star of 7 points and a comb: every triangle inside, none turned over.
  std::vector<Vec2> star;
  for (int i = 0; i < 14; ++i) {
    const double r = i % 2 ? 0.4 : 1.0, a = 2 * kPi * i / 14;
    star.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  const std::vector<Vec2> comb = {{0, 0}, {5, 0}, {5, 3}, {4, 3}, {4, 1}, {3, 1}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  for (const auto& loop : {star, comb}) {
    int clockwise = 0;
    const auto triangles = triangulate_polygon(loop, {});
    EXPECT_NEAR(area_of(loop, triangles, &clockwise), signed_area2(loop) / 2, 1e-12);
    EXPECT_EQ(clockwise, 0);
    EXPECT_EQ(triangles.size(), loop.size() - 2);
  }
}

// POV-Ray's Times Roman, where the distribution installs it.
std::filesystem::path times_roman() {
  for (const char* dir : {"/usr/share/povray-3.7/include", "/usr/share/fonts/truetype/povray"}) {
    const std::filesystem::path p = std::filesystem::path(dir) / "timrom.ttf";
    if (std::filesystem::exists(p)) return p;
  }
  return {};
}

TEST(Text, AGlyphStandsOnTheBaselineFromTheOriginWithItsHoles) {
  const auto font = times_roman();
  if (font.empty()) GTEST_SKIP() << "timrom.ttf (POV-Ray's include folder) is not installed";
  auto scene = single_shape(R"({"type": "text", "font": ")" + font.string() + R"(", "text": "o", "thickness": 0.5})");
  const Bounds3 b = scene->bounds();
  EXPECT_NEAR(b.lo.x, 0, 1e-9);  // the first glyph's left edge at the origin
  EXPECT_NEAR(b.lo.z, -0.5, 1e-9);
  EXPECT_NEAR(b.hi.z, 0, 1e-9);
  EXPECT_LT(b.lo.y, 0);  // the o's overshoot below the baseline
  EXPECT_GT(b.hi.y, 0.4);
  EXPECT_LT(b.hi.y, 0.5);
  const double cx = 0.5 * (b.lo.x + b.hi.x), cy = 0.5 * (b.lo.y + b.hi.y);
  Hit h;
  // Through the o's counter: nothing. On its ring: the face, facing the camera.
  EXPECT_FALSE(scene->intersect(ray(Vec3(cx, cy, 5), Vec3(0, 0, -1)), h));
  ASSERT_TRUE(scene->intersect(ray(Vec3(b.lo.x + 0.03, cy, 5), Vec3(0, 0, -1)), h));
  EXPECT_NEAR(h.p.z, 0, 1e-6);
  EXPECT_NEAR(glm::length(h.ng - Vec3(0, 0, 1)), 0, 1e-9);
  // From the side, along +x at mid-depth: the outer wall, its normal pointing back at the ray.
  ASSERT_TRUE(scene->intersect(ray(Vec3(-1, cy, -0.25), Vec3(1, 0, 0)), h));
  EXPECT_NEAR(h.p.x, b.lo.x, 1e-3);
  EXPECT_LT(h.ns.x, -0.99);
  // The back cap faces -z.
  ASSERT_TRUE(scene->intersect(ray(Vec3(b.lo.x + 0.03, cy, -5), Vec3(0, 0, 1)), h));
  EXPECT_NEAR(h.p.z, -0.5, 1e-6);
  EXPECT_NEAR(glm::length(h.ng - Vec3(0, 0, -1)), 0, 1e-9);
}

TEST(Text, EveryGlyphsCapsCoverItsOutlineOnce) {
  // The front cap's area against the outline's own (the walls' edges at z = 0, outlines counter-
  // clockwise and holes clockwise): a cap that missed a piece or covered one twice would differ.
  const auto font = times_roman();
  if (font.empty()) GTEST_SKIP() << "timrom.ttf is not installed";
  const std::string text = "ABDOPQRabdegopq8096@%&$#";
  auto scene = single_shape(R"({"type": "text", "font": ")" + font.string() + R"(", "text": ")" + text + R"("})");
  const Json g = scene->shapes()[0]->geometry_json();
  const auto& pos = g["positions"];
  const auto& idx = g["indices"];
  auto at = [&](size_t i) { return Vec3(pos[3 * i].get<double>(), pos[3 * i + 1].get<double>(), pos[3 * i + 2].get<double>()); };
  double cap = 0, outline = 0;
  for (size_t t = 0; t < idx.size(); t += 3) {
    const Vec3 p[3] = {at(idx[t].get<size_t>()), at(idx[t + 1].get<size_t>()), at(idx[t + 2].get<size_t>())};
    const Vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
    if (n.z > 0 && std::abs(p[0].z) < 1e-6) cap += n.z / 2;  // the front cap
    if (std::abs(n.z) > 1e-9 * glm::length(n)) continue;
    for (int i = 0; i < 3; ++i) {
      const Vec3 &a = p[i], &b = p[(i + 1) % 3];
      // A wall's quad (a0, a1, b1), (a0, b1, b0): its edge on the face runs b0 -> a0.
      if (std::abs(a.z) < 1e-6 && std::abs(b.z) < 1e-6) outline -= (a.x * b.y - b.x * a.y) / 2;
    }
  }
  std::printf("text caps %.6f, outlines %.6f\n", cap, outline);
  EXPECT_GT(cap, 1.0);
  EXPECT_NEAR(cap, outline, 1e-5 * cap);
}

TEST(Text, TheStringAdvancesAndBadFontsAreNamed) {
  const auto font = times_roman();
  if (font.empty()) GTEST_SKIP() << "timrom.ttf is not installed";
  auto one = single_shape(R"({"type": "text", "font": ")" + font.string() + R"(", "text": "H"})");
  auto two = single_shape(R"({"type": "text", "font": ")" + font.string() + R"(", "text": "HH", "offset": [0.25, 0, 0]})");
  const double w1 = one->bounds().hi.x, w2 = two->bounds().hi.x;
  EXPECT_GT(w2, 2 * w1 + 0.25 - 0.1);  // the second H one advance (plus the offset) further on
  EXPECT_LT(w2, 2 * w1 + 0.25 + 0.1);
  EXPECT_NE(scene_error(R"({"camera": {"type": "pinhole"}, "shapes": [{"type": "text", "font": "/dev/null", "text": "a"}]})")
                .find("not a font"),
            std::string::npos);
}

}  // namespace
}  // namespace glint::test
