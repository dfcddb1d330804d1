// Image textures through the core TextureSystem: sRGB decoding, wrap modes, the filter footprint
// passed for a plane's analytic footprint, aliasing at the horizon and in a curved mirror against a
// supersampled reference, and errors that name the missing file. The images are made here.
#include "test_util.h"

#include "glint/kits/texturing/texture_system.h"
#include "glint/render/image_io.h"
#include "glint/render/render.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

namespace glint::test {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("glint-texture-test-" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// A one-channel-per-value image written through glint's image writer (8-bit for .png).
fs::path write_grey(const std::string& name, int size, const std::function<float(int, int)>& value) {
  Image image;
  image.width = image.height = size;
  image.channels = 3;
  image.channel_names = {"R", "G", "B"};
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      for (int c = 0; c < 3; ++c) image.pixels.push_back(value(x, y));
  const fs::path path = scratch(name);
  write_image(image, path);
  return path;
}

fs::path checker_png(int cell) {
  return write_grey("checker" + std::to_string(cell) + ".png", 512, [&](int x, int y) {
    return float(((x / cell) + (y / cell)) % 2);
  });
}

TEST(Texture, EightBitImagesAreSrgbDecodedThroughOpenColorIO) {
  const fs::path path = write_grey("grey128.png", 8, [](int, int) { return 128.f / 255.f; });
  TextureSystem& ts = TextureSystem::shared();
  const TextureFile& srgb = ts.open(path);
  EXPECT_EQ(srgb.colorspace, "sRGB");
  // ((128 / 255 + 0.055) / 1.055)^2.4, stored as half float
  EXPECT_NEAR(ts.texture(srgb, 0.5, 0.5, 0, 0, 0, 0, TextureWrap::Clamp).x, 0.21586, 2e-4);
  const TextureFile& raw = ts.open(path, "raw");
  EXPECT_NEAR(ts.texture(raw, 0.5, 0.5, 0, 0, 0, 0, TextureWrap::Clamp).y, 128.0 / 255, 1e-6);
  const TextureFile& linear = ts.open(path, "linear");
  EXPECT_NEAR(ts.texture(linear, 0.5, 0.5, 0, 0, 0, 0, TextureWrap::Clamp).z, 128.0 / 255, 1e-6);
  // Float images are linear as stored.
  const fs::path exr = write_grey("grey.exr", 8, [](int, int) { return 0.3f; });
  EXPECT_EQ(ts.open(exr).colorspace, "linear");
  EXPECT_NEAR(ts.texture(ts.open(exr), 0.5, 0.5, 0, 0, 0, 0, TextureWrap::Clamp).x, 0.3, 1e-6);
  EXPECT_THROW(ts.open(path, "no_such_space"), std::runtime_error);
}

TEST(Texture, WrapModes) {
  // Left half 0, right half 1: s = 1.25 is 0.25 periodic (0), mirrored 0.75 (1), clamped 1, black 0.
  const fs::path path = write_grey("halves.exr", 16, [](int x, int) { return x < 8 ? 0.f : 1.f; });
  TextureSystem& ts = TextureSystem::shared();
  const TextureFile& f = ts.open(path);
  const auto at = [&](TextureWrap w) { return ts.texture(f, 1.25, 0.5, 0, 0, 0, 0, w, false).x; };
  EXPECT_EQ(at(TextureWrap::Periodic), 0);
  EXPECT_EQ(at(TextureWrap::Mirror), 1);
  EXPECT_EQ(at(TextureWrap::Clamp), 1);
  EXPECT_EQ(at(TextureWrap::Black), 0);
}

TEST(Texture, FilterWidthFollowsThePlanesAnalyticFootprint) {
  // An eye at height h over the plane y = 0 looks down at angle theta from the normal; its
  // neighbour rays turn by alpha. The footprint is d alpha across and d alpha / cos(theta) along
  // the view, d = h / cos(theta); in texels of a 1024 texture repeated every `period` units.
  auto scene = single_shape(R"({"type": "plane"})");
  const double alpha = 1e-3, period = 4.0;
  for (const double h : {0.5, 1.0, 2.0, 8.0}) {
    for (const double theta_deg : {0.0, 30.0, 60.0, 75.0}) {
      const double theta = glm::radians(theta_deg), d = h / std::cos(theta);
      const Vec3 dir(0, -std::cos(theta), -std::sin(theta)), across(1, 0, 0), along(0, -std::sin(theta), std::cos(theta));
      Ray r = ray(Vec3(0.3, h, 0.2), dir);
      r.has_differentials = true;
      r.rx_origin = r.ry_origin = r.origin;
      r.rx_direction = dir + alpha * across;
      r.ry_direction = dir + alpha * along;
      Hit hit;
      ASSERT_TRUE(scene->intersect(r, hit));
      // The footprint the hit carries, against the analytic one.
      EXPECT_NEAR(glm::length(hit.dpdx), d * alpha, 1e-3 * d * alpha);
      // Along the view the neighbour meets the plane at h tan(theta - atan(alpha)), to first order
      // d alpha / cos(theta): the differential is the first-order one.
      const double along_first_order = d * alpha / std::cos(theta);
      const double along_exact = h * (std::tan(theta) - std::tan(theta - std::atan(alpha)));
      EXPECT_NEAR(glm::length(hit.dpdy), along_exact, 1e-3 * along_exact);
      EXPECT_NEAR(along_exact, along_first_order, 4 * alpha * std::tan(theta) * along_first_order + 1e-12);
      const double texels_across = d * alpha / period * 1024;
      const double texels_along = along_exact / period * 1024;
      EXPECT_NEAR(std::hypot(hit.dudx, hit.dvdx) / period * 1024, texels_across, 1e-3 * texels_across);
      EXPECT_NEAR(std::hypot(hit.dudy, hit.dvdy) / period * 1024, texels_along, 2e-3 * texels_along);
    }
  }
}

Film render_scene(const std::string& json) { return render_image(*scene_from_json(json)); }

// RMSE of a against b, and the variance of a, over the rows [y0, y1) of the red channel.
struct Measure {
  double rmse = 0, variance = 0;
};
Measure measure(const Film& a, const Film& b, int y0, int y1, const std::function<bool(int, int)>& keep) {
  double se = 0, sum = 0, sum2 = 0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < a.width(); ++x) {
      if (!keep(x, y)) continue;
      const double va = a.at(x, y).rgb.x, vb = b.at(x, y).rgb.x;
      se += (va - vb) * (va - vb), sum += va, sum2 += va * va, ++n;
    }
  return {std::sqrt(se / n), sum2 / n - (sum / n) * (sum / n)};
}

std::string checker_scene(const fs::path& image, bool filter, const std::string& extra_shapes,
                          const std::string& camera, int spp) {
  return R"({"film": {"width": 64, "height": 64, "filter": "box", "spp": )" + std::to_string(spp) +
         R"(}, "camera": )" + camera + R"(,
    "background": 0.5, "ambient_light": 1,
    "materials": {"ground": {"type": "phong", "ambient": 1, "diffuse": 0,
        "color": {"type": "image", "file": ")" + image.string() + R"(", "uv_scale": [0.25, 0.25], "filter": )" +
         (filter ? "true" : "false") + R"(}},
      "mirror": {"type": "mirror"}},
    "shapes": [{"type": "plane", "material": "ground"})" + extra_shapes + "]}";
}

TEST(Texture, NoAliasingAtTheHorizon) {
  // 4-texel checks of a 512 texture every 4 units: 3 cm checks, many per pixel near the horizon.
  const fs::path image = checker_png(4);
  const std::string camera = R"({"type": "pinhole", "position": [0, 1, 0], "look_at": [0, 0.3, -6], "fov": 40})";
  const Film reference = render_scene(checker_scene(image, false, "", camera, 256));
  const Film filtered = render_scene(checker_scene(image, true, "", camera, 1));
  const Film point = render_scene(checker_scene(image, false, "", camera, 1));
  const auto all = [](int, int) { return true; };
  const Measure f = measure(filtered, reference, 0, 32, all), p = measure(point, reference, 0, 32, all);
  std::printf("far half: RMSE filtered %.4f, point-sampled %.4f\n", f.rmse, p.rmse);
  EXPECT_LT(f.rmse, 0.3 * p.rmse);
  // Not blurred more than it should be: in the near half, where checks span pixels, the filtered
  // image keeps the reference's contrast and stays close to it.
  const Measure near_f = measure(filtered, reference, 32, 64, all), near_ref = measure(reference, reference, 32, 64, all);
  std::printf("near half: RMSE filtered %.4f; variance reference %.4f, filtered %.4f\n", near_f.rmse, near_ref.variance,
              near_f.variance);
  EXPECT_GT(near_f.variance, 0.5 * near_ref.variance);
}

TEST(Texture, NoAliasingInACurvedMirror) {
  const fs::path image = checker_png(8);
  const std::string camera = R"({"type": "pinhole", "position": [0, 1.2, 4], "look_at": [0, 1, 0], "fov": 30})";
  const std::string sphere = R"(, {"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "mirror"})";
  const Film reference = render_scene(checker_scene(image, false, sphere, camera, 256));
  const Film filtered = render_scene(checker_scene(image, true, sphere, camera, 1));
  const Film point = render_scene(checker_scene(image, false, sphere, camera, 1));
  // Pixels well inside the sphere's disc (radius about 30 pixels at this distance and fov).
  const auto in_mirror = [](int x, int y) { return std::hypot(x - 31.5, y - 35.0) < 22; };
  const Measure f = measure(filtered, reference, 0, 64, in_mirror), p = measure(point, reference, 0, 64, in_mirror);
  const Measure ref = measure(reference, reference, 0, 64, in_mirror);
  std::printf("mirror: RMSE filtered %.4f, point-sampled %.4f; variance reference %.4f, filtered %.4f\n", f.rmse,
              p.rmse, ref.variance, f.variance);
  EXPECT_LT(f.rmse, 0.5 * p.rmse);
  EXPECT_GT(f.variance, 0.5 * ref.variance);
}

TEST(Texture, MissingFilesAreErrorsNamingTheSceneLineAndImage) {
  const std::string missing = (fs::temp_directory_path() / "no-such-texture.png").string();
  const std::string e = scene_error(R"({"camera": {"type": "pinhole", "position": [0, 1, 4], "look_at": [0, 0, 0]},
    "materials": {"m": {"type": "phong", "color": {"type": "image",
      "file": ")" + missing + R"("}}},
    "shapes": [{"type": "plane", "material": "m"}]})");
  EXPECT_NE(e.find("test.json:3"), std::string::npos) << e;
  EXPECT_NE(e.find(missing), std::string::npos) << e;
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;
  // Not an image at all.
  const fs::path text = scratch("not-an-image.png");
  std::ofstream(text) << "hello";
  EXPECT_THROW(TextureSystem::shared().open(text), std::runtime_error);
}

}  // namespace
}  // namespace glint::test
