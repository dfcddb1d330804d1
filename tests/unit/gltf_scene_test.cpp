// The glTF front end: node hierarchies, the camera, light units and material choices against
// hand-computed answers (docs/gltf.md), the spot light's cone, and mesh primitive selection.
#include "glint/contract/light.h"
#include "glint/frontend/gltf_scene.h"
#include "test_util.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <fstream>
#include <unistd.h>

namespace glint::test {
namespace {

namespace fs = std::filesystem;

std::string base64(const std::string& text) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  std::string out;
  for (size_t i = 0; i < text.size(); i += 3) {
    const size_t left = std::min<size_t>(3, text.size() - i);
    uint32_t n = uint32_t(bytes[i]) << 16;
    if (left > 1) n |= uint32_t(bytes[i + 1]) << 8;
    if (left > 2) n |= bytes[i + 2];
    for (size_t k = 0; k < 4; ++k) out += k <= left ? digits[(n >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

// One triangle (0,0,0), (1,0,0), (0,1,0) as 36 bytes of floats, base64.
std::string triangle_buffer() {
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  return base64(std::string(reinterpret_cast<const char*>(v), sizeof v));
}

// A glTF with one triangle mesh (one primitive per material given) and the nodes given.
Json gltf(Json nodes, Json scene_nodes, Json materials = Json::array(), Json extra = Json::object()) {
  Json primitives = Json::array();
  for (size_t i = 0; i < std::max<size_t>(materials.size(), 1); ++i) {
    Json p = {{"attributes", {{"POSITION", 0}}}, {"mode", 4}};
    if (!materials.empty()) p["material"] = i;
    primitives.push_back(p);
  }
  Json g = {{"asset", {{"version", "2.0"}}},
            {"scene", 0},
            {"scenes", Json::array({{{"nodes", scene_nodes}}})},
            {"nodes", nodes},
            {"meshes", Json::array({{{"primitives", primitives}}})},
            {"accessors", Json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"},
                                        {"min", {0, 0, 0}}, {"max", {1, 1, 0}}}})},
            {"bufferViews", Json::array({{{"buffer", 0}, {"byteLength", 36}}})},
            {"buffers", Json::array({{{"byteLength", 36},
                                      {"uri", "data:application/octet-stream;base64," + triangle_buffer()}}})},
            {"cameras", Json::array({{{"type", "perspective"},
                                      {"perspective", {{"yfov", 0.5}, {"aspectRatio", 1.5}, {"znear", 0.1}}}}})}};
  if (!materials.empty()) g["materials"] = materials;
  g.update(extra);
  return g;
}

class GltfSceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("glint-gltf-test-" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const Json& j, const std::string& name = "s.gltf") {
    const fs::path p = dir_ / name;
    std::ofstream(p) << j.dump(1);
    return p;
  }
  Json translate(const Json& j) { return translate_gltf_scene(write(j)).document->root(); }
  std::string error(const Json& j) {
    try {
      translate_gltf_scene(write(j));
    } catch (const SceneError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

Vec3 vec(const Json& j) { return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); }

// The 16 numbers of a "matrix" step, row by row, as a matrix.
Mat4 matrix(const Json& shape) {
  const Json& v = shape["transform"][0]["matrix"];
  Mat4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = v[size_t(r * 4 + c)].get<double>();
  return m;
}

Json quaternion(const Vec3& axis, double degrees) {  // glTF order x, y, z, w
  const double s = std::sin(radians(degrees) / 2);
  const Vec3 a = glm::normalize(axis) * s;
  return {a.x, a.y, a.z, std::cos(radians(degrees) / 2)};
}

void expect_near(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST_F(GltfSceneTest, CameraFromANodeHierarchy) {
  // The rig turns 90 degrees about y (x, y, z) -> (z, y, -x), scales by 2 and moves by (1, 2, 3);
  // its child camera stands at (0, 0, 5) tilted 30 degrees down about x.
  const Json nodes = {{{"translation", {1, 2, 3}}, {"rotation", quaternion({0, 1, 0}, 90)}, {"scale", {2, 2, 2}},
                       {"children", {1}}},
                      {{"camera", 0}, {"translation", {0, 0, 5}}, {"rotation", quaternion({1, 0, 0}, -30)}}};
  const Json root = translate(gltf(nodes, {0}));
  const Json& cam = root["camera"];
  EXPECT_EQ(cam["type"], "pinhole");
  // Position: (0, 0, 5) scaled to (0, 0, 10), turned to (10, 0, 0), moved to (11, 2, 3).
  expect_near(vec(cam["position"]), Vec3(11, 2, 3));
  // Looking down -z tilted down 30 degrees: (0, -1/2, -sqrt(3)/2), turned: (-sqrt(3)/2, -1/2, 0).
  expect_near(vec(cam["look_at"]) - vec(cam["position"]), Vec3(-std::sqrt(3.0) / 2, -0.5, 0));
  expect_near(vec(cam["up"]), Vec3(-0.5, std::sqrt(3.0) / 2, 0));
  EXPECT_NEAR(cam["fov"].get<double>(), 0.5 * 180 / kPi, 1e-12);
  EXPECT_EQ(root["film"]["width"], 720);  // 480 * aspectRatio 1.5
  EXPECT_EQ(root["film"]["height"], 480);
}

TEST_F(GltfSceneTest, CameraChosenByIndexOrName) {
  // Two cameras, "near" (0) at z = 5 and "far" (1) at z = 20; the first is the default.
  Json g = gltf({{{"camera", 0}, {"translation", {0, 0, 5}}}, {{"camera", 1}, {"translation", {0, 0, 20}}}}, {0, 1});
  g["cameras"][0]["name"] = "near";
  g["cameras"].push_back({{"type", "perspective"}, {"name", "far"}, {"perspective", {{"yfov", 0.3}, {"znear", 0.1}}}});
  const fs::path file = write(g);
  const auto z = [&](const std::string& camera) {
    return translate_gltf_scene(file, camera).document->root()["camera"]["position"][2].get<double>();
  };
  EXPECT_EQ(z(""), 5);
  EXPECT_EQ(z("1"), 20);
  EXPECT_EQ(z("far"), 20);
  EXPECT_EQ(z("near"), 5);
  try {
    translate_gltf_scene(file, "side");
    ADD_FAILURE() << "a camera the file lacks must be an error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(R"(--camera side: no perspective camera of the default scene has that index or name (cameras: camera 0 "near", camera 1 "far"))"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(GltfSceneTest, TheBuiltCameraLooksWhereTheNodeLooks) {
  const Json nodes = {{{"camera", 0}, {"translation", {0, 1, 4}}}};
  auto scene = load_scene(write(gltf(nodes, {0})), plugins(), {}, {}, nullptr);
  expect_near(scene->camera().position(), Vec3(0, 1, 4));
  CameraSample s;
  s.film = Vec2(0.5, 0.5);
  expect_near(scene->camera().generate_ray(s).direction, Vec3(0, 0, -1));
}

TEST_F(GltfSceneTest, WorldMatricesComposeParentThenChild) {
  // Parent: translate (1, 0, 0) after a 90-degree turn about z; child: translate (0, 2, 0) after a
  // scale (3, 1, 1) in x. The child's (1, 0, 0): scaled (3, 0, 0), moved (3, 2, 0), turned
  // (-2, 3, 0), moved (-1, 3, 0). Composed the other way round it would land elsewhere.
  const Json nodes = {{{"camera", 0}},
                      {{"translation", {1, 0, 0}}, {"rotation", quaternion({0, 0, 1}, 90)}, {"children", {2}}},
                      {{"mesh", 0}, {"translation", {0, 2, 0}}, {"scale", {3, 1, 1}}},
                      {{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 4, 5, 6, 1}}}};
  const Json root = translate(gltf(nodes, {0, 1, 3}));
  ASSERT_EQ(root["shapes"].size(), 2u);
  const Json& child = root["shapes"][0];
  EXPECT_EQ(child["type"], "mesh");
  EXPECT_EQ(child["file"], "s.gltf");
  EXPECT_EQ(child["mesh"], 0);
  EXPECT_EQ(child["primitive"], 0);
  expect_near(Vec3(matrix(child) * Vec4(1, 0, 0, 1)), Vec3(-1, 3, 0));
  expect_near(Vec3(matrix(child) * Vec4(0, 0, 1, 1)), Vec3(-1, 0, 1));
  // A node "matrix" is column by column; glint's step is row by row: translation in the last column.
  const Json& v = root["shapes"][1]["transform"][0]["matrix"];
  EXPECT_EQ(v[3], 4);
  EXPECT_EQ(v[7], 5);
  EXPECT_EQ(v[11], 6);
  EXPECT_EQ(v[12], 0);
  // And the built mesh lies there: the triangle's corner (1, 0, 0) at (-1, 3, 0).
  auto scene = load_scene(write(gltf(nodes, {0, 1})), plugins(), {}, {}, nullptr);
  ASSERT_EQ(scene->shapes().size(), 1u);
  const Bounds3 b = scene->shapes()[0]->bounds();
  expect_near(b.lo, Vec3(-2, 0, 0), 1e-6);  // corners (-1, 0, 0), (-1, 3, 0), (-2, 0, 0)
  expect_near(b.hi, Vec3(-1, 3, 0), 1e-6);
}

TEST_F(GltfSceneTest, LightUnitsAreConvertedToIrradiance) {
  const Json lights = {{"KHR_lights_punctual",
                        {{"lights",
                          {{{"type", "point"}, {"intensity", 10}, {"color", {1, 0.5, 0}}, {"range", 3}},
                           {{"type", "directional"}, {"intensity", 3}},
                           {{"type", "spot"},
                            {"intensity", 8},
                            {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.4}}}}}}}}};
  const Json nodes = {{{"camera", 0}, {"translation", {0, 0, 10}}},
                      {{"translation", {0, 4, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}},
                      {{"rotation", quaternion({1, 0, 0}, -90)}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}},
                      {{"translation", {0, 2, 0}}, {"rotation", quaternion({1, 0, 0}, -90)},
                       {"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}}};
  const auto path = write(gltf(nodes, {0, 1, 2, 3}, Json::array(), {{"extensions", lights}}));
  const GltfScene g = translate_gltf_scene(path);
  const Json& l = g.document->root()["lights"];
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0]["type"], "point");
  EXPECT_EQ(l[0]["falloff"], "inverse_square");
  EXPECT_NEAR(l[0]["color"][0].get<double>(), 10 / kPi, 1e-15);
  EXPECT_NEAR(l[0]["color"][1].get<double>(), 5 / kPi, 1e-15);
  EXPECT_EQ(l[1]["type"], "directional");
  expect_near(vec(l[1]["direction"]), Vec3(0, -1, 0));  // -z turned down by -90 degrees about x
  EXPECT_EQ(l[2]["type"], "spot");
  EXPECT_NEAR(l[2]["inner_angle"].get<double>(), 0.2 * 180 / kPi, 1e-12);
  EXPECT_NEAR(l[2]["outer_angle"].get<double>(), 0.4 * 180 / kPi, 1e-12);
  ASSERT_EQ(g.warnings.size(), 1u);
  EXPECT_NE(g.warnings[0].find("\"range\" is ignored"), std::string::npos) << g.warnings[0];

  // Built: a surface at the origin facing each light receives E = I/d^2 lux (point: 10/16 and
  // 5/16; spot on its axis: 8/4), and the directional light's E = 3 lux.
  auto scene = load_scene(path, plugins(), {}, {}, nullptr);
  const auto& built = scene->lights();
  ASSERT_EQ(built.size(), 3u);
  const LightSample point = built[0]->sample(Vec3(0.0), Vec2(0.5));
  EXPECT_NEAR(point.irradiance.r, 10.0 / 16, 1e-12);
  EXPECT_NEAR(point.irradiance.g, 5.0 / 16, 1e-12);
  expect_near(point.wi, Vec3(0, 1, 0));
  EXPECT_NEAR(built[1]->sample(Vec3(0.0), Vec2(0.5)).irradiance.g, 3, 1e-12);
  EXPECT_NEAR(built[2]->sample(Vec3(0.0), Vec2(0.5)).irradiance.b, 2, 1e-12);
}

TEST_F(GltfSceneTest, MaterialsMapToPrincipledOrGlass) {
  auto pbr = [](Json base, double metallic, double roughness) {
    return Json{{"baseColorFactor", base}, {"metallicFactor", metallic}, {"roughnessFactor", roughness}};
  };
  const Json materials = {
      {{"name", "matte"},
       {"pbrMetallicRoughness", pbr({0.5, 0.25, 0.125, 1}, 0, 0.5)},
       {"extensions",
        {{"KHR_materials_specular", {{"specularFactor", 0.5}, {"specularColorFactor", {1, 0.5, 0.25}}}}}}},
      {{"name", "chrome"}, {"pbrMetallicRoughness", pbr({0.9, 0.8, 0.7, 1}, 1, 0.1)}},
      {{"name", "water"},
       {"pbrMetallicRoughness", pbr({1, 1, 1, 1}, 0, 0)},
       {"extensions", {{"KHR_materials_transmission", {{"transmissionFactor", 1}}}, {"KHR_materials_ior", {{"ior", 1.33}}}}}},
      {{"name", "glass"},
       {"pbrMetallicRoughness", pbr({0.9, 1, 0.9, 1}, 0, 0)},
       {"extensions", {{"KHR_materials_transmission", {{"transmissionFactor", 0.8}}}}}},
      {{"name", "brushed"},
       {"pbrMetallicRoughness", pbr({0.6, 0.3, 0.3, 1}, 1, 1)},
       {"emissiveFactor", {1, 0.5, 0}},
       {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}}}}},
      {{"name", "textured"},
       {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"baseColorFactor", {0.5, 0.5, 1, 1}},
                                 {"metallicRoughnessTexture", {{"index", 1}}}}},
       {"normalTexture", {{"index", 1}, {"scale", 0.5}}},
       {"emissiveFactor", {1, 1, 1}},
       {"emissiveTexture", {{"index", 0}}},
       {"doubleSided", true}},
      {{"name", "embedded"},
       {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 2}}}, {"baseColorFactor", {0.2, 0.3, 0.4, 1}}}}}};
  const Json textures = {
      {"textures", {{{"source", 0}, {"sampler", 0}}, {{"source", 1}}, {{"source", 2}}}},
      {"samplers", {{{"wrapS", 33071}, {"wrapT", 33071}}}},
      {"images", {{{"uri", "chart%20one.png"}}, {{"uri", "mr.png"}}, {{"bufferView", 0}, {"mimeType", "image/png"}}}}};
  const Json nodes = {{{"camera", 0}}, {{"mesh", 0}}};
  const GltfScene g = translate_gltf_scene(write(gltf(nodes, {0, 1}, materials, textures)));
  const Json& m = g.document->root()["materials"];
  ASSERT_EQ(m.size(), 7u);
  EXPECT_EQ(m["matte"], Json({{"type", "principled"}, {"base_color", {0.5, 0.25, 0.125}}, {"metallic", 0},
                              {"roughness", 0.5}, {"ior", 1.5}, {"specular", 0.5},
                              {"specular_color", {1, 0.5, 0.25}}}));
  EXPECT_EQ(m["chrome"]["type"], "principled");
  EXPECT_EQ(m["chrome"]["base_color"], Json({0.9, 0.8, 0.7}));
  EXPECT_EQ(m["chrome"]["metallic"], 1);
  EXPECT_EQ(m["chrome"]["roughness"], 0.1);
  EXPECT_EQ(m["water"]["type"], "glass");
  EXPECT_EQ(m["water"]["ior"], 1.33);
  EXPECT_EQ(m["glass"]["type"], "glass");
  EXPECT_EQ(m["glass"]["ior"], 1.5);  // KHR_materials_ior's default
  EXPECT_EQ(m["glass"]["tint"], Json({0.9, 1, 0.9}));
  EXPECT_EQ(m["brushed"]["roughness"], 1);
  // Emission: the factor times KHR_materials_emissive_strength, from the front face of a
  // single-sided material; a texture (sRGB) from both faces of a double-sided one.
  EXPECT_EQ(m["brushed"]["emission"], Json({1, 0.5, 0}));
  EXPECT_EQ(m["brushed"]["emission_strength"], 4);
  EXPECT_EQ(m["brushed"]["emission_two_sided"], false);
  EXPECT_EQ(m["textured"]["emission"], Json({{"type", "image"}, {"file", "chart one.png"}, {"colorspace", "sRGB"},
                                            {"wrap", "clamp"}}));
  EXPECT_FALSE(m["textured"].contains("emission_two_sided"));
  // The normal texture, read as data, with its scale.
  EXPECT_EQ(m["textured"]["normal_map"], Json({{"type", "image"}, {"file", "mr.png"}, {"colorspace", "raw"}}));
  EXPECT_EQ(m["textured"]["normal_scale"], 0.5);
  // A texture beside the file: an sRGB image times the factor, the URI decoded, the sampler's wrap;
  // the packed metallic-roughness texture read as data. glTF's defaults: metallic 1, roughness 1.
  EXPECT_EQ(m["textured"]["base_color"], Json({{"type", "image"}, {"file", "chart one.png"}, {"colorspace", "sRGB"},
                                              {"scale", {0.5, 0.5, 1}}, {"wrap", "clamp"}}));
  EXPECT_EQ(m["textured"]["metallic_roughness"], Json({{"type", "image"}, {"file", "mr.png"}, {"colorspace", "raw"}}));
  EXPECT_EQ(m["textured"]["metallic"], 1);
  EXPECT_EQ(m["textured"]["roughness"], 1);
  // An image inside the file: read from the file by index.
  EXPECT_EQ(m["embedded"]["base_color"], Json({{"type", "image"}, {"file", "s.gltf"}, {"colorspace", "sRGB"},
                                               {"scale", {0.2, 0.3, 0.4}}, {"gltf_image", 2}}));
  // Each shape names its primitive's material.
  EXPECT_EQ(g.document->root()["shapes"][1]["material"], "chrome");
  // One warning per topic, not per material.
  ASSERT_EQ(g.warnings.size(), 1u);
  EXPECT_NE(g.warnings[0].find("it has no lights"), std::string::npos) << g.warnings[0];
}

TEST_F(GltfSceneTest, SpecularGlossinessIsADielectricOfThatF0) {
  const Json materials = {{{"name", "sg"},
                           {"pbrMetallicRoughness", {{"metallicFactor", 1}}},  // the fallback, not read
                           {"extensions",
                            {{"KHR_materials_pbrSpecularGlossiness",
                              {{"diffuseFactor", {0.5, 0.4, 0.3, 1}},
                               {"specularFactor", {0.2, 0.1, 0.04}},
                               {"glossinessFactor", 0.75}}}}}}};
  const Json root = translate(gltf({{{"camera", 0}}, {{"mesh", 0}}}, {0, 1}, materials));
  EXPECT_EQ(root["materials"]["sg"], Json({{"type", "principled"}, {"base_color", {0.5, 0.4, 0.3}}, {"metallic", 0},
                                           {"roughness", 0.25}, {"ior", 1.5},
                                           {"specular_color", {0.2 / 0.04, 0.1 / 0.04, 1.0}}}));
}

TEST_F(GltfSceneTest, TextureTransformInGlintsUvFrame) {
  // glTF: uv' = o + R(r) S uv, v down, with R(r) = [[cos r, sin r], [-sin r, cos r]]. glint's uv is
  // (u, 1 - v): a point must land on the same texel either way.
  const double r = 0.7;
  const Vec2 o(0.25, -0.5), sc(2, 3);
  const Json materials = {{{"name", "m"},
                           {"pbrMetallicRoughness",
                            {{"baseColorTexture",
                              {{"index", 0},
                               {"extensions",
                                {{"KHR_texture_transform",
                                  {{"offset", {o.x, o.y}}, {"rotation", r}, {"scale", {sc.x, sc.y}}}}}}}}}}}};
  const Json images = {{"textures", {{{"source", 0}}}}, {"images", {{{"uri", "a.png"}}}}};
  const Json root = translate(gltf({{{"camera", 0}}, {{"mesh", 0}}}, {0, 1}, materials, images));
  const Json& t = root["materials"]["m"]["base_color"];
  for (const Vec2 uv : {Vec2(0.1, 0.2), Vec2(0.8, 0.4)}) {
    const Vec2 q = uv * sc;
    const Vec2 gltf_st(o.x + std::cos(r) * q.x + std::sin(r) * q.y, o.y - std::sin(r) * q.x + std::cos(r) * q.y);
    // glint: st = R_ccw(rotate) (scale g) + offset with g = (u, 1 - v); the image is read at (s, 1 - t).
    const Vec2 g(uv.x, 1 - uv.y), gs = g * Vec2(t["uv_scale"][0].get<double>(), t["uv_scale"][1].get<double>());
    const double a = radians(t["uv_rotate"].get<double>());
    const Vec2 st(std::cos(a) * gs.x - std::sin(a) * gs.y + t["uv_offset"][0].get<double>(),
                  std::sin(a) * gs.x + std::cos(a) * gs.y + t["uv_offset"][1].get<double>());
    EXPECT_NEAR(st.x, gltf_st.x, 1e-12);
    EXPECT_NEAR(1 - st.y, gltf_st.y, 1e-12);
  }
}

TEST_F(GltfSceneTest, AnImageInsideTheFileReadsAsTheSameImageBesideIt) {
  const fs::path chart = fs::path(GLINT_SOURCE_DIR) / "scenes" / "textures" / "chart.png";
  fs::copy_file(chart, dir_ / "chart.png");
  setenv("GLINT_GLTF_IMAGE_CACHE", (dir_ / "cache").c_str(), 1);
  std::ifstream in(chart, std::ios::binary);
  const std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const Json materials = {{{"name", "m"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  const Json images = {{"textures", {{{"source", 0}}}},
                       {"images", {{{"uri", "data:image/png;base64," + base64(png)}}}}};
  auto inside = load_scene(write(gltf({{{"camera", 0}}, {{"mesh", 0}}}, {0, 1}, materials, images)), plugins(), {}, {},
                           nullptr);
  auto beside = scene_from_json(R"({"film": {"width": 4, "height": 4}, "camera": {"type": "pinhole"},
    "materials": {"m": {"type": "diffuse", "reflectance": {"type": "image", "file": ")" +
                                    (dir_ / "chart.png").string() + R"(", "colorspace": "sRGB"}}}, "shapes": []})");
  int cached = 0;  // the image, as its PNG bytes, and its seal
  for (const auto& e : fs::directory_iterator(dir_ / "cache")) cached += e.path().extension() == ".png";
  EXPECT_EQ(cached, 1);
  for (const Vec2 uv : {Vec2(0.1, 0.2), Vec2(0.5, 0.5), Vec2(0.9, 0.3)}) {
    Hit hit;
    hit.uv = uv;
    const Color a = inside->materials.at("m")->albedo(hit), b = beside->materials.at("m")->albedo(hit);
    expect_near(a, b, 0);
  }
  unsetenv("GLINT_GLTF_IMAGE_CACHE");
}

TEST_F(GltfSceneTest, OneWarningForTheSameProblemInManyNodes) {
  // A triangle, and three points on a line: a degenerate one.
  const float v[18] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 2, 0, 0};
  const Json buffer = {
      {"accessors", Json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 6}, {"type", "VEC3"},
                                  {"min", {0, 0, 0}}, {"max", {2, 1, 0}}}})},
      {"bufferViews", Json::array({{{"buffer", 0}, {"byteLength", 72}}})},
      {"buffers", Json::array({{{"byteLength", 72},
                                {"uri", "data:application/octet-stream;base64," +
                                            base64(std::string(reinterpret_cast<const char*>(v), sizeof v))}}})}};
  std::vector<std::string> warnings;
  const Json nodes = {{{"camera", 0}}, {{"mesh", 0}}, {{"mesh", 0}}, {{"mesh", 0}}};
  load_scene(write(gltf(nodes, {0, 1, 2, 3}, Json::array(), buffer)), plugins(), {}, {}, &warnings);
  const std::string expected = (dir_ / "s.gltf").string() +
                               ": warning: skipped 3 degenerate triangles in all, in 3 places, the first at (node 1";
  EXPECT_EQ(std::count_if(warnings.begin(), warnings.end(),
                          [](const std::string& w) { return w.find("degenerate") != std::string::npos; }),
            1);
  EXPECT_TRUE(std::any_of(warnings.begin(), warnings.end(),
                          [&](const std::string& w) { return w.rfind(expected, 0) == 0; }))
      << testing::PrintToString(warnings);
}

TEST_F(GltfSceneTest, APrimitiveWithoutMaterialGetsGltfsDefault) {
  const Json root = translate(gltf({{{"camera", 0}}, {{"mesh", 0}}}, {0, 1}));
  EXPECT_EQ(root["shapes"][0]["material"], "default");
  EXPECT_EQ(root["materials"]["default"],
            Json({{"type", "principled"}, {"base_color", {1, 1, 1}}, {"metallic", 1}, {"roughness", 1}, {"ior", 1.5}}));
}

TEST_F(GltfSceneTest, AFileWithoutCameraOrLightsIsFramedAndLit) {
  // The triangle (0,0,0), (1,0,0), (0,1,0): bounds (0,0,0)-(1,1,0), centre (0.5,0.5,0), radius
  // sqrt(2)/2, seen from the front and 20 degrees up at 1.05 r / sin(20 degrees).
  const GltfScene g = translate_gltf_scene(write(gltf({{{"mesh", 0}}}, {0})));
  const Json& root = g.document->root();
  const double distance = 1.05 * std::sqrt(0.5) / std::sin(radians(20));
  const Vec3 eye = Vec3(0.5, 0.5, 0) + distance * Vec3(0, std::sin(radians(20)), std::cos(radians(20)));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(root["camera"]["position"][i].get<double>(), eye[i], 1e-12);
  EXPECT_EQ(root["camera"]["look_at"], Json({0.5, 0.5, 0.0}));
  EXPECT_EQ(root["camera"]["fov"], 40);
  EXPECT_EQ(root["lights"], Json::array({{{"type", "environment"}, {"color", 1.0}}}));
  ASSERT_EQ(g.warnings.size(), 2u);
  EXPECT_NE(g.warnings[0].find("it has no camera; framed from the front"), std::string::npos) << g.warnings[0];
  EXPECT_NE(g.warnings[1].find("it has no lights; lit by a uniform white environment"), std::string::npos);
  // Nothing to frame: an error.
  EXPECT_EQ(error(gltf(Json::array(), Json::array())),
            (dir_ / "s.gltf").string() + ": has no camera in its default scene and no mesh to frame with one");
  // An orthographic camera is not used: framed instead.
  Json ortho = gltf({{{"camera", 0}}, {{"mesh", 0}}}, {0, 1});
  ortho["cameras"][0] = {{"type", "orthographic"},
                         {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}};
  EXPECT_EQ(translate(ortho)["camera"]["look_at"], Json({0.5, 0.5, 0.0}));
}

TEST_F(GltfSceneTest, ErrorsNameTheFileAndTheElement) {
  std::ofstream(dir_ / "bad.gltf") << "{\"asset\": ";
  try {
    translate_gltf_scene(dir_ / "bad.gltf");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir_ / "bad.gltf").string() + ": cannot read glTF", 0), 0u) << e.what();
  }
  // A value the builder refuses is located at the glTF element it came from.
  Json g = gltf({{{"camera", 0}}, {{"mesh", 0}}}, {0, 1},
                {{{"name", "neg"}, {"extensions", {{"KHR_materials_transmission", {{"transmissionFactor", 1}}},
                                                   {"KHR_materials_ior", {{"ior", -2}}}}}}});
  try {
    load_scene(write(g), plugins(), {}, {}, nullptr);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), (dir_ / "s.gltf").string() + " (material 0 \"neg\"): \"ior\" must be > 0, not -2");
  }
}

TEST_F(GltfSceneTest, SetAndResolutionWorkOnGltfScenes) {
  const auto path = write(gltf({{{"camera", 0}}, {{"mesh", 0}}}, {0, 1}));
  auto scene = load_scene(path, plugins(), {"film.width=32", "film.spp=3"}, {}, nullptr);
  EXPECT_EQ(scene->film.width, 32);
  EXPECT_EQ(scene->film.height, 480);
  EXPECT_EQ(scene->film.spp, 3);
  BuildOverrides o;
  o.width = 20;
  o.height = 10;
  auto again = load_scene(path, plugins(), {}, o, nullptr);
  EXPECT_EQ(again->film.width, 20);
  EXPECT_EQ(again->hash, load_scene(path, plugins(), {}, {}, nullptr)->hash);
  EXPECT_NE(again->hash, scene->hash);
}

TEST_F(GltfSceneTest, MeshShapesSelectOnePrimitive) {
  const Json two = {{{"name", "a"}}, {{"name", "b"}}};
  write(gltf({{{"mesh", 0}}}, {0}, two), "m.gltf");
  const std::string file = "\"file\": \"" + (dir_ / "m.gltf").string() + "\"";
  EXPECT_EQ(single_shape("{\"type\": \"mesh\", " + file + "}")->shapes()[0]->triangle_count(), 2u);
  EXPECT_EQ(single_shape("{\"type\": \"mesh\", " + file + ", \"mesh\": 0}")->shapes()[0]->triangle_count(), 2u);
  EXPECT_EQ(single_shape("{\"type\": \"mesh\", " + file + ", \"mesh\": 0, \"primitive\": 1}")->shapes()[0]->triangle_count(),
            1u);
  auto err = [&](const std::string& extra) {
    return scene_error(R"({"camera": {"type": "pinhole"}, "shapes": [{"type": "mesh", )" + file + extra + "}]}");
  };
  EXPECT_EQ(err(", \"mesh\": 1"), "test.json:1: \"file\": " + (dir_ / "m.gltf").string() +
                                      ": there is no mesh 1 (the file has 1)");
  EXPECT_EQ(err(", \"mesh\": 0, \"primitive\": 2"),
            "test.json:1: \"file\": " + (dir_ / "m.gltf").string() + ": mesh 0 has no primitive 2 (it has 2)");
  EXPECT_EQ(err(", \"primitive\": 0"), "test.json:1: \"primitive\": needs \"mesh\" too");
}

// POV-Ray's spotlight: full inside inner_angle, nothing outside outer_angle, smoothstep in the
// cosine between, all times cos^tightness.
TEST(SpotLight, ConeFollowsPovRay) {
  auto light = [](const std::string& extra) {
    auto s = scene_from_json(R"({"camera": {"type": "pinhole"}, "lights": [{"type": "spot", "position": [0, 0, 0],
      "direction": [0, -1, 0], "color": 2, "inner_angle": 20, "outer_angle": 40)" + extra + "}]}");
    return s->lights()[0];
  };
  const auto spot = light("");
  auto at = [](const std::shared_ptr<Light>& l, double degrees) {  // a point at distance 1, off the axis
    return l->sample(Vec3(std::sin(radians(degrees)), -std::cos(radians(degrees)), 0), Vec2(0.5)).irradiance.r;
  };
  EXPECT_NEAR(at(spot, 0), 2 * kPi, 1e-12);
  EXPECT_NEAR(at(spot, 19.9), 2 * kPi, 1e-12);
  EXPECT_EQ(at(spot, 40.1), 0);
  EXPECT_EQ(at(spot, 120), 0);
  const double c_in = std::cos(radians(20)), c_out = std::cos(radians(40));
  const double mid = std::acos((c_in + c_out) / 2) * 180 / kPi;  // u = 1/2: smoothstep 1/2
  EXPECT_NEAR(at(spot, mid), kPi, 1e-9);
  const double quarter = std::acos(c_out + (c_in - c_out) / 4) * 180 / kPi;  // u = 1/4: 3/16 - 2/64
  EXPECT_NEAR(at(spot, quarter), 2 * kPi * (3.0 / 16 - 2.0 / 64), 1e-9);
  const auto tight = light(", \"tightness\": 3, \"falloff\": \"inverse_square\"");
  EXPECT_NEAR(at(tight, 10), 2 * kPi * std::pow(std::cos(radians(10)), 3), 1e-12);
  EXPECT_NEAR(tight->sample(Vec3(0, -2, 0), Vec2(0.5)).irradiance.r, 2 * kPi / 4, 1e-12);
  EXPECT_EQ(scene_error(R"({"camera": {"type": "pinhole"}, "lights": [{"type": "spot", "position": [0, 0, 0],
      "direction": [0, -1, 0], "inner_angle": 50, "outer_angle": 40}]})"),
            "test.json:2: \"inner_angle\": must not be wider than \"outer_angle\"");
}

}  // namespace
}  // namespace glint::test
