// Whole renders: analytic shading, POV-Ray's shadow filtering, depth limits, determinism at any
// thread count, and NaN samples counted, not written.
#include "integrator_test_util.h"
#include "test_util.h"

#include "glint/render/render.h"

#include <tbb/global_control.h>

namespace glint::test {
namespace {


// A white floor at y = 0 seen from straight above, one light.
std::string floor_scene(const std::string& extra_shapes, const std::string& light = R"([0, 10, 0])") {
  return R"({"film": {"width": 16, "height": 16},
    "camera": {"type": "pinhole", "position": [0, 5, 0.0001], "look_at": [0, 0, 0], "fov": 20},
    "materials": {"white": {"type": "phong", "color": 1, "diffuse": 0.7, "ambient": 0.1},
                  "tinted": {"type": "glass", "ior": 1.0, "tint": [1, 0.5, 0.25]}},
    "shapes": [{"type": "mesh", "material": "white", "positions": [-50,0,-50, 50,0,-50, 50,0,50, -50,0,50],
                "indices": [0,2,1, 0,3,2]})" +
         extra_shapes + R"(],
    "lights": [{"type": "point", "position": )" + light + R"(, "color": 0.5}]})";
}

TEST(Render, LambertianFloorMatchesPovRaysEquation) {
  // radiance = C (ambient * ambient_light + diffuse * light * cos); POV-Ray has no 1/r^2 or pi.
  auto scene = scene_from_json(floor_scene("", "[3, 4, 0]"));
  const Film f = render_film(*scene);
  const PixelValue& centre = f.at(8, 8);
  // The pixel centre is a little off the origin; take its hit point from the depth.
  const double cos_theta = 4.0 / 5.0;
  EXPECT_NEAR(centre.rgb.x, 0.1 + 0.7 * 0.5 * cos_theta, 2e-3);
}

TEST(Render, ShadowsThroughGlassAreFilteredLikePovRay) {
  // A tinted non-refracting slab of glass (a thin sphere shell) over the floor: the shadow keeps
  // tint^2 (entering and leaving), with no Fresnel loss.
  // The sphere sits halfway to the light, outside the camera's view.
  auto lit = scene_from_json(floor_scene("", "[6, 8, 0]"));
  auto shaded = scene_from_json(
      floor_scene(R"(, {"type": "sphere", "center": [3, 4, 0], "radius": 1, "material": "tinted"})", "[6, 8, 0]"));
  const Film a = render_film(*lit), b = render_film(*shaded);
  const Color ambient(0.1);
  const Color direct = a.at(8, 8).rgb - ambient;
  const Color through = b.at(8, 8).rgb - ambient;
  EXPECT_NEAR(through.x / direct.x, 1.0, 1e-8);
  EXPECT_NEAR(through.y / direct.y, 0.25, 1e-8);
  EXPECT_NEAR(through.z / direct.z, 0.0625, 1e-8);
}

TEST(Render, ClearAndLayeredPhongAddUpAsPovRaysLayers) {
  // POV-Ray 3.7, measured: a floor with a red layer (ambient 0.2, diffuse 0.5) under a green one
  // of filter 0.3 and transmit 0.4 (ambient 0.1, diffuse 0.7), lit from overhead, is
  // (0.28, 0.24, 0): the top's terms times its opacity 0.3, plus the red layer's seen through
  // T = C filter + transmit = (0.4, 0.7, 0.4).
  const std::string layered = R"({"film": {"width": 8, "height": 8},
    "camera": {"type": "pinhole", "position": [0, 5, 0.0001], "look_at": [0, 0, 0], "fov": 2},
    "ambient_light": 1,
    "materials": {"floor": {"type": "phong", "color": [0, 1, 0], "ambient": 0.1, "diffuse": 0.7,
                            "transmit": [0.4, 0.7, 0.4], "opacity": 0.3,
                            "under": {"type": "phong", "color": [1, 0, 0], "ambient": 0.2, "diffuse": 0.5}}},
    "shapes": [{"type": "plane", "material": "floor"}],
    "lights": [{"type": "point", "position": [0, 1000, 0], "color": 1}]})";
  const Color got = render_film(*scene_from_json(layered)).at(4, 4).rgb;
  EXPECT_NEAR(got.x, 0.28, 1e-4);
  EXPECT_NEAR(got.y, 0.24, 1e-4);
  EXPECT_NEAR(got.z, 0.0, 1e-9);
  // The layers' reflections add up, not seen through the layers above (POV-Ray: 0.5 under 0.3 in
  // a layer of transmit 0.5 reflects 0.8 of the background); an opaque bottom lets nothing through.
  const std::string mirrors = R"({"film": {"width": 8, "height": 8},
    "camera": {"type": "pinhole", "position": [0, 5, 0.0001], "look_at": [0, 0, 0], "fov": 2},
    "background": [0.2, 0.4, 0.8],
    "materials": {"floor": {"type": "phong", "color": 1, "ambient": 0, "diffuse": 0, "reflection": 0.3,
                            "transmit": 0.5, "opacity": 0.5,
                            "under": {"type": "phong", "color": 0, "ambient": 0, "diffuse": 0, "reflection": 0.5}}},
    "shapes": [{"type": "plane", "material": "floor"}]})";
  const Color r = render_film(*scene_from_json(mirrors)).at(4, 4).rgb;
  EXPECT_NEAR(r.x, 0.16, 1e-6);
  EXPECT_NEAR(r.z, 0.64, 1e-6);
  EXPECT_NE(scene_error(R"({"camera": {"type": "pinhole"}, "materials": {"m": {"type": "phong", "under": {"type": "phong"}}}})")
                .find("transmit"),
            std::string::npos);
}

TEST(Render, CrandDarkensTheDiffuseTermByAUniformFraction) {
  // POV-Ray 3.7, measured: a white floor with crand 0.5 renders 1 - 0.5 u, u uniform in [0, 1)
  // (mean 0.75, none below 0.5); a grey one of 0.5 is halved (0.375): a factor on the diffuse term.
  const std::string json = R"({"film": {"width": 64, "height": 64},
    "camera": {"type": "pinhole", "position": [0, 5, 0.0001], "look_at": [0, 0, 0], "fov": 60},
    "materials": {"floor": {"type": "phong", "color": 0.5, "ambient": 0, "diffuse": 1, "crand": 0.5}},
    "shapes": [{"type": "plane", "material": "floor"}],
    "lights": [{"type": "directional", "direction": [0, -1, 0], "color": 1}]})";
  const Film film = render_film(*scene_from_json(json));
  double sum = 0, lowest = 1, highest = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const double v = film.at(x, y).rgb.x;
      sum += v;
      lowest = std::min(lowest, v);
      highest = std::max(highest, v);
    }
  const double mean = sum / (64 * 64);
  EXPECT_NEAR(mean, 0.375, 4 * 0.125 / std::sqrt(12.0 * 64 * 64));  // four standard errors
  EXPECT_GE(lowest, 0.25);
  EXPECT_LE(highest, 0.5);
  EXPECT_GT(highest - lowest, 0.2);
  EXPECT_EQ(render_film(*scene_from_json(json)).at(7, 9).rgb, film.at(7, 9).rgb);  // repeatable
}

TEST(Render, AMixBlendsEveryTermOfItsParts) {
  // 0.25 of a blue mirror-ish phong over 0.75 of a red one: ambient, and the reflection of the
  // background, both blend linearly; a constant amount of 0 or 1 is one part alone.
  auto render_with = [](const std::string& amount) {
    const std::string json = R"({"film": {"width": 8, "height": 8},
      "camera": {"type": "pinhole", "position": [0, 5, 0.0001], "look_at": [0, 0, 0], "fov": 2},
      "ambient_light": 1, "background": [0, 1, 0],
      "materials": {"floor": {"type": "mix", "amount": )" + amount + R"(,
        "a": {"type": "phong", "color": [1, 0, 0], "ambient": 1, "diffuse": 0},
        "b": {"type": "phong", "color": [0, 0, 1], "ambient": 1, "diffuse": 0, "reflection": 0.5}}},
      "shapes": [{"type": "plane", "material": "floor"}]})";
    return render_film(*scene_from_json(json)).at(4, 4).rgb;
  };
  const Color blend = render_with("0.25");
  EXPECT_NEAR(blend.x, 0.75, 1e-9);
  EXPECT_NEAR(blend.y, 0.25 * 0.5, 1e-9);  // the background, through b's reflection only
  EXPECT_NEAR(blend.z, 0.25, 1e-9);
  const Color a = render_with("0"), b = render_with("1");
  EXPECT_NEAR(a.x, 1, 1e-9);
  EXPECT_NEAR(a.y, 0, 1e-9);
  EXPECT_NEAR(b.z, 1, 1e-9);
  EXPECT_NEAR(b.y, 0.5, 1e-9);
}

TEST(Render, MetallicHighlightsTakeTheSurfacesColour) {
  // A highlight seen along the mirror direction at normal incidence: POV-Ray's metallic scales it
  // by 1 + m (1 - F) (C - 1), F = clamp(0.014567225 / 1.12^2 - 0.011612903, 0, 1) there.
  auto centre = [](double metallic) {
    const std::string json = R"({"film": {"width": 8, "height": 8},
      "camera": {"type": "pinhole", "position": [0, 5, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov": 0.5},
      "materials": {"floor": {"type": "phong", "color": [1, 0.5, 0.25], "ambient": 0, "diffuse": 0, "phong": 1,
                              "phong_size": 1, "metallic": )" + std::to_string(metallic) + R"(}},
      "shapes": [{"type": "plane", "material": "floor"}],
      "lights": [{"type": "directional", "direction": [0, -1, 0], "color": 1}]})";
    return render_film(*scene_from_json(json)).at(4, 4).rgb;
  };
  const double f = std::clamp(0.014567225 / (1.12 * 1.12) - 0.011612903, 0.0, 1.0);
  const Color plain = centre(0), metal = centre(1);
  EXPECT_NEAR(plain.y, plain.x, 1e-9);  // white without metallic
  EXPECT_NEAR(metal.x / plain.x, 1.0, 1e-3);
  EXPECT_NEAR(metal.y / plain.x, 1 + (1 - f) * (0.5 - 1), 1e-3);
  EXPECT_NEAR(metal.z / plain.x, 1 + (1 - f) * (0.25 - 1), 1e-3);
}

TEST(Render, MaxDepthReturnsBlackLikePovRay) {
  // Looking into a mirror sphere: depth 1 shows no reflection at all (only the primary ray).
  const std::string scene_text = R"({"film": {"width": 4, "height": 4},
    "camera": {"type": "pinhole", "position": [0, 0, 5], "look_at": [0, 0, 0], "fov": 5},
    "integrator": {"type": "whitted", "max_depth": DEPTH},
    "background": 0.5,
    "materials": {"m": {"type": "mirror", "tint": 0.8}},
    "shapes": [{"type": "sphere", "radius": 1, "material": "m"}]})";
  auto with_depth = [&](int d) {
    std::string s = scene_text;
    s.replace(s.find("DEPTH"), 5, std::to_string(d));
    return render_film(*scene_from_json(s)).at(2, 2).rgb.x;
  };
  EXPECT_EQ(with_depth(1), 0.0);
  EXPECT_NEAR(with_depth(2), 0.8 * 0.5, 1e-9);  // the film sums in 2^-32 steps  // the reflected ray escapes to the background
}

TEST(Render, ImageDoesNotDependOnThreadCount) {
  std::string text = floor_scene(R"(, {"type": "sphere", "center": [0.5, 1, 0], "radius": 1, "material": "tinted"})");
  const std::string size = "\"width\": 16, \"height\": 16";
  text.replace(text.find(size), size.size(), "\"width\": 40, \"height\": 33, \"spp\": 3");
  auto scene = scene_from_json(text);
  std::vector<Film> films;
  for (int threads : {1, 2, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    films.push_back(render_film(*scene, 3, 42));
  }
  const Film other_seed = render_film(*scene, 3, 43);
  bool seed_matters = false;
  for (int y = 0; y < 33; ++y)
    for (int x = 0; x < 40; ++x) {
      ASSERT_EQ(films[0].at(x, y).rgb, films[1].at(x, y).rgb) << x << "," << y;
      ASSERT_EQ(films[0].at(x, y).rgb, films[2].at(x, y).rgb) << x << "," << y;
      seed_matters |= films[0].at(x, y).rgb != other_seed.at(x, y).rgb;
    }
  EXPECT_TRUE(seed_matters);
}

class NanIntegrator final : public SamplingIntegrator {
 public:
  Color li(const Scene&, const Ray& ray, Sampler&, AovSample*) const override {
    return ray.direction.x > 0.05 ? Color(std::nan(""), 0, 0) : Color(0.5);
  }
  std::string name() const override { return "nan"; }
};

TEST(Render, NonFiniteSamplesAreCountedAndLeftOut) {
  auto scene = scene_from_json(floor_scene(""));
  FilmSettings settings = scene->film;
  settings.spp = 2;
  Film film(settings);
  NanIntegrator().render(*scene, film, {});
  EXPECT_GT(film.nonfinite_samples(), 0u);
  EXPECT_NE(film.nonfinite_summary().find("NaN/Inf samples in"), std::string::npos);
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) EXPECT_TRUE(is_finite(film.at(x, y).rgb));
}

}  // namespace
}  // namespace glint::test
