// Texture optimisation (Kwatra et al. 2005): the nearest-neighbour search, the energy's descent,
// the output's neighbourhoods against the example's (compared with a random tiling), seamless
// tileable output, determinism in the seed at any thread count, and the synthesized texture
// plugin's disk cache.
#include "test_util.h"

#include "glint/contract/texture.h"
#include "glint/kits/texturing/synthesis_cache.h"
#include "glint/kits/texturing/texture_synthesis.h"
#include "glint/render/image_io.h"

#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>

namespace glint::test {
namespace {

// Pebbles: Voronoi cells of jittered points on a 4 x 4 grid, one colour each, shaded by the
// distance to the cell border, with dark gaps (as tools/make_example_texture.py, smaller).
RgbImage pebbles(int size, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.2, 0.8), shade(0.3, 0.9);
  const int cells = 4;
  const double cell = double(size) / cells;
  std::vector<Vec2> points;
  std::vector<Vec3> colours;
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      points.emplace_back((i + u(rng)) * cell, (j + u(rng)) * cell);
      colours.emplace_back(shade(rng), shade(rng), shade(rng));
    }
  RgbImage out{size, size, std::vector<float>(size_t(size) * size * 3)};
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      double f1 = INFINITY, f2 = INFINITY;
      size_t nearest = 0;
      for (size_t k = 0; k < points.size(); ++k) {
        double dx = std::abs(x + 0.5 - points[k].x), dy = std::abs(y + 0.5 - points[k].y);
        dx = std::min(dx, size - dx), dy = std::min(dy, size - dy);
        const double d = std::sqrt(dx * dx + dy * dy);
        if (d < f1) f2 = f1, f1 = d, nearest = k;
        else if (d < f2) f2 = d;
      }
      const double edge = (f2 - f1) / cell;
      const double dome = edge < 0.05 ? 0.1 : 0.6 + 0.4 * std::sqrt(std::min(1.0, edge / 0.35));
      for (int c = 0; c < 3; ++c) out.pixel(x, y)[c] = float(colours[nearest][c] * dome);
    }
  return out;
}

// The mean squared difference per value between the m x m window of `image` at (x, y) (wrapping
// around its edges) and the example window nearest to it.
double window_error(const RgbImage& example, const RgbImage& image, int x, int y, int m) {
  std::vector<float> patch(size_t(m) * m * 3);
  copy_patch(image, x, y, m, true, patch.data());
  return find_nearest_patch(example, patch.data(), m).ssd / (m * m * 3);
}

// The mean window error over `count` windows at random places inside the image.
double mean_window_error(const RgbImage& example, const RgbImage& image, int m, int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> px(0, image.width - m), py(0, image.height - m);
  double sum = 0;
  for (int i = 0; i < count; ++i) {
    const int x = px(rng), y = py(rng);
    sum += window_error(example, image, x, y, m);
  }
  return sum / count;
}

// The baseline: example blocks of b x b from random places, laid side by side.
RgbImage random_tiling(const RgbImage& example, int width, int height, int b, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> px(0, example.width - b), py(0, example.height - b);
  RgbImage out{width, height, std::vector<float>(size_t(width) * height * 3)};
  for (int y0 = 0; y0 < height; y0 += b)
    for (int x0 = 0; x0 < width; x0 += b) {
      const int ex = px(rng), ey = py(rng);
      for (int y = y0; y < std::min(height, y0 + b); ++y)
        for (int x = x0; x < std::min(width, x0 + b); ++x) std::copy_n(example.pixel(ex + x - x0, ey + y - y0), 3, out.pixel(x, y));
    }
  return out;
}

SynthesisOptions small_options(uint64_t seed, bool tileable = false) {
  SynthesisOptions o;
  o.width = o.height = 64;
  o.seed = seed;
  o.tileable = tileable;
  o.levels = 3;
  o.iterations = 4;
  return o;  // neighbourhoods 16 and 8 at the finest level (32 is capped at half the example)
}

const RgbImage& example() {
  static const RgbImage e = pebbles(32, 11);
  return e;
}

TEST(TextureSynthesis, NearestPatchIsExactAndFindsAnExampleWindow) {
  // A noise example has unique windows: a window cut from it is found where it was cut, at SSD 0,
  // and a perturbed one at the SSD of the perturbation.
  RgbImage noise{20, 20, std::vector<float>(20 * 20 * 3)};
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  for (float& v : noise.rgb) v = u(rng);
  std::vector<float> patch(6 * 6 * 3);
  copy_patch(noise, 9, 4, 6, false, patch.data());
  PatchMatch m = find_nearest_patch(noise, patch.data(), 6);
  EXPECT_EQ(m.x, 9);
  EXPECT_EQ(m.y, 4);
  EXPECT_EQ(m.ssd, 0.0);
  patch[5] += 0.1f;
  m = find_nearest_patch(noise, patch.data(), 6);
  EXPECT_EQ(m.x, 9);
  EXPECT_NEAR(m.ssd, 0.01, 1e-6);
  // Brute force over all windows agrees with the early-terminating search.
  std::uniform_real_distribution<float> v(0.2f, 0.8f);
  for (float& f : patch) f = v(rng);
  m = find_nearest_patch(noise, patch.data(), 6);
  double best = INFINITY;
  for (int y = 0; y + 6 <= 20; ++y)
    for (int x = 0; x + 6 <= 20; ++x) {
      std::vector<float> w(patch.size());
      copy_patch(noise, x, y, 6, false, w.data());
      double ssd = 0;
      for (size_t i = 0; i < w.size(); ++i) ssd += double(w[i] - patch[i]) * (w[i] - patch[i]);
      best = std::min(best, ssd);
    }
  EXPECT_NEAR(m.ssd, best, 1e-5 * best);
}

TEST(TextureSynthesis, ConstantExampleGivesTheConstant) {
  const RgbImage flat{16, 16, std::vector<float>(16 * 16 * 3, 0.375f)};
  SynthesisOptions o;
  o.width = 24, o.height = 20, o.levels = 1, o.iterations = 2;
  const SynthesisResult r = synthesize_texture(flat, o);
  ASSERT_EQ(r.image.width, 24);
  ASSERT_EQ(r.image.height, 20);
  for (float v : r.image.rgb) EXPECT_EQ(v, 0.375f);
}

TEST(TextureSynthesis, EnergyNeverIncreasesAtTheFinestLevel) {
  const SynthesisResult r = synthesize_texture(example(), small_options(1));
  // Within one (level, size) stage: E after each E-step <= E after the M-step before it, and E
  // after each M-step <= E after its E-step; 1e-5 relative allows for float pixels.
  const double tolerance = 1e-5;
  int checked = 0;
  for (size_t i = 0; i < r.steps.size(); ++i) {
    const SynthesisStep& s = r.steps[i];
    std::printf("level %d size %2d iteration %d: E matched %.6g blended %.6g\n", s.level, s.patch_size, s.iteration,
                s.matched_energy, s.energy);
    if (s.level != s.levels - 1) continue;
    EXPECT_LE(s.energy, s.matched_energy * (1 + tolerance));
    if (s.iteration > 0) {
      EXPECT_LE(s.matched_energy, r.steps[i - 1].energy * (1 + tolerance));
      ++checked;
    }
  }
  EXPECT_GE(checked, 6);  // two sizes, three follow-up iterations each
  // And it does descend: the last iteration of the finest stage well below its first match.
  const auto first = std::find_if(r.steps.begin(), r.steps.end(), [](const SynthesisStep& s) { return s.level == 2; });
  const SynthesisStep* last = nullptr;
  for (const auto& s : r.steps)
    if (s.level == 2 && s.patch_size == first->patch_size) last = &s;
  EXPECT_LT(last->energy, 0.95 * first->matched_energy);
}

TEST(TextureSynthesis, NeighbourhoodsMatchTheExampleBetterThanARandomTiling) {
  // The metric: 8 x 8 windows at 300 random places, each one's mean squared difference to its
  // nearest example window. A random tiling of 16 x 16 example blocks copies the example exactly
  // inside its blocks (a third of the windows score 0) but breaks it at every seam; the
  // synthesized texture is nowhere an exact copy after blending, but has no seams. Windows at
  // random places weigh both as a viewer sees them.
  const RgbImage synthesized = synthesize_texture(example(), small_options(1)).image;
  const RgbImage tiling = random_tiling(example(), 64, 64, 16, 5);
  const double synth_error = mean_window_error(example(), synthesized, 8, 300, 9);
  const double tiling_error = mean_window_error(example(), tiling, 8, 300, 9);
  std::printf("mean nearest-window error: synthesized %.5g, random tiling %.5g\n", synth_error, tiling_error);
  EXPECT_LT(synth_error, 0.5 * tiling_error);
}

TEST(TextureSynthesis, TileableOutputWrapsSeamlessly) {
  // Windows across the wrap-around seam (half on each side) against windows inside.
  const auto seam_and_inside = [](const RgbImage& image) {
    std::mt19937 rng(4);
    std::uniform_int_distribution<int> along(0, image.width - 1);
    double seam = 0;
    const int n = 64;
    for (int i = 0; i < n; ++i)
      seam += window_error(example(), image, image.width - 4, along(rng), 8) +
              window_error(example(), image, along(rng), image.height - 4, 8);
    return std::pair{seam / (2 * n), mean_window_error(example(), image, 8, 2 * n, 6)};
  };
  const auto [seam, inside] = seam_and_inside(synthesize_texture(example(), small_options(2, true)).image);
  const auto [plain_seam, plain_inside] = seam_and_inside(synthesize_texture(example(), small_options(2, false)).image);
  std::printf("tileable: seam %.5g inside %.5g; not tileable: seam %.5g inside %.5g\n", seam, inside, plain_seam,
              plain_inside);
  EXPECT_LT(seam, 1.5 * inside + 1e-4);
  EXPECT_GT(plain_seam, 2 * seam);  // the metric sees a seam where there is one
}

TEST(TextureSynthesis, DeterministicInTheSeedAtAnyThreadCount) {
  const RgbImage a = synthesize_texture(example(), small_options(7)).image;
  RgbImage serial;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    serial = synthesize_texture(example(), small_options(7)).image;
  }
  const RgbImage other = synthesize_texture(example(), small_options(8)).image;
  ASSERT_EQ(a.rgb.size(), serial.rgb.size());
  EXPECT_EQ(std::memcmp(a.rgb.data(), serial.rgb.data(), a.rgb.size() * sizeof(float)), 0);
  EXPECT_NE(std::memcmp(a.rgb.data(), other.rgb.data(), a.rgb.size() * sizeof(float)), 0);
}

TEST(TextureSynthesis, RefusesLevelsTheExampleCannotHold) {
  SynthesisOptions o = small_options(0);
  o.levels = 4;  // a 4 x 4 example at the coarsest level
  try {
    synthesize_texture(example(), o);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("use fewer levels"), std::string::npos) << e.what();
  }
  o.levels = 3, o.width = 0;
  EXPECT_THROW(synthesize_texture(example(), o), std::invalid_argument);
}

// The synthesized texture plugin's cache in a folder of its own.
class SynthesisCache : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("glint-synth-test-" + std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "cache");
    setenv("GLINT_CACHE_DIR", (dir_ / "cache").c_str(), 1);
    setenv("GLINT_TEXTURE_CACHE", (dir_ / "textures").c_str(), 1);
    write_image(to_image(pebbles(32, 11)), dir_ / "example.png");
  }
  void TearDown() override {
    unsetenv("GLINT_CACHE_DIR");
    unsetenv("GLINT_TEXTURE_CACHE");
    std::filesystem::remove_all(dir_);
  }
  std::shared_ptr<const Texture> load(const std::string& extra = "") const {
    static std::vector<std::shared_ptr<Document>> documents;  // textures keep pointers into them
    documents.push_back(Document::parse_string(R"({"type": "synthesized", "example": ")" +
                                                   (dir_ / "example.png").string() +
                                                   R"(", "size": [48, 40], "levels": 2, "iterations": 2)" + extra + "}",
                                               "texture.json"));
    SceneBuildContext context(plugins(), FilmSettings{});
    return context.texture(Node{&documents.back()->root(), documents.back().get()});
  }
  std::vector<std::filesystem::path> entries() const {
    std::vector<std::filesystem::path> out;
    for (const auto& e : std::filesystem::directory_iterator(dir_ / "cache"))
      if (e.path().extension() != ".seal") out.push_back(e.path());
    return out;
  }
  std::filesystem::path dir_;
};

TEST_F(SynthesisCache, SecondLoadReusesTheEntryAndACorruptOneIsMadeAgain) {
  const auto texture = load();
  const auto files = entries();
  ASSERT_EQ(files.size(), 1u);
  const auto made = std::filesystem::last_write_time(files[0]);
  const Image first = read_image(files[0]);
  EXPECT_EQ(first.width, 48);
  EXPECT_EQ(first.height, 40);

  // Same inputs: the same file, not written again.
  SynthesisOptions o;
  o.width = 48, o.height = 40, o.levels = 2, o.iterations = 2, o.tileable = true;
  const CachedSynthesis again = cached_synthesis(dir_ / "example.png", o);
  EXPECT_FALSE(again.generated);
  EXPECT_EQ(again.file, files[0]);
  const auto nearest = load(R"(, "filter": false)");
  EXPECT_EQ(entries().size(), 1u);
  EXPECT_EQ(std::filesystem::last_write_time(files[0]), made);

  // Another seed is another entry.
  o.seed = 1;
  EXPECT_TRUE(cached_synthesis(dir_ / "example.png", o).generated);
  EXPECT_EQ(entries().size(), 2u);

  // A truncated entry is made again, with the same pixels.
  std::ofstream(files[0], std::ios::trunc) << "not an image";
  o.seed = 0;
  const CachedSynthesis remade = cached_synthesis(dir_ / "example.png", o);
  EXPECT_TRUE(remade.generated);
  const Image second = read_image(remade.file);
  EXPECT_EQ(second.pixels, first.pixels);

  // A planted entry (a whole image of the right size, but not the one glint sealed) is made again.
  std::filesystem::path other;
  for (const auto& e : entries())
    if (e != files[0]) other = e;
  std::filesystem::copy_file(other, files[0], std::filesystem::copy_options::overwrite_existing);
  EXPECT_TRUE(cached_synthesis(dir_ / "example.png", o).generated);
  EXPECT_EQ(read_image(files[0]).pixels, first.pixels);

  // The texture shows the cached pixels, sRGB-decoded (the example is an 8-bit PNG): the nearest
  // texel when unfiltered (the filtered lookup interpolates bicubically, so is not exact there).
  const int x = 30, y = 9;
  Hit hit;
  hit.uv = Vec2((x + 0.5) / 48, 1 - (y + 0.5) / 40);
  const Color got = nearest->evaluate(hit);
  for (int c = 0; c < 3; ++c) {
    const double e = first.at(x, y, c);
    const double linear = e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
    EXPECT_NEAR(got[c], linear, 2e-3) << "channel " << c;
  }
}

TEST_F(SynthesisCache, MissingExampleNamesTheFile) {
  std::filesystem::remove(dir_ / "example.png");
  const std::string message = scene_error(R"({"camera": {"type": "pinhole"}, "materials": {"m": {"type": "phong",
      "color": {"type": "synthesized", "example": "/nonexistent/pebbles.png"}}},
      "shapes": [{"type": "sphere", "material": "m"}]})");
  EXPECT_NE(message.find("/nonexistent/pebbles.png"), std::string::npos) << message;
  EXPECT_NE(message.find("no such file"), std::string::npos) << message;
  EXPECT_NE(message.find(":2"), std::string::npos) << message;  // the line of "example"
}

}  // namespace
}  // namespace glint::test
