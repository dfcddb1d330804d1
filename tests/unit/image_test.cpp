// Output: linear EXR round trip with AOVs, PNG through the OCIO display/view, atomic writes.
#include "test_util.h"

#include "glint/render/color.h"
#include "glint/render/film_parts.h"
#include "glint/render/image_io.h"

#include <unistd.h>

namespace glint::test {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("glint-test-" + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}

Film test_film() {
  FilmSettings s;
  s.width = 3;
  s.height = 2;
  s.aov_depth = s.aov_normal = true;
  Film f(s);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      PixelValue v;
      v.rgb = Color(0.18, 0.5 * x, 2.0 + y);
      v.depth = 1.5 + x;
      v.normal = Vec3(0, 1, 0);
      f.set(x, y, v);
    }
  return f;
}

// The film stores sums in 96 bits: the largest a pixel can reach (kMaxSpp samples of 2^62, of
// either sign) and the smallest steps come back exactly, with and without the AOV store.
TEST(Image, FilmSumsKeepEveryBitAPixelCanReach) {
  const __int128 extreme = static_cast<__int128>(PixelSum::kMaxSpp) << 62;
  const __int128 values[] = {0, 1, -1, extreme, -extreme, extreme - 12345, (static_cast<__int128>(1) << 64) + 7};
  for (bool aovs : {false, true}) {
    FilmSettings s;
    s.width = 7;
    s.height = 1;
    s.aov_albedo = aovs;
    Film film(s);
    for (int x = 0; x < 7; ++x) {
      PixelSum p{};
      for (int c = 0; c < 3; ++c) p.rgb[c] = p.albedo[c] = (c == 1 ? -1 : 1) * values[x];
      p.count = uint32_t(PixelSum::kMaxSpp);
      p.has_first = x % 2;
      film.set_sum(x, 0, p);
    }
    for (int x = 0; x < 7; ++x) {
      const PixelSum p = film.sum(x, 0);
      for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(p.rgb[c] == (c == 1 ? -1 : 1) * values[x]) << x << " " << c;
        EXPECT_TRUE(p.albedo[c] == (aovs ? (c == 1 ? -1 : 1) * values[x] : 0)) << x << " " << c;
      }
      EXPECT_EQ(p.count, uint32_t(PixelSum::kMaxSpp));
      EXPECT_EQ(p.has_first, bool(x % 2));
    }
  }
}

// A farm part round-trips bit for bit, and one whose sums exceed what its samples can add to
// (a damaged or forged file) is refused before it reaches a merge.
TEST(Image, FilmPartsRoundTripAndImpossibleSumsAreRefused) {
  FilmSettings s;
  s.width = 4;
  s.height = 3;
  s.spp = 8;
  const FilmRegion region{1, 1, 3, 3, 2, 6};
  FilmPart part{"hash", 99, "samples 2-5", Film(s, region)};
  for (int y = 1; y < 3; ++y)
    for (int x = 1; x < 3; ++x) {
      PixelSum p{};
      for (int k = 0; k < 4; ++k) p.add(Color(0.1 * x, -2.5, 1e6 * y));
      part.film.set_sum(x, y, p);
    }
  const auto path = temp_dir() / "part.exr";
  write_film_part(part, path);
  const FilmPart back = read_film_part(path);
  EXPECT_EQ(back.scene_hash, "hash");
  EXPECT_EQ(back.seed, 99u);
  EXPECT_EQ(back.film.region(), region);
  for (int y = 1; y < 3; ++y)
    for (int x = 1; x < 3; ++x)
      for (int c = 0; c < 3; ++c) EXPECT_TRUE(back.film.sum(x, y).rgb[c] == part.film.sum(x, y).rgb[c]);

  PixelSum forged = part.film.sum(2, 2);
  forged.rgb[0] = static_cast<__int128>(forged.count) << 63;  // more than count samples of 2^62
  part.film.set_sum(2, 2, forged);
  write_film_part(part, path);
  try {
    read_film_part(path);
    FAIL() << "a part with impossible sums was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("pixel (2, 2) holds sums its samples cannot add to"), std::string::npos)
        << e.what();
  }
}

TEST(Image, ExrKeepsLinearValuesAndAovChannels) {
  const ColorManager colors;
  const auto path = temp_dir() / "film.exr";
  write_film(test_film(), path, colors);
  const Image img = read_image(path);
  ASSERT_EQ(img.channels, 7);
  EXPECT_EQ(img.channel_names, (std::vector<std::string>{"R", "G", "B", "Z", "N.X", "N.Y", "N.Z"}));
  EXPECT_FLOAT_EQ(img.at(2, 1, 0), 0.18f);
  EXPECT_FLOAT_EQ(img.at(2, 1, 1), 1.0f);
  EXPECT_FLOAT_EQ(img.at(2, 1, 2), 3.0f);  // unclamped
  EXPECT_FLOAT_EQ(img.at(2, 1, 3), 3.5f);
  EXPECT_FLOAT_EQ(img.at(2, 1, 5), 1.0f);
}

TEST(Image, PngGoesThroughTheSrgbView) {
  const ColorManager colors;
  const auto path = temp_dir() / "film.png";
  write_film(test_film(), path, colors);
  const Image img = read_image(path);
  ASSERT_EQ(img.channels, 3);
  // sRGB encoding of 0.18 is 0.4614 -> 118/255; 0.5 -> 188/255 (as POV-Ray writes it).
  EXPECT_NEAR(img.at(0, 0, 0) * 255, 118, 0.01);
  EXPECT_NEAR(img.at(1, 0, 1) * 255, 188, 0.01);
  EXPECT_NEAR(img.at(0, 0, 2), 1.0, 1e-6);  // clamped for display
}

TEST(Image, FilmicViewRollsOffHighlights) {
  const ColorManager colors;
  const auto views = colors.views();
  ASSERT_NE(std::find(views.begin(), views.end(), "Filmic"), views.end());
  std::vector<float> grey;
  for (float v : {0.01f, 0.18f, 1.0f, 4.0f, 16.0f, 100.0f}) grey.insert(grey.end(), {v, v, v});
  colors.to_display(grey, "sRGB", "Filmic");
  for (size_t i = 3; i < grey.size(); i += 3) EXPECT_GT(grey[i], grey[i - 3]);  // monotonic
  EXPECT_GT(grey[3], 0.3f);
  EXPECT_LT(grey[3], 0.5f);   // mid grey stays mid grey
  EXPECT_LT(grey[15], 1.0f);  // 100x mid grey is not yet clipped... almost white
  EXPECT_GT(grey[15], 0.9f);
  EXPECT_THROW(colors.to_display(grey, "sRGB", "NoSuchView"), std::runtime_error);
}

TEST(Image, WritesAreAtomicAndFailuresAreClear) {
  const ColorManager colors;
  try {
    write_film(test_film(), "/nonexistent-folder/x.exr", colors);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write /nonexistent-folder/x.exr: folder /nonexistent-folder does not exist");
  }
  const auto dir = temp_dir() / "atomic";
  fs::create_directories(dir);
  write_film(test_film(), dir / "a.exr", colors);
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left behind
}

}  // namespace
}  // namespace glint::test
