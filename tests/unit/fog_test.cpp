// POV-Ray's fog (render/fog.h): optical depths against their integrals, the blend against values
// read off POV-Ray 3.7's own renders (8-bit PNGs, so to 2/255) and the scene's fog through Whitted
// (the POV-Ray import of fog blocks is in pov_scene_test.cpp).
#include "integrator_test_util.h"

#include "glint/render/fog.h"

namespace glint::test {
namespace {

constexpr double kEightBit = 2.0 / 255;

FogLayer constant(const Color& c, double distance, double filter = 0, double transmit = 0) {
  FogLayer l;
  l.color = c;
  l.distance = distance;
  l.filter = filter;
  l.transmit = transmit;
  return l;
}

void expect_color(const Color& a, const Color& b, double tolerance) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tolerance) << "channel " << i;
}

TEST(Fog, ConstantFogAgainstPovRay) {
  // An object of colour (0.8, 0.6, 0.4) 10 units away, a background of (0.2, 0.4, 0.6), a fog of
  // colour (0.9, 0.5, 0.1) and distance 10, with filter and transmit; POV-Ray's pixels beside.
  const Color object(0.8, 0.6, 0.4), background(0.2, 0.4, 0.6), c(0.9, 0.5, 0.1);
  struct Case {
    double filter, transmit;
    Color seen_object, seen_background;
  };
  for (const Case& k : {Case{0, 0, {0.8627, 0.5373, 0.2118}, {0.902, 0.502, 0.102}},
                        Case{0.5, 0, {0.8471, 0.4824, 0.1451}, {0.902, 0.502, 0.102}},
                        Case{1, 0, {0.8353, 0.4275, 0.0784}, {0.902, 0.502, 0.102}},
                        Case{0, 0.3, {0.8627, 0.5373, 0.2118}, {0.6902, 0.4706, 0.251}},
                        Case{0, 0.8, {0.8196, 0.5804, 0.3412}, {0.3412, 0.4196, 0.502}},
                        Case{0.5, 0.3, {0.8471, 0.4824, 0.1451}, {0.6863, 0.4392, 0.1686}}}) {
    Fog fog;
    fog.layers.push_back(constant(c, 10, k.filter, k.transmit));
    SCOPED_TRACE("filter " + std::to_string(k.filter) + ", transmit " + std::to_string(k.transmit));
    expect_color(fog.over(Vec3(0.0), Vec3(0, 0, 1), 10).apply(object), k.seen_object, kEightBit);
    expect_color(fog.over(Vec3(0.0), Vec3(0, 0, 1), kInfinity).apply(background), k.seen_background, kEightBit);
  }
}

TEST(Fog, LayersMultiplyWhatTheyLeaveAndAddWhatTheyAdd) {
  // Two constant fogs (POV-Ray gives the same pixel in either order).
  Fog fog;
  fog.layers = {constant(Color(0.9, 0.1, 0.1), 10), constant(Color(0.1, 0.1, 0.9), 20)};
  expect_color(fog.over(Vec3(0.0), Vec3(0, 0, 1), 10).apply(Color(0.8, 0.6, 0.4)), Color(0.7882, 0.2353, 0.5059),
               kEightBit);
}

TEST(Fog, GroundFogDepthIsTheIntegralOfItsDensity) {
  FogLayer l;
  l.ground = true;
  l.offset = 0.5;
  l.altitude = 2;
  const auto density = [&](double h) {
    return h <= l.offset ? 1.0 : 1.0 / (1.0 + std::pow((h - l.offset) / l.altitude, 2));
  };
  const auto numeric = [&](const Vec3& o, const Vec3& d, double length) {
    const int n = 200000;
    double s = 0;
    for (int i = 0; i < n; ++i) s += density(o.y + d.y * length * (i + 0.5) / n);
    return s * length / n;
  };
  for (const Vec3& o : {Vec3(0, -1, 0), Vec3(1, 0.5, 2), Vec3(0, 3, 0)})
    for (const Vec3& d : {glm::normalize(Vec3(0, 4, 10)), glm::normalize(Vec3(1, -3, 2)), Vec3(1, 0, 0)})
      for (double length : {0.5, 10.0, 40.0})
        EXPECT_NEAR(l.optical_depth(o, d, length), numeric(o, d, length), 1e-6 * length)
            << o.y << " " << d.y << " " << length;
  // Up to infinite height: the whole tail of the density, a * (pi/2 - atan(h / a)) over the
  // ray's slope; level or downward rays to infinity meet infinitely much fog.
  const Vec3 up = glm::normalize(Vec3(0, 1, 2));
  EXPECT_NEAR(l.optical_depth(Vec3(0, 2.5, 0), up, kInfinity), 2 * (kPi / 2 - std::atan(1.0)) / up.y, 1e-12);
  EXPECT_TRUE(std::isinf(l.optical_depth(Vec3(0, 2.5, 0), Vec3(0, -0.6, 0.8), kInfinity)));
  EXPECT_TRUE(std::isinf(l.optical_depth(Vec3(0, 2.5, 0), Vec3(1, 0, 0), kInfinity)));
}

TEST(Fog, GroundFogAgainstPovRay) {
  // fog_type 2, colour (0.9, 0.5, 0.1), distance 10, fog_offset 0, fog_alt 1: the share k of an
  // object's light left, from POV-Ray's blue channel, for rays between these heights over 10
  // units horizontally; and the background seen up a slope of 0.4 from height 0.
  FogLayer l;
  l.ground = true;
  l.altitude = 1;
  l.distance = 10;
  l.color = Color(0.9, 0.5, 0.1);
  Fog fog;
  fog.layers.push_back(l);
  struct Case {
    double from, to, k;
  };
  for (const Case& c : {Case{0, 4, 0.6993}, Case{4, 0, 0.6993}, Case{1, 1, 0.608}}) {
    const Vec3 d = Vec3(0, c.to - c.from, 10);
    const FogBlend b = fog.over(Vec3(0, c.from, 0), glm::normalize(d), glm::length(d));
    EXPECT_NEAR(b.multiply.z, c.k, 3 * kEightBit / 0.3) << c.from << " to " << c.to;
  }
  const FogBlend sky = fog.over(Vec3(0.0), glm::normalize(Vec3(0, 4, 10)), kInfinity);
  EXPECT_NEAR(sky.multiply.z, 0.655, 3 * kEightBit / 0.5);
}

TEST(Fog, WhittedSeesTheSceneThroughItsFogAndGlassKeepsItsInsideClear) {
  auto scene = scene_from_json(R"({"film": {"width": 2, "height": 1, "filter": "box"},
    "camera": {"type": "orthographic", "position": [0, 0, -10], "look_at": [0, 0, 0],
               "image_right": [2, 0, 0], "image_up": [0, 1, 0]},
    "integrator": {"type": "whitted"}, "background": [0.2, 0.4, 0.6],
    "materials": {"e": {"type": "phong", "color": [0.8, 0.6, 0.4], "ambient": 1, "diffuse": 0}},
    "shapes": [{"type": "box", "min": [-1, -1, 0], "max": [0, 1, 1], "material": "e"}],
    "fog": [{"color": [0.9, 0.5, 0.1], "distance": 10, "filter": 0.5, "transmit": 0.3}]})");
  const Film film = render_film(*scene, 1);
  expect_color(film.at(0, 0).rgb, Color(0.8471, 0.4824, 0.1451), kEightBit);
  expect_color(film.at(1, 0).rgb, Color(0.6863, 0.4392, 0.1686), kEightBit);

  Hit inside_glass;
  auto glass = scene_from_json(R"({"camera": {"type": "pinhole"}, "materials": {"g": {"type": "glass"}},
                                   "shapes": [{"type": "sphere", "material": "g"}]})");
  inside_glass.material = glass->materials.at("g").get();
  inside_glass.front_face = false;
  EXPECT_TRUE(Scene::fog_free(inside_glass));
  inside_glass.front_face = true;
  EXPECT_FALSE(Scene::fog_free(inside_glass));
}

TEST(Fog, PathTracerSeesTheSameFogAsWhitted) {
  // A black quad emitting 2, 10 units in front of an orthographic camera, through a fog of
  // distance 10: exp(-1) 2 + (1 - exp(-1)) C in every pixel, whichever integrator.
  for (const std::string integrator : {"path", "whitted", "distributed"}) {
    auto scene = scene_from_json(R"({"film": {"width": 2, "height": 2, "filter": "box"},
      "camera": {"type": "orthographic", "position": [0, 0, -10], "look_at": [0, 0, 0],
                 "image_right": [1, 0, 0], "image_up": [0, 1, 0]},
      "integrator": {"type": ")" + integrator + R"("},
      "shapes": [{"type": "mesh", "positions": [-2,-2,0, 2,-2,0, 2,2,0, -2,2,0], "indices": [0,1,2, 0,2,3],
                  "material": {"type": "diffuse", "reflectance": 0, "emission": 2}}],
      "fog": {"color": [0.5, 0.25, 1], "distance": 10}})");
    const Film film = render_film(*scene, 4);
    const double k = std::exp(-1.0);
    expect_color(film.at(1, 1).rgb, k * Color(2.0) + (1 - k) * Color(0.5, 0.25, 1), 1e-6);
  }
}

}  // namespace
}  // namespace glint::test
