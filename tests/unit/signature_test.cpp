// The light-transport signature: each feature from the part of the scene that makes it, caustics
// from the probe rays, the warning a method that misses paths gives, and what auto picks.
#include "glint/render/signature.h"
#include "test_util.h"

#include <algorithm>

namespace glint {
namespace {

using test::scene_from_json;

// A floor and one sphere of `ball` material, lit by `light`, seen by `camera`.
std::string ball_over_floor(const std::string& ball, const std::string& light,
                            const std::string& camera = R"({"type": "pinhole", "position": [0, 2, 6], "look_at": [0, 0.5, 0]})",
                            const std::string& integrator = R"({"type": "whitted"})") {
  return R"({"film": {"width": 16, "height": 12}, "camera": )" + camera + R"(, "integrator": )" + integrator +
         R"(, "materials": {"floor": {"type": "phong", "color": 0.8}, "ball": )" + ball + R"(},
    "shapes": [{"type": "mesh", "name": "floor", "material": "floor",
                "positions": [-20, 0, -20, 20, 0, -20, 20, 0, 20, -20, 0, 20], "indices": [0, 2, 1, 0, 3, 2]},
               {"type": "sphere", "name": "ball", "material": "ball", "center": [0, 1, 0], "radius": 0.5}],
    "lights": [)" + light + "]}";
}

const char* kGlass = R"({"type": "glass", "ior": 1.5})";
const char* kPhysicalPoint = R"({"type": "point", "position": [0, 4, 0], "color": 4, "falloff": "inverse_square"})";
const char* kPovPoint = R"({"type": "point", "position": [0, 4, 0], "color": 1})";

bool has_line(const std::vector<std::string>& lines, const std::string& text) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

// The cheapest integrator the built-in plugins offer for these Transport features.
std::string cheapest(unsigned features) {
  const Registry::Entry* e = cheapest_integrator(test::plugins(), features);
  return e ? e->schema.name : "none";
}

TEST(Signature, DiffuseOnlyIsEDL) {
  auto scene = scene_from_json(ball_over_floor(R"({"type": "phong", "color": 0.5})", kPovPoint));
  const TransportSignature sig = transport_signature(*scene);
  EXPECT_EQ(sig.paths, "E D L");
  EXPECT_EQ(sig.features, unsigned(kTransportDeltaLights));
  EXPECT_EQ(sig.evidence(kTransportDeltaLights), "point light #0");
}

// POV-Ray's highlights are evaluated at the lights: part of D, not a G bounce.
TEST(Signature, PhongHighlightsAreNotGlossyBounces) {
  auto scene = scene_from_json(ball_over_floor(R"({"type": "phong", "color": 0.5, "phong": 0.8})", kPovPoint));
  EXPECT_EQ(transport_signature(*scene).paths, "E D L");
}

TEST(Signature, GlassUnderAPovRayLightIsWhitted) {
  // No-falloff lights have no finite power: no photons, no caustics (nor does POV-Ray draw any).
  auto scene = scene_from_json(ball_over_floor(kGlass, kPovPoint));
  const TransportSignature sig = transport_signature(*scene);
  EXPECT_EQ(sig.paths, "E S* D L");
  EXPECT_EQ(sig.features, unsigned(kTransportDeltaLights));
  EXPECT_EQ(sig.specular, std::vector<std::string>{"glass sphere \"ball\""});
}

TEST(Signature, GlassSphereUnderAPhysicalPointLightMakesCaustics) {
  std::vector<std::string> warnings;
  auto scene = scene_from_json(ball_over_floor(kGlass, kPhysicalPoint), &warnings);
  const TransportSignature sig = transport_signature(*scene);
  EXPECT_EQ(sig.paths, "E S* D S+ L");
  EXPECT_TRUE(sig.features & kTransportCaustics);
  EXPECT_EQ(sig.evidence(kTransportCaustics), "glass sphere \"ball\" over diffuse \"floor\"");
  // Whitted renders this scene, and says once which paths it leaves out.
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "test.json:1: warning: whitted misses L S+ D paths (caustics of \"ball\" on \"floor\"); "
                         "try \"auto\" or \"light_tracer\"");
}

TEST(Signature, ConvexMirrorSpreadsLightTooThinForACaustic) {
  // A mirror ball catches pi r^2 of the light and throws it over the whole floor: a few percent
  // of the direct light, far below the threshold.
  auto scene = scene_from_json(ball_over_floor(R"({"type": "mirror"})", kPhysicalPoint));
  const TransportSignature sig = transport_signature(*scene);
  EXPECT_EQ(sig.paths, "E S* D L");
  EXPECT_FALSE(sig.features & kTransportCaustics);
}

TEST(Signature, FlatMirrorThrowsTheLightOntoTheFloor) {
  // A mirror tilted 45 degrees beside a light sends it down onto the floor: a reflected light.
  auto scene = scene_from_json(R"({"camera": {"type": "pinhole", "position": [0, 2, 8], "look_at": [0, 0, 0]},
    "materials": {"floor": {"type": "phong", "color": 0.8}, "mirror": {"type": "mirror"}},
    "shapes": [{"type": "mesh", "name": "floor", "material": "floor",
                "positions": [-20, 0, -20, 20, 0, -20, 20, 0, 20, -20, 0, 20], "indices": [0, 2, 1, 0, 3, 2]},
               {"type": "mesh", "name": "tilted mirror", "material": "mirror",
                "positions": [2, 2, -1, 2, 2, 1, 3, 1, 1, 3, 1, -1], "indices": [0, 1, 2, 0, 2, 3]}],
    "lights": [{"type": "point", "position": [0, 1.5, 0], "color": 1, "falloff": "inverse_square"}]})");
  const TransportSignature sig = transport_signature(*scene);
  EXPECT_EQ(sig.paths, "E S* D S+ L");
  EXPECT_EQ(sig.evidence(kTransportCaustics), "mirror mesh \"tilted mirror\" over diffuse \"floor\"");
}

TEST(Signature, AnOccludedSpecularShapeMakesNoCaustic) {
  // A box over the glass ball keeps the light off it.
  auto scene = scene_from_json(R"({"camera": {"type": "pinhole", "position": [0, 2, 6], "look_at": [0, 0.5, 0]},
    "materials": {"floor": {"type": "phong", "color": 0.8}, "glass": {"type": "glass"}},
    "shapes": [{"type": "mesh", "name": "floor", "material": "floor",
                "positions": [-20, 0, -20, 20, 0, -20, 20, 0, 20, -20, 0, 20], "indices": [0, 2, 1, 0, 3, 2]},
               {"type": "sphere", "name": "ball", "material": "glass", "center": [0, 1, 0], "radius": 0.5},
               {"type": "box", "name": "roof", "material": "floor", "min": [-3, 2, -3], "max": [3, 2.2, 3]}],
    "lights": [{"type": "point", "position": [0, 4, 0], "color": 4, "falloff": "inverse_square"}]})");
  EXPECT_EQ(transport_signature(*scene).paths, "E S* D L");
}

TEST(Signature, AreaLightMeansSoftShadows) {
  auto scene = scene_from_json(ball_over_floor(
      R"({"type": "phong", "color": 0.5})",
      R"({"type": "rect", "center": [0, 3, 0], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1], "color": 2})", 
      R"({"type": "pinhole", "position": [0, 2, 6], "look_at": [0, 0.5, 0]})", R"({"type": "distributed"})"));
  const TransportSignature sig = transport_signature(*scene);
  EXPECT_EQ(sig.paths, "E D L");
  EXPECT_EQ(sig.features, unsigned(kTransportAreaLights));
  EXPECT_EQ(sig.evidence(kTransportAreaLights), "rect light #0");
  EXPECT_EQ(missing_paths(sig, kTransportDeltaLights | kTransportLens), "soft shadows (rect light #0)");
  EXPECT_EQ(cheapest(sig.features), "distributed");
}

TEST(Signature, ThinLensMeansDepthOfField) {
  auto scene = scene_from_json(ball_over_floor(
      R"({"type": "phong", "color": 0.5})", kPovPoint,
      R"({"type": "thin_lens", "position": [0, 2, 6], "look_at": [0, 0.5, 0], "aperture_radius": 0.1,
          "focus_distance": 6})"));
  const TransportSignature sig = transport_signature(*scene);
  EXPECT_EQ(sig.paths, "E D L");
  EXPECT_EQ(sig.features, unsigned(kTransportDeltaLights | kTransportLens));
  // Whitted samples the lens at every pixel sample: the cheapest method that covers the lens.
  EXPECT_EQ(cheapest(sig.features), "whitted");
}

TEST(Signature, RoughMirrorIsAGlossyBounce) {
  auto scene = scene_from_json(ball_over_floor(R"({"type": "mirror", "roughness": 0.3})", kPovPoint));
  const TransportSignature sig = transport_signature(*scene);
  EXPECT_EQ(sig.paths, "E G* D L");
  EXPECT_EQ(sig.glossy, std::vector<std::string>{"mirror sphere \"ball\""});
  EXPECT_EQ(missing_paths(sig, kTransportDeltaLights), "E G paths (glossy mirror sphere \"ball\")");
}

TEST(Signature, MovingShapeMeansMotionBlur) {
  auto scene = scene_from_json(R"({"camera": {"type": "pinhole", "position": [0, 2, 6], "look_at": [0, 0.5, 0]},
    "integrator": {"type": "distributed"},
    "materials": {"m": {"type": "phong", "color": 0.5}},
    "shapes": [{"type": "sphere", "name": "rolling", "material": "m", "radius": 0.5,
                "transform": [{"translate": [0, 0.5, 0]}], "transform_end": [{"translate": [1, 0.5, 0]}]}],
    "lights": [{"type": "point", "position": [0, 4, 0]}]})");
  const TransportSignature sig = transport_signature(*scene);
  EXPECT_TRUE(sig.features & kTransportMotion);
  EXPECT_EQ(sig.evidence(kTransportMotion), "phong sphere \"rolling\"");
}

TEST(Signature, InterreflectionOnlyWhenAskedFor) {
  auto scene = scene_from_json(ball_over_floor(R"({"type": "phong", "color": 0.5})", kPovPoint));
  SignatureOptions asked;
  asked.interreflection = true;
  const TransportSignature sig = transport_signature(*scene, asked);
  EXPECT_EQ(sig.paths, "E D* D L");
  EXPECT_EQ(cheapest(sig.features), "path");
}

TEST(Signature, MethodsAndTheirDescriptions) {
  EXPECT_EQ(cheapest(kTransportDeltaLights), "whitted");
  EXPECT_EQ(cheapest(kTransportDeltaLights | kTransportMotion), "distributed");
  EXPECT_EQ(cheapest(kTransportDeltaLights | kTransportCaustics), "light_tracer");
  EXPECT_EQ(test::plugins().find(PluginKind::Integrator, "light_tracer")->schema.coverage.method,
            "whitted + caustic photons");
  EXPECT_EQ(cheapest(kTransportAreaLights | kTransportCaustics), "path");
  EXPECT_EQ(cheapest(kTransportEnvironment), "path");
}

TEST(Signature, TheProbesAreDeterministic) {
  auto a = scene_from_json(ball_over_floor(kGlass, kPhysicalPoint));
  auto b = scene_from_json(ball_over_floor(kGlass, kPhysicalPoint));
  EXPECT_EQ(transport_signature(*a).describe(), transport_signature(*b).describe());
}

TEST(Signature, InterreflectionWhereNoAmbientTermStandsInForIt) {
  // A Lambertian ball has no ambient term: the light the floor sends it is in the image.
  auto physical = scene_from_json(ball_over_floor(R"({"type": "diffuse"})", kPovPoint));
  EXPECT_EQ(transport_signature(*physical).paths, "E D* D L");
  EXPECT_EQ(transport_signature(*physical).evidence(kTransportInterreflection),
            "between phong mesh \"floor\", diffuse sphere \"ball\"");
  // POV-Ray's finish with its ambient term stands in for it, unless the scene has no ambient light.
  auto pov = scene_from_json(ball_over_floor(R"({"type": "phong", "color": 0.5})", kPovPoint));
  EXPECT_EQ(transport_signature(*pov).paths, "E D L");
  std::string dark = ball_over_floor(R"({"type": "phong", "color": 0.5})", kPovPoint);
  dark.insert(1, R"("ambient_light": 0, )");
  EXPECT_EQ(transport_signature(*scene_from_json(dark)).paths, "E D* D L");
  // One convex diffuse shape cannot light itself.
  auto alone = scene_from_json(R"({"film": {"width": 8, "height": 8}, "camera": {"type": "pinhole", "position": [0, 0, 5]},
    "materials": {"m": {"type": "diffuse"}}, "shapes": [{"type": "sphere", "material": "m"}],
    "lights": [{"type": "point", "position": [0, 4, 4]}]})");
  EXPECT_EQ(transport_signature(*alone).paths, "E D L");
}

// What a person would write for each bundled scene.
TEST(Signature, BundledScenes) {
  const std::pair<const char*, const char*> expected[] = {
      {"whitted", "E S* D L"},
      {"quadrics", "E S* D L"},
      {"teapot", "E D L"},
      {"subdiv", "E S* D L"},
      {"torus", "E S* D L"},
      {"gltf_mesh", "E S* D L"},
      {"thin_lens", "E S* D L  (depth of field: thin-lens camera)"},
      {"csg_lens", "E S* D L"},
      {"csg_hollow_glass", "E S* D L"},
      {"instances", "E S* D L"},
      {"soft_shadow", "E D L  (soft shadows: rect light #0)"},
      {"dof", "E D L  (depth of field: thin-lens camera)"},
      {"glossy", "E G* D L  (soft shadows: rect light #0; glossy: mirror plane \"floor\", mirror sphere \"copper "
                 "ball\", glass sphere \"frosted ball\")"},
      {"motion_blur", "E D L  (motion blur: phong sphere \"sliding ball\", phong mesh \"spinning cube\")"},
      {"caustic_glass_sphere", "E S* D S+ L  (caustics: glass sphere \"glass ball\" over diffuse \"floor\")"},
      {"caustic_lens", "E S* D S+ L  (caustics: glass csg \"lens\" over diffuse \"floor\")"},
      {"caustic_mirror_ring", "E S* D S+ L  (caustics: mirror csg \"half ring\" over diffuse \"floor\")"},
      {"cornell_box", "E D* D L  (soft shadows: rect light #0; interreflection: between diffuse mesh \"floor\", "
                      "diffuse mesh \"ceiling\", diffuse mesh \"back wall\", diffuse mesh \"red wall\" and 3 more)"},
  };
  for (const auto& [name, signature] : expected) {
    const std::string path = std::string(GLINT_SOURCE_DIR) + "/scenes/" + name + ".json";
    if (!std::filesystem::exists(path)) continue;  // scenes still being written elsewhere
    auto scene = load_scene(path, test::plugins(), {}, {}, nullptr);
    EXPECT_EQ(transport_signature(*scene).describe(), signature) << name;
  }
}

TEST(AutoIntegrator, PicksWhittedForWhittedPaths) {
  std::vector<std::string> warnings;
  auto scene = scene_from_json(ball_over_floor(kGlass, kPovPoint, R"({"type": "pinhole", "position": [0, 2, 6], "look_at": [0, 0.5, 0]})",
                                               R"({"type": "auto"})"),
                               &warnings);
  EXPECT_EQ(warnings, std::vector<std::string>{"test.json:1: signature: E S* D L  ->  whitted"});
  EXPECT_EQ(scene->integrator().transport(), unsigned(kTransportDeltaLights | kTransportLens));
}

TEST(AutoIntegrator, AddsCausticPhotons) {
  std::vector<std::string> warnings;
  auto scene = scene_from_json(ball_over_floor(kGlass, kPhysicalPoint, R"({"type": "pinhole", "position": [0, 2, 6], "look_at": [0, 0.5, 0]})",
                                               R"({"type": "auto"})"),
                               &warnings);
  ASSERT_FALSE(warnings.empty());
  EXPECT_EQ(warnings[0], "test.json:1: signature: E S* D S+ L  ->  whitted + caustic photons (glass sphere \"ball\" "
                         "over diffuse \"floor\"); integrator \"light_tracer\"");
  EXPECT_TRUE(scene->integrator().transport() & kTransportCaustics);
}

TEST(AutoIntegrator, NamesTheIntegratorItNeedsWhenItIsMissing) {
  // A registry with auto and whitted only.
  Registry registry;
  const auto dir = plugin_search_path({}).back();
  for (const char* lib : {"integrator_auto", "integrator_whitted", "camera_pinhole", "shape_mesh", "shape_sphere",
                          "material_phong", "material_glass", "light_point"})
    ASSERT_EQ(registry.load_library(dir / (std::string(lib) + ".so")), "") << lib;
  auto doc = Document::parse_string(ball_over_floor(kGlass, kPhysicalPoint,
                                                    R"({"type": "pinhole", "position": [0, 2, 6], "look_at": [0, 0.5, 0]})",
                                                    R"({"type": "auto"})"),
                                    "test.json");
  try {
    build_scene(describe_json_scene(doc), registry, {}, nullptr);
    FAIL() << "built without light_tracer";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()),
              "test.json:1: auto needs an integrator that covers E S* D S+ L (glass sphere \"ball\" over "
              "diffuse \"floor\") and no plugin registers one (known integrators: auto, whitted)");
  }
}

}  // namespace
}  // namespace glint
