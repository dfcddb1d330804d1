// What a POV-Ray scene becomes in glint: the camera frame, the z mirror, lights, finishes and
// refusals (docs/povray_import.md, docs/povray_model.md sections 1 to 4).
#include "glint/frontend/pov_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace glint {
namespace {

Json scene(const std::string& text, bool lenient = false, std::vector<std::string>* warnings = nullptr) {
  PovImportOptions o;
  o.lenient = lenient;
  PovScene s = translate_pov_text(text, "test.pov", std::filesystem::temp_directory_path(), o);
  if (warnings) *warnings = s.warnings;
  return s.document->root();
}

std::string refusal(const std::string& text) {
  try {
    scene(text);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

void expect_vec(const Json& j, double x, double y, double z) {
  ASSERT_TRUE(j.is_array()) << j.dump();
  EXPECT_NEAR(j[0].get<double>(), x, 1e-12) << j.dump();
  EXPECT_NEAR(j[1].get<double>(), y, 1e-12) << j.dump();
  EXPECT_NEAR(j[2].get<double>(), z, 1e-12) << j.dump();
}

double degrees(double r) { return r * 180 / 3.14159265358979323846; }

TEST(PovScene, DefaultCameraIsPovRaysFrame) {
  // direction <0,0,1>, up <0,1,0>, right <1.33,0,0>: a vertical field of 2 atan(1/2), aspect 1.33.
  const Json c = scene("sphere { 0, 1 }")["camera"];
  EXPECT_EQ(c["type"], "pinhole");
  expect_vec(c["position"], 0, 0, 0);
  expect_vec(c["look_at"], 0, 0, -1);  // +z into the screen becomes glint's -z
  EXPECT_NEAR(c["fov"].get<double>(), degrees(2 * std::atan(0.5)), 1e-12);
  EXPECT_NEAR(c["aspect"].get<double>(), 1.33, 1e-12);
}

TEST(PovScene, AngleAndLookAt) {
  // angle is the horizontal field over the whole right vector (section 1).
  const Json c = scene("camera { location <0, 2, -5> right x*4/3 angle 90 look_at <0, 2, 0> }")["camera"];
  expect_vec(c["position"], 0, 2, 5);
  expect_vec(c["look_at"], 0, 2, 5 - 2.0 / 3.0);  // |D| = |R| / (2 tan 45°) = 2/3
  expect_vec(c["up"], 0, 1, 0);
  EXPECT_NEAR(c["fov"].get<double>(), degrees(2 * std::atan(0.75)), 1e-9);
  EXPECT_NEAR(c["aspect"].get<double>(), 4.0 / 3.0, 1e-12);
}

TEST(PovScene, OrthographicObliqueAndMirroredCameras) {
  // Orthographic with right and up: a view of |right| by |up|, rays along the view direction.
  Json c = scene("camera { orthographic location <0, 0, -10> right 8*x up 6*y look_at 0 }")["camera"];
  EXPECT_EQ(c["type"], "orthographic");
  expect_vec(c["position"], 0, 0, 10);
  expect_vec(c["look_at"], 0, 0, 9);
  expect_vec(c["image_right"], 8, 0, 0);
  expect_vec(c["image_up"], 0, 6, 0);
  // Without them (or with angle): what the perspective camera sees on the plane through look_at.
  c = scene("camera { orthographic location <0, 0, -10> look_at 0 angle 90 }")["camera"];
  expect_vec(c["image_right"], 20, 0, 0);
  expect_vec(c["image_up"], 0, 20 / 1.33, 0);
  // A mirror image (right against the left-handed convention) and a sheared frame keep their vectors.
  c = scene("camera { right -1.33*x }")["camera"];
  EXPECT_EQ(c["type"], "pinhole");
  expect_vec(c["image_right"], -1.33, 0, 0);
  expect_vec(c["image_up"], 0, 1, 0);
  c = scene("camera { up <0, 1, 0.5> }")["camera"];
  expect_vec(c["image_up"], 0, 1, -0.5);
  EXPECT_NE(refusal("camera { right x up 2*x }").find("right and up are parallel"), std::string::npos);
  // up along the direction leaves no handedness to read; POV-Ray then mirrors (objects/prism3a.pov).
  c = scene("camera { location <0, 0, -10> up z right x look_at 0 }")["camera"];
  EXPECT_LT(c["image_right"][0].get<double>(), 0);
}

TEST(PovScene, GeometryIsMirroredInZ) {
  const Json s = scene("sphere { <1, 2, 3>, 0.5 }\nbox { <0, 0, 1>, <1, 1, 2> }\n"
                       "cylinder { <0, 0, 0>, <0, 0, 1>, 0.25 open }\nplane { z, 2 }")["shapes"];
  expect_vec(s[0]["center"], 1, 2, -3);
  expect_vec(s[1]["min"], 0, 0, -2);
  expect_vec(s[1]["max"], 1, 1, -1);
  expect_vec(s[2]["cap"], 0, 0, -1);
  EXPECT_EQ(s[2]["open"], true);
  expect_vec(s[3]["normal"], 0, 0, -1);
  EXPECT_EQ(s[3]["offset"], 2.0);
}

TEST(PovScene, TransformsBecomeMirroredMatrices) {
  // translate z*2 then rotate y*90: POV-Ray's +x goes to -z (checked against a POV-Ray render);
  // glint's matrix is S M S.
  const Json t = scene("sphere { 0, 1 translate <1, 0, 0> rotate y*90 }")["shapes"][0]["transform"];
  ASSERT_EQ(t.size(), 1u);
  const Json& m = t[0]["matrix"];  // row by row
  EXPECT_NEAR(m[3].get<double>(), 0, 1e-12);    // x
  EXPECT_NEAR(m[11].get<double>(), 1, 1e-12);   // z: POV-Ray's -1, mirrored
  EXPECT_NEAR(m[15].get<double>(), 1, 1e-12);
}

TEST(PovScene, UnionsGroupAndCsgStays) {
  const Json s = scene("union { sphere { 0, 1 } box { -1, 1 } translate x pigment { rgb 1 } }\n"
                       "difference { box { -1, 1 } sphere { 0, 1.2 } }")["shapes"];
  ASSERT_EQ(s.size(), 3u);  // the union's two parts, each on its own, and one csg
  EXPECT_EQ(s[0]["type"], "sphere");
  EXPECT_EQ(s[1]["type"], "box");
  EXPECT_EQ(s[0]["material"], s[1]["material"]);
  EXPECT_EQ(s[2]["type"], "csg");
  EXPECT_EQ(s[2]["operation"], "difference");
  EXPECT_EQ(s[2]["shapes"].size(), 2u);
}

TEST(PovScene, FinishesMapToPhong) {
  const Json root = scene("#default { finish { ambient 0.2 } }\n"
                          "sphere { 0, 1 pigment { rgb <1, 0.5, 0> } finish { diffuse 0.7 phong 0.5 phong_size 20 "
                          "specular 0.3 roughness 0.01 reflection 0.25 brilliance 2 } }\n"
                          "sphere { 0, 2 }");
  const Json& m = root["materials"][root["shapes"][0]["material"].get<std::string>()];
  EXPECT_EQ(m["type"], "phong");
  expect_vec(m["color"], 1, 0.5, 0);
  EXPECT_EQ(m["ambient"], 0.2);  // from #default
  EXPECT_EQ(m["diffuse"], 0.7);
  EXPECT_EQ(m["phong"], 0.5);
  EXPECT_EQ(m["phong_size"], 20.0);
  EXPECT_EQ(m["specular"], 0.3);
  EXPECT_EQ(m["roughness"], 0.01);
  EXPECT_EQ(m["reflection"], 0.25);
  EXPECT_EQ(m["brilliance"], 2.0);
  // No texture: POV-Ray's default pigment is black.
  const Json& plain = root["materials"][root["shapes"][1]["material"].get<std::string>()];
  EXPECT_EQ(plain["color"], 0.0);
  EXPECT_EQ(plain["ambient"], 0.2);
}

TEST(PovScene, NormalPatternsBecomeBumps) {
  // A value pattern's slope tilts the normal by 2/15 of the amount per unit of pattern gradient,
  // differenced in 3D over the accuracy, in pattern space (section 6): the bump's frame is the
  // pattern's, mirrored like every placement, and strength and step are POV-Ray's own.
  const Json root = scene("sphere { 0, 1 pigment { rgb 1 } normal { gradient x 0.6 scale 0.25 } scale 2 }\n"
                          "plane { y, 0 normal { bumps 0.4 accuracy 0.01 } }\n"
                          "#declare N = normal { checker 0.3 }\n"
                          "box { 0, 1 normal { N scale 3 } }\n"
                          "box { 0, 1 normal { hexagon 1.5 } }");
  auto material = [&](int i) { return root["materials"][root["shapes"][i]["material"].get<std::string>()]; };
  const Json gradient = material(0);
  EXPECT_EQ(gradient["bump"]["type"], "gradient");
  EXPECT_NEAR(gradient["bump_strength"].get<double>(), 2.0 / 15 * 0.6, 1e-12);
  EXPECT_NEAR(gradient["bump_step"].get<double>(), 0.02, 1e-12);
  EXPECT_EQ(gradient["bump_frame"], gradient["bump"]["transform"]);
  // bumps: a noise height on Blinn's bump, its slope spread as POV-Ray's, in scene units.
  const Json bumps = material(1);
  EXPECT_EQ(bumps["bump"]["type"], "noise");
  EXPECT_NEAR(bumps["bump_step"].get<double>(), 0.01 / std::sqrt(3.0), 1e-12);
  EXPECT_FALSE(bumps.contains("bump_frame"));
  const Json checker = material(2);
  EXPECT_EQ(checker["bump"]["type"], "checker");
  EXPECT_EQ(checker["bump"]["color1"], 0.0);
  EXPECT_EQ(checker["bump"]["color2"], 1.0);
  EXPECT_NEAR(checker["bump_strength"].get<double>(), 2.0 / 15 * 0.3, 1e-12);
  const Json hexagon = material(3);
  EXPECT_EQ(hexagon["bump"]["type"], "hexagon");
  EXPECT_EQ(hexagon["bump"]["color2"], 0.5);
  EXPECT_EQ(hexagon["bump"]["color3"], 1.0);
  EXPECT_TRUE(hexagon.contains("bump_frame"));
  EXPECT_NE(refusal("sphere { 0, 1 normal { dents 0.5 } }").find("the normal pattern dents is not supported yet"),
            std::string::npos);
  EXPECT_NE(refusal("sphere { 0, 1 normal { bozo 0.5 slope_map { [0 <0, 1>] [1 <1, 0>] } } }")
                .find("slope_map in a normal bozo is not supported yet"),
            std::string::npos);
}

TEST(PovScene, ClearPigmentsAndLayeredTextures) {
  // A partly clear pigment lets C filter + transmit through unbent; its opacity 1 - f - t scales
  // ambient and diffuse. Layers are phong materials, each `under` the one above it.
  const Json root = scene("box { 0, 1 pigment { rgbft <1, 0.5, 0, 0.3, 0.4> } }\n"
                          "#declare T = texture { pigment { rgb <1, 0, 0> } } texture { pigment { rgbt <0, 1, 0, 0.5> } }\n"
                          "sphere { 0, 1 texture { T } }\n"
                          "plane { y, 0 texture { pigment { rgb 1 } } texture { pigment { rgbf 1 } normal { bumps 0.5 } } }");
  auto material = [&](int i) { return root["materials"][root["shapes"][i]["material"].get<std::string>()]; };
  const Json clear = material(0);
  EXPECT_EQ(clear["type"], "phong");
  expect_vec(clear["transmit"], 0.7, 0.55, 0.4);
  EXPECT_NEAR(clear["opacity"].get<double>(), 0.3, 1e-12);
  const Json layered = material(1);
  expect_vec(layered["color"], 0, 1, 0);
  EXPECT_EQ(layered["transmit"], 0.5);
  expect_vec(layered["under"]["color"], 1, 0, 0);
  EXPECT_FALSE(layered["under"].contains("under"));
  // The one normal pattern of a layered texture goes on the top, where glint applies it.
  const Json bumped = material(2);
  EXPECT_EQ(bumped["bump"]["type"], "noise");
  EXPECT_FALSE(bumped["under"].contains("bump"));
  // A pigment or finish given after a layered texture changes its top layer (POV-Ray's renders).
  const Json changed = scene("#declare T = texture { pigment { rgb 1 } } texture { pigment { rgbt <1, 1, 0, 0.5> } }\n"
                             "sphere { 0, 1 texture { T pigment { rgbt <0, 0, 1, 0.25> } finish { ambient 0.7 } } }");
  const Json top = changed["materials"][changed["shapes"][0]["material"].get<std::string>()];
  expect_vec(top["color"], 0, 0, 1);
  EXPECT_EQ(top["ambient"], 0.7);
  EXPECT_EQ(top["under"]["color"], 1.0);
  EXPECT_NE(top["under"]["ambient"], 0.7);
  EXPECT_NE(refusal("sphere { 0, 1 texture { checker texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } "
                    "pigment { rgb 0 } } }")
                .find("changing a patterned texture's pigment"),
            std::string::npos);
}

TEST(PovScene, PolynomialsKeepPovRaysOrderMirrored) {
  // A cubic x^3 + 2 z + 3 (terms 1, 19 and 20 of 20); the mirror z -> -z turns the sign of the
  // terms odd in z. polynomial { } names its terms; poly { } gives its order first.
  const Json root = scene("cubic { <1, 0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0, 2, 3> }\n"
                          "polynomial { 4, xyz(4, 0, 0): 1, xyz(0, 1, 1): -5 }\n"
                          "poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> sturm }");
  const Json& shapes = root["shapes"];
  EXPECT_EQ(shapes[0]["type"], "polynomial");
  EXPECT_EQ(shapes[0]["degree"], 3);
  const Json& c = shapes[0]["coefficients"];
  ASSERT_EQ(c.size(), 20u);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_EQ(c[18], -2.0);  // z
  EXPECT_EQ(c[19], 3.0);
  const Json& q = shapes[1]["coefficients"];
  ASSERT_EQ(q.size(), 35u);
  EXPECT_EQ(q[0], 1.0);
  EXPECT_EQ(q[28], 5.0);  // yz, odd in z
  EXPECT_EQ(shapes[2]["degree"], 2);
  EXPECT_NE(refusal("quartic { <1, 2, 3> }").find("takes 35 coefficients, not 3"), std::string::npos);
  EXPECT_NE(refusal("poly { 9, <1> }").find("a poly of order above 8 is not supported yet"), std::string::npos);
}

TEST(PovScene, TextFindsItsFontLikeAnInclude) {
  if (standard_pov_include_dirs().empty()) GTEST_SKIP() << "POV-Ray's include folder is not installed";
  const Json t = scene("text { ttf \"timrom.ttf\", \"Hi\", 0.2, <0.1, 0, 0.3> }\ntext { internal 1 \"x\" 1, 0 }")["shapes"];
  EXPECT_EQ(t[0]["type"], "text");
  EXPECT_EQ(std::filesystem::path(t[0]["font"].get<std::string>()).filename(), "timrom.ttf");
  EXPECT_TRUE(std::filesystem::path(t[0]["font"].get<std::string>()).is_absolute());
  EXPECT_EQ(t[0]["text"], "Hi");
  EXPECT_EQ(t[0]["thickness"], 0.2);
  expect_vec(t[0]["offset"], 0.1, 0, -0.3);  // mirrored, as glint's text is extruded toward -z
  EXPECT_EQ(std::filesystem::path(t[1]["font"].get<std::string>()).filename(), "timrom.ttf");  // internal 1
  EXPECT_NE(refusal("text { ttf \"no_such_font.ttf\" \"a\" 1, 0 }").find("cannot find the font"), std::string::npos);
}

TEST(PovScene, AnInvertedPartOfACsgIsItsComplement) {
  // intersection { A, B inverse } is A minus B: the inverted shape becomes an inverted union of one.
  const Json c = scene("intersection { sphere { 0, 2 } sphere { 0, 1 inverse } }")["shapes"][0];
  EXPECT_EQ(c["operation"], "intersection");
  const Json& part = c["shapes"][1];
  EXPECT_EQ(part["type"], "csg");
  EXPECT_EQ(part["operation"], "union");
  EXPECT_EQ(part["inverse"], true);
  EXPECT_EQ(part["shapes"][0]["type"], "sphere");
  EXPECT_EQ(c["shapes"][0]["type"], "sphere");  // the other part as it was
}

TEST(PovScene, ACheckerOfTexturesIsAMix) {
  // texture { checker texture { A } texture { B } } chooses A or B by the checker's cell, moved
  // with the texture (a move and a uniform scale keep POV-Ray's cells).
  const Json root = scene("plane { y, 0 texture { checker texture { pigment { rgb <1, 0, 0> } } "
                          "texture { pigment { rgb <0, 0, 1> } finish { reflection 0.5 } } translate <0.1, 0, 0.2> scale 2 } }");
  const Json m = root["materials"][root["shapes"][0]["material"].get<std::string>()];
  EXPECT_EQ(m["type"], "mix");
  expect_vec(m["a"]["color"], 1, 0, 0);
  EXPECT_EQ(m["b"]["reflection"], 0.5);
  EXPECT_EQ(m["amount"]["type"], "checker");
  EXPECT_EQ(m["amount"]["size"], 2.0);
  expect_vec(m["amount"]["offset"], -0.1, 0, 0.2 + 1 - 2e-10);  // x moved back; z through the mirror
}

TEST(PovScene, MeshTexturesAreSeenFromTheWorld) {
  // glint gives a mesh's textures the world point: a mesh scaled by 2 scales its checker with it;
  // a sphere's stays in its own frame. A turned checker keeps its cells as a transform.
  const Json root = scene("mesh { triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } pigment { checker } scale 2 }\n"
                          "sphere { 0, 1 pigment { checker } scale 2 }\n"
                          "sphere { 0, 1 pigment { checker rotate 30*y } }");
  auto colour = [&](int i) { return root["materials"][root["shapes"][i]["material"].get<std::string>()]["color"]; };
  EXPECT_EQ(colour(0)["size"], 2.0);
  EXPECT_EQ(colour(1)["size"], 1.0);
  EXPECT_TRUE(colour(2).contains("transform"));
  EXPECT_FALSE(colour(2).contains("offset"));
}

TEST(PovScene, CheckerKeepsPovRaysParity) {
  const Json root = scene("plane { y, 0 pigment { checker rgb 1, rgb 0 scale 2 } }");
  const Json& c = root["materials"]["m0"]["color"];
  EXPECT_EQ(c["type"], "checker");
  EXPECT_EQ(c["color1"], 1.0);
  EXPECT_EQ(c["color2"], 0.0);
  EXPECT_EQ(c["size"], 2.0);
  EXPECT_NEAR(c["offset"][2].get<double>(), 1.0, 1e-9);
}

// A linear prism becomes its walls (a mesh) and its caps (polygons, the inner loop a hole); open
// leaves the caps out; curved splines are refused by name.
TEST(PovScene, PrismsBecomeWallsAndCaps) {
  const Json root = scene("prism { 0, 2, 10, <0,0>, <3,0>, <3,2>, <0,2>, <0,0>, <1,1>, <2,1>, <2,1.5>, <1,1.5>, <1,1> }");
  ASSERT_EQ(root["shapes"].size(), 3u);  // a top-level union becomes its parts
  EXPECT_EQ(root["shapes"][0]["type"], "mesh");
  EXPECT_EQ(root["shapes"][0]["indices"].size(), 8u * 6u);  // two loops of four edges, two triangles each
  for (int i : {1, 2}) {
    EXPECT_EQ(root["shapes"][i]["type"], "polygon");
    EXPECT_EQ(root["shapes"][i]["hole_sizes"], Json::parse("[4]"));
  }
  EXPECT_EQ(scene("prism { 0, 1, 4, <0,0>, <1,0>, <0,1>, <0,0> open }")["shapes"].size(), 1u);
  EXPECT_NE(refusal("prism { quadratic_spline 0, 1, 5, <0,0>, <1,0>, <1,1>, <0,1>, <0,0> }").find("a prism of quadratic_splines"),
            std::string::npos);
  // A Bezier prism: 32 pieces a segment, smooth normals on its walls.
  const Json round = scene("prism { bezier_spline 0, 1, 8, <1,0>, <1,1>, <-1,1>, <-1,0>, <-1,0>, <-1,-1>, <1,-1>, <1,0> }");
  EXPECT_EQ(round["shapes"][0]["indices"].size(), 64u * 6u);
  EXPECT_EQ(round["shapes"][0]["smooth"], true);
  EXPECT_NE(refusal("prism { bezier_spline 0, 1, 5, <1,0>, <1,1>, <-1,1>, <-1,0>, <1,0> }").find("four points a segment"),
            std::string::npos);
  EXPECT_NE(refusal("prism { 0, 1, 4, <0,0>, <1,1>, <2,2>, <0,0> }").find("enclose no area"), std::string::npos);
}

// A block pattern's pigments and a pigment_map's entries are textures nested in glint's pattern;
// the outer pigment's transforms move them too, wherever they are written (measured with
// POV-Ray: a scale before the pigment_map scales its checker entry as one after it does).
TEST(PovScene, PigmentsInsidePatterns) {
  const Json checker = scene("plane { y, 0 pigment { checker pigment { gradient x }, rgb 0 scale 2 } }");
  const Json& c = checker["materials"]["m0"]["color"];
  EXPECT_EQ(c["color1"]["type"], "gradient");
  EXPECT_EQ(c["color2"], 0.0);
  const std::string gradient = "plane { y, 0 pigment { gradient x ";
  const std::string map = "pigment_map { [0.5 checker rgb 0, rgb 1 scale 3] [0.5, rgb <1, 0, 0>] } ";
  for (const std::string& text : {gradient + "scale 4 " + map + "} }", gradient + map + "scale 4 } }"}) {
    const Json root = scene(text);
    const Json& g = root["materials"]["m0"]["color"];
    EXPECT_EQ(g["type"], "gradient");
    ASSERT_EQ(g["color_map"].size(), 2u);
    EXPECT_EQ(g["color_map"][0][0], 0.5);
    const Json& inner = g["color_map"][0][1];
    EXPECT_EQ(inner["type"], "checker");
    EXPECT_EQ(inner["size"], 12.0) << text;  // its own scale 3 times the outer 4
    expect_vec(g["color_map"][1][1], 1, 0, 0);
  }
  // A light that takes light away is refused, not handed to glint's lights.
  EXPECT_NE(refusal("light_source { 0 color -0.9 }").find("a light of negative colour"), std::string::npos);
  // Patterns without a built-in colour map are grey without one, as POV-Ray renders them.
  const Json grey = scene("plane { y, 0 pigment { gradient x } }");
  EXPECT_EQ(grey["materials"]["m0"]["color"]["color_map"], Json::parse("[[0.0, 0.0], [1.0, 1.0]]"));
  const Json radial = scene("plane { y, 0 pigment { radial } }")["materials"]["m0"]["color"]["color_map"];
  ASSERT_EQ(radial.size(), 5u);
  expect_vec(radial[2][1], 0, 1, 1);  // cyan at 1/2
  EXPECT_NE(refusal("#declare M = pigment_map { [0 rgb 1] }\nplane { y, 0 pigment { bozo pigment_map { M } } }")
                .find("pigment_map"),
            std::string::npos);
}

TEST(PovScene, SkySphereIsTheBackground) {
  const Json plain = scene("sky_sphere { pigment { rgb <0.1, 0.2, 0.3> } }");
  expect_vec(plain["background"], 0.1, 0.2, 0.3);
  // A pattern is evaluated at the unit direction, mirrored like every point, its transforms kept.
  const Json sky = scene("sky_sphere { pigment { gradient y color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } "
                         "rotate x*90 }");
  const Json& b = sky["background"];
  EXPECT_EQ(b["type"], "gradient");
  expect_vec(b["direction"], 0, 1, 0);
  const Json& m = b["transform"][0]["matrix"];
  ASSERT_EQ(m.size(), 16u);
  const double want[16] = {1, 0, 0, 0, 0, 0, -1, 0, 0, -1, 0, 0, 0, 0, 0, 1};  // S Rx(90)
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(m[i].get<double>(), want[i], 1e-12) << i;
  // Declared, then used with a transform of its own: the same sky.
  const Json declared = scene("#declare S = sky_sphere { pigment { gradient y color_map { [0 rgb <1, 0, 0>] "
                              "[1 rgb <0, 0, 1>] } } }\nsky_sphere { S rotate x*90 }");
  EXPECT_EQ(declared["background"], b);
  // A transform before the pigment does not move it (as in any other block).
  const Json before = scene("sky_sphere { rotate x*90 pigment { gradient y color_map { [0 rgb 0] [1 rgb 1] } } }");
  const Json& unmoved = before["background"]["transform"][0]["matrix"];
  const double mirror[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1};
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(unmoved[i].get<double>(), mirror[i], 1e-12) << i;
}

TEST(PovScene, NoisePatternsKeepTheirMapWaveAndPlace) {
  const Json root = scene(
      "#declare M = color_map { [0 rgb 1] [0.6 color rgb <1, 0.5, 0>] [1 rgb 0] }\n"
      "sphere { 0, 1 pigment { wood color_map { M } turbulence 0.1 octaves 3 lambda 2.5 sine_wave "
      "scale <0.1, 0.1, 1> rotate x*90 } }");
  const Json& w = root["materials"]["m0"]["color"];
  EXPECT_EQ(w["type"], "wood");
  ASSERT_EQ(w["color_map"].size(), 3u);
  EXPECT_EQ(w["color_map"][1][0], 0.6);
  expect_vec(w["color_map"][1][1], 1, 0.5, 0);
  EXPECT_EQ(w["turbulence"], 0.1);
  EXPECT_EQ(w["octaves"], 3);
  EXPECT_EQ(w["lambda"], 2.5);
  EXPECT_EQ(w["wave"], "sine");
  // The pattern's matrix is S R Sc: glint's object point (mirrored) back to POV-Ray's pattern space.
  const Json& m = w["transform"][0]["matrix"];
  ASSERT_EQ(m.size(), 16u);
  const double want[16] = {0.1, 0, 0, 0, 0, 0, -1, 0, 0, -0.1, 0, 0, 0, 0, 0, 1};
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(m[i].get<double>(), want[i], 1e-12) << i;
  EXPECT_EQ(scene("plane { y, 0 pigment { spotted color_map { [0 rgb 0] [1 rgb 1] } } }")["materials"]["m0"]["color"]["type"],
            "noise");
  const Json g = scene("plane { y, 0 pigment { gradient <0, 2, 0> color_map { [0 rgb 0] [1 rgb 1] } triangle_wave "
                       "turbulence 0.3 } }")["materials"]["m0"]["color"];
  EXPECT_EQ(g["type"], "gradient");
  expect_vec(g["direction"], 0, 2, 0);
  EXPECT_EQ(g["wave"], "triangle");
  EXPECT_EQ(g["turbulence"], 0.3);
  EXPECT_EQ(refusal("plane { y, 0\n texture { gradient y texture_map { [0 T1] [1 T2] } } }"),
            "test.pov:2: texture patterns (texture { gradient ... }) is not supported yet");
  EXPECT_EQ(refusal("plane { y, 0\n pigment { gradient 0 color_map { [0 rgb 0] } } }"),
            "test.pov:2: gradient needs a direction, not <0, 0, 0>");
  // Turbulence warps the point of any noise pattern.
  EXPECT_EQ(scene("plane { y, 0\n pigment { granite turbulence 0.2 color_map { [0 rgb 0] [1 rgb 1] } } }")["materials"]
                 ["m0"]["color"]["turbulence"],
            0.2);
  // Without a map, marble has its built-in one (measured from POV-Ray: docs/povray_model.md).
  const Json marble = scene("plane { y, 0\n pigment { marble } }")["materials"]["m0"]["color"]["color_map"];
  ASSERT_EQ(marble.size(), 4u);
  EXPECT_EQ(marble[2], Json::parse("[0.9, 0.0]"));
  const Json steps = scene("plane { y, 0 pigment { bozo color_map { [0.5, rgb 0] [0.2 rgb 1] } } }")["materials"]["m0"]
                                ["color"]["color_map"];
  EXPECT_EQ(steps[1][0], 0.5);  // a value that goes back is a step where it is
  const Json cut = scene("plane { y, 0 pigment { bozo color_map { [-1 rgb 0] [0.5 rgb 1] [2 rgb 0] } } }")["materials"]
                        ["m0"]["color"]["color_map"];
  ASSERT_EQ(cut.size(), 3u) << cut.dump();
  EXPECT_EQ(cut[0][0], 0.0);
  EXPECT_NEAR(cut[0][1].get<double>(), 2.0 / 3, 1e-12);  // the colour at 0 between -1 and 0.5
  EXPECT_EQ(cut[2][0], 1.0);
  EXPECT_NEAR(cut[2][1].get<double>(), 2.0 / 3, 1e-12);
  EXPECT_NE(refusal("sphere { 0, 1 scale <1, 1e-13, 1> }").find("singular transform"), std::string::npos);
  // The older form: [a b colour1 colour2] blends from a to b.
  const Json old = scene("plane { y, 0 pigment { bozo color_map { [0, 0.5 color rgb 0 color rgb 1] "
                          "[0.5 1 rgb 1 rgb <1, 0, 0>] } } }")["materials"]["m0"]["color"]["color_map"];
  ASSERT_EQ(old.size(), 4u) << old.dump();
  EXPECT_EQ(old[1][0], 0.5);
  EXPECT_EQ(old[1][1], 1.0);
  EXPECT_EQ(old[3][0], 1.0);
  expect_vec(old[3][1], 1, 0, 0);
  const Json bozo = scene("plane { y, 0 pigment { bozo turbulence <0.1, 0.2, 0.1> color_map { [0 rgb 0] } } }")
                        ["materials"]["m0"]["color"];
  EXPECT_EQ(bozo["turbulence"], 0.2);
  expect_vec(bozo["turbulence_axes"], 0.5, 1, 0.5);
  // Turbulence by axis: its largest component, and each axis's share.
  const Json wood = scene("plane { y, 0 pigment { wood turbulence <0.1, 0.5, 1> color_map { [0 rgb 0] [1 rgb 1] } } }")
                        ["materials"]["m0"]["color"];
  EXPECT_EQ(wood["turbulence"], 1.0);
  expect_vec(wood["turbulence_axes"], 0.1, 0.5, 1);
}

TEST(PovScene, GlassAndItsLimits) {
  const Json root = scene("sphere { 0, 1 pigment { rgbf <0.9, 1, 0.9, 1> } finish { ambient 0 diffuse 0 "
                          "reflection { 0, 1 fresnel on } conserve_energy } interior { ior 1.5 fade_distance 2 "
                          "fade_power 1001 fade_color <0.5, 1, 1> } }");
  const Json& g = root["materials"]["m0"];
  EXPECT_EQ(g["type"], "glass");
  EXPECT_EQ(g["ior"], 1.5);
  expect_vec(g["tint"], 0.9, 1, 0.9);
  expect_vec(g["absorption"], 0.25, 0, 0);
  // A partly clear pigment that refracts is a clear phong with the interior's ior.
  const Json p = scene("sphere { 0, 1 pigment { rgbf <1, 0.5, 1, 0.8> } finish { phong 1 } interior { ior 1.3 } }")
                      ["materials"]["m0"];
  EXPECT_EQ(p["type"], "phong");
  EXPECT_EQ(p["ior"], 1.3);
  EXPECT_EQ(p["phong"], 1.0);
  expect_vec(p["transmit"], 0.8, 0.4, 0.8);
  EXPECT_EQ(refusal("sphere { 0, 1\n pigment { rgbf <1, 1, 1, 0.5> }\n finish { reflection { 0.1 fresnel } }\n"
                    " interior { ior 1.3 } }"),
            "test.pov:3: fresnel reflection on a refracting surface other than glass is not supported yet");
}

TEST(PovScene, Lights) {
  const Json l = scene("light_source { <1, 2, 3> color rgb <1, 0.5, 0.25> }\n"
                       "light_source { <0, 5, 0>, 2 spotlight point_at <0, 0, 1> radius 10 falloff 20 tightness 5 }\n"
                       "light_source { <0, 10, -10> rgb 1 parallel point_at 0 }\n"
                       "light_source { <0, 1, 0> rgb 1 shadowless }")["lights"];
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0]["type"], "point");
  expect_vec(l[0]["position"], 1, 2, -3);
  expect_vec(l[0]["color"], 1, 0.5, 0.25);
  EXPECT_EQ(l[1]["type"], "spot");
  expect_vec(l[1]["direction"], 0, -5, -1);
  EXPECT_EQ(l[1]["inner_angle"], 10.0);
  EXPECT_EQ(l[1]["outer_angle"], 20.0);
  EXPECT_EQ(l[1]["tightness"], 5.0);
  EXPECT_EQ(l[2]["type"], "directional");
  expect_vec(l[2]["direction"], 0, -10, -10);
  EXPECT_EQ(l[3]["shadows"], false);
  EXPECT_NE(refusal("light_source { 0, 1 cylinder }").find("cylinder in a light_source is not supported yet"),
            std::string::npos);
}

TEST(PovScene, AreaLightsAndLooksLike) {
  std::vector<std::string> warnings;
  const Json root = scene("light_source { <0, 5, 0> rgb 1 area_light <2, 0, 0>, <0, 0, 4>, 3, 5 adaptive 1 jitter\n"
                          "  looks_like { sphere { 0, 0.5 } } translate x }\n"
                          "light_source { 0, 1 spotlight point_at -y area_light x, y, 4, 4 circular orient"
                          " area_illumination }",
                          false, &warnings);
  const Json& l = root["lights"];
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0]["area_size"], Json::array({3, 5}));
  expect_vec(l[0]["area_axis1"], 2, 0, 0);
  expect_vec(l[0]["area_axis2"], 0, 0, -4);  // mirrored in z like every vector
  EXPECT_EQ(l[0]["adaptive"], 1);
  EXPECT_EQ(l[0]["jitter"], true);
  EXPECT_EQ(l[1]["type"], "spot");
  EXPECT_EQ(l[1]["circular"], true);
  EXPECT_EQ(l[1]["orient"], true);
  EXPECT_EQ(l[1]["area_illumination"], true);
  // The looks_like object sits at the light, moved with it, and casts no shadow.
  const Json& lamp = root["shapes"][0];
  EXPECT_EQ(lamp["type"], "sphere");
  EXPECT_EQ(lamp["shadows"], false);
  EXPECT_NE(lamp["transform"].dump().find("5"), std::string::npos) << lamp.dump();
  EXPECT_EQ(refusal("light_source { 0, 1 area_light x, z, 0, 2 }"),
            "test.pov:1: area_light needs 1 to 1024 points along each axis, found 0");
}

TEST(PovScene, NoShadowAndGlobalSettings) {
  const Json root = scene("global_settings { max_trace_level 9 adc_bailout 0.01 ambient_light 0.5 }\n"
                          "background { color rgb <0, 0, 0.2> }\nsphere { 0, 1 no_shadow }");
  EXPECT_EQ(root["shapes"][0]["shadows"], false);
  EXPECT_EQ(root["integrator"]["max_depth"], 9);
  EXPECT_EQ(root["integrator"]["cutoff"], 0.01);
  EXPECT_EQ(root["ambient_light"], 0.5);
  expect_vec(root["background"], 0, 0, 0.2);
}

// A lathe's mesh lies on its curve turned about y: every vertex of a linear lathe from radius 1
// to 2 over height 0 to 1 sits on that cone, x^2 + z^2 = (1 + y)^2 (z mirrored, as everywhere).
TEST(PovScene, ALatheIsItsCurveTurned) {
  const Json root = scene("lathe { linear_spline 2, <1, 0>, <2, 1> }\n");
  const Json& p = root["shapes"][0]["positions"];
  ASSERT_GT(p.size(), 3u * 256);
  for (size_t i = 0; i < p.size(); i += 3) {
    const double x = p[i].get<double>(), y = p[i + 1].get<double>(), z = p[i + 2].get<double>();
    EXPECT_NEAR(std::hypot(x, z), 1 + y, 1e-12);
  }
  EXPECT_EQ(refusal("lathe { cubic_spline 3, <1, 0>, <2, 1>, <1, 2> }"),
            "test.pov:1: a cubic_spline lathe needs at least 4 points");
  std::string huge = "lathe { cubic_spline 40000";
  for (int i = 0; i < 40000; ++i) huge += ", <1, " + std::to_string(i) + ">";
  EXPECT_EQ(refusal(huge + " }"), "test.pov:1: the lathe would need more than 20 million vertices");
}

TEST(PovScene, LenientDropsWithAWarning) {
  const std::string text = "sphere { 0, 1 }\njulia_fractal { <-0.083, 0, -0.83, -0.025> }\nbox { -1, 1 }\n";
  EXPECT_EQ(refusal(text), "test.pov:2: julia_fractal is not supported yet");
  std::vector<std::string> warnings;
  const Json root = scene(text, true, &warnings);
  EXPECT_EQ(root["shapes"].size(), 2u);
  ASSERT_FALSE(warnings.empty());
  EXPECT_EQ(warnings[0], "test.pov:2: warning: julia_fractal is not supported yet (dropped: --pov-lenient)");
}

TEST(PovScene, MeshesKeepTheirNormals) {
  const Json s = scene("mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } smooth_triangle { <0,0,0>, y, <1,0,0>, y, "
                       "<0,0,1>, y } }")["shapes"][0];
  EXPECT_EQ(s["type"], "mesh");
  EXPECT_EQ(s["positions"].size(), 18u);
  EXPECT_EQ(s["normals"].size(), 18u);
  EXPECT_EQ(s["smooth"], true);
  EXPECT_EQ(s["positions"][17].get<double>(), -1.0);  // the last corner's z, mirrored
}

TEST(PovScene, FogBlocksBecomeLayers) {
  const Json root = scene(
      "camera { location <0, 1, -5> look_at 0 }\n"
      "fog { colour rgbft <0.3, 0.5, 0.2, 1.0, 0.1> distance 150 }\n"
      "fog { fog_type 2 distance 50 color rgb 1 fog_offset 0.1 fog_alt 2.0 rotate -90*x }\n"
      "fog { distance 0 color rgb 1 }\n");  // distance 0: POV-Ray's fog off
  ASSERT_EQ(root["fog"].size(), 2u);
  EXPECT_EQ(root["fog"][0]["color"], Json({0.3, 0.5, 0.2}));
  EXPECT_EQ(root["fog"][0]["filter"], 1.0);
  EXPECT_EQ(root["fog"][0]["transmit"], 0.1);
  EXPECT_EQ(root["fog"][0]["distance"], 150);
  EXPECT_EQ(root["fog"][1]["type"], "ground");
  EXPECT_EQ(root["fog"][1]["offset"], 0.1);
  EXPECT_EQ(root["fog"][1]["altitude"], 2.0);
  // y turned -90 degrees about x is POV-Ray's -z, glint's +z (the import mirrors z).
  EXPECT_NEAR(root["fog"][1]["up"][2].get<double>(), 1, 1e-12);
  EXPECT_NE(refusal("fog { fog_type 2 distance 5 color rgb 1 turbulence 0.8 }").find("fog turbulence"),
            std::string::npos);
  EXPECT_NE(refusal("fog { distance 5 color rgb 1 } light_source { <0, 9, 0> rgb 1 media_attenuation on }")
                .find("media_attenuation"),
            std::string::npos);
}

}  // namespace
}  // namespace glint
