// Output: linear EXR round trip with AOVs, PNG through the OCIO display/view, atomic writes.
#include "test_util.h"

#include "glint/render/color.h"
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
