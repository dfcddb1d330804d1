// The EXR and PNG files glint writes and reads without OpenImageIO: exact round trips of both
// pixel types and of a moved data window, metadata, OpenImageIO reading what glint wrote, and
// damaged files refused with the file's name.
#include "glint/render/exr_file.h"
#include "glint/render/image_library.h"
#include "glint/render/png_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <fstream>

namespace glint {
namespace {

namespace fs = std::filesystem;

fs::path temp_path(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("glint-native-image-" + std::to_string(getpid()));
  fs::create_directories(d);
  return d / name;
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(NativeExr, WordsOfBothTypesAndTheWindowSurviveExactly) {
  const ExrLayout layout{3, 2, 5, 7, 20, 10, {{"count", true}, {"Z", false}, {"sum.R.0", true}}};
  std::vector<uint32_t> words(3 * 2 * 3);
  for (size_t i = 0; i < words.size(); i += 3) {
    words[i] = 0xFFFFFFF0u + uint32_t(i);  // the top bits of a UINT survive
    const float z = -1.0f / float(i + 3);
    std::memcpy(&words[i + 1], &z, 4);
    words[i + 2] = uint32_t(i) * 0x01010101u;
  }
  const auto path = temp_path("words.exr");
  write_bytes(path, encode_exr(layout, words.data(), {{"glint:seed", "42"}, {"note", ""}}));

  const ExrHeader header = read_exr_header(path);
  EXPECT_EQ(header.layout.width, 3);
  EXPECT_EQ(header.layout.height, 2);
  EXPECT_EQ(header.layout.x, 5);
  EXPECT_EQ(header.layout.y, 7);
  EXPECT_EQ(header.layout.full_width, 20);
  EXPECT_EQ(header.layout.full_height, 10);
  ASSERT_EQ(header.layout.channels.size(), 3u);  // sorted by name, types kept
  EXPECT_EQ(header.layout.channels[0].name, "Z");
  EXPECT_FALSE(header.layout.channels[0].uint);
  EXPECT_TRUE(header.layout.channels[1].uint);
  EXPECT_EQ(header.strings.at("glint:seed"), "42");
  EXPECT_EQ(header.strings.at("note"), "");
  EXPECT_EQ(read_exr_pixels(path, layout), words);  // asked in our order, not the file's
  EXPECT_EQ(read_image_attribute(path, "glint:seed"), "42");
  EXPECT_EQ(read_image_attribute(path, "absent"), "");
}

TEST(NativeExr, OpenImageIoReadsTheFilmGlintWrites) {
  const ExrLayout layout{2, 1, 0, 0, 0, 0, {{"R", false}, {"G", false}, {"B", false}}};
  const float pixels[6] = {0.25f, 0.5f, 4.0f, 1e-6f, 0.0f, 65504.0f * 4};
  const auto path = temp_path("film.exr");
  write_bytes(path, encode_exr(layout, pixels, {{"glint:colorspace", "lin_srgb"}}, true));
  const Image image = read_image(path);
  ASSERT_EQ(image.width, 2);
  ASSERT_EQ(image.channels, 3);
  EXPECT_EQ(image.channel_names, (std::vector<std::string>{"R", "G", "B"}));
  for (int i = 0; i < 6; ++i) EXPECT_EQ(image.pixels[size_t(i)], pixels[i]) << i;  // float, not half
  EXPECT_EQ(image_library().attribute(path, "glint:colorspace"), "lin_srgb");
}

TEST(NativeExr, DamagedFilesAreRefusedByName) {
  const ExrLayout layout{4, 4, 0, 0, 0, 0, {{"R", false}}};
  const std::vector<float> pixels(16, 1.0f);
  const std::string bytes = encode_exr(layout, pixels.data(), {});
  const auto cut = temp_path("cut.exr");
  write_bytes(cut, bytes.substr(0, bytes.size() - 20));
  try {
    read_exr_pixels(cut, layout);
    FAIL() << "a cut file was read";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot read " + cut.string() + ": ", 0), 0u) << e.what();
  }
  const auto text = temp_path("text.exr");
  write_bytes(text, "not an image");
  EXPECT_THROW(read_exr_header(text), std::runtime_error);
  EXPECT_EQ(read_image_attribute(text, "glint:seed"), "");  // unreadable: as if absent
  EXPECT_THROW(read_exr_header(temp_path("missing.exr")), std::runtime_error);
}

TEST(NativePng, PixelsAndTextChunksRoundTrip) {
  uint8_t pixels[2 * 2 * 3];
  for (int i = 0; i < 12; ++i) pixels[i] = uint8_t(i * 21);
  const auto path = temp_path("image.png");
  write_bytes(path, encode_png(2, 2, 3, pixels, {{"glint:settings", "spp=4 seed=1"}, {"Software", "glint"}}));
  EXPECT_EQ(read_png_text(path, "glint:settings"), "spp=4 seed=1");
  EXPECT_EQ(read_image_attribute(path, "Software"), "glint");
  EXPECT_EQ(read_png_text(path, "absent"), "");
  const Image image = read_image(path);  // OpenImageIO decodes what libpng wrote
  ASSERT_EQ(image.width, 2);
  ASSERT_EQ(image.channels, 3);
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(image.pixels[size_t(i)], pixels[i] / 255.0f, 1e-6f) << i;
  const auto bad = temp_path("bad.png");
  write_bytes(bad, "\x89PNG\r\n\x1a\n garbage");
  EXPECT_EQ(read_png_text(bad, "glint:settings"), "");
}

}  // namespace
}  // namespace glint
