// Parameter validation: each error names the file, the line and the key.
#include "test_util.h"

namespace glint::test {
namespace {

const std::string kHead = R"({"camera": {"type": "pinhole"},
"materials": {"m": {"type": "phong"}},
"shapes": [
)";

std::string shape_error(const std::string& shape) { return scene_error(kHead + shape + "\n]}"); }

TEST(Params, MissingRequiredValue) {
  EXPECT_EQ(scene_error(R"({"camera": {"type": "pinhole"},
    "lights": [{"type": "point"}]})"),
            "test.json:2: light \"point\" needs parameter \"position\" (Position)");
}

TEST(Params, WrongType) {
  EXPECT_EQ(shape_error(R"({"type": "sphere", "radius": "big"})"),
            "test.json:4: \"radius\" must be a number, not string \"big\"");
  EXPECT_EQ(shape_error(R"({"type": "sphere", "center": [1, 2]})"),
            "test.json:4: \"center\" must be an array of 3 numbers, not an array of 2");
}

TEST(Params, UnknownKeySuggestsTheNearestName) {
  EXPECT_EQ(shape_error(R"({"type": "sphere", "raduis": 1})"),
            "test.json:4: unknown parameter \"raduis\" for shape \"sphere\" (did you mean \"radius\"?)");
}

TEST(Params, OutOfRange) {
  EXPECT_EQ(shape_error(R"({"type": "sphere", "radius": -1})"), "test.json:4: \"radius\" must be > 0, not -1");
  EXPECT_EQ(scene_error(R"({"camera": {"type": "pinhole"},
    "materials": {"g": {"type": "glass", "ior": 0}}})"),
            "test.json:2: \"ior\" must be > 0, not 0");
}

TEST(Params, NaNAndInfinityAreRejected) {
  EXPECT_EQ(shape_error(R"({"type": "sphere", "radius": "NaN"})"),
            "test.json:4: \"radius\" must be a number, not string \"NaN\"");
  EXPECT_EQ(shape_error(R"({"type": "sphere", "radius": 1e999})"),
            "test.json:4: JSON syntax error: number overflow parsing '1e999'");
}

TEST(Params, UnknownPluginAndWrongKind) {
  const std::string unknown = shape_error(R"({"type": "spehre"})");
  EXPECT_EQ(unknown.rfind("test.json:4: unknown shape type \"spehre\" (did you mean \"sphere\"?) (known: ", 0), 0u) << unknown;
  EXPECT_NE(unknown.find(" sphere,"), std::string::npos) << unknown;
  EXPECT_EQ(shape_error(R"({"type": "point"})"), "test.json:4: \"point\" is a light, not a shape");
}

TEST(Params, UnknownMaterialName) {
  EXPECT_EQ(shape_error(R"({"type": "sphere", "material": "gold"})"),
            "test.json:4: no material named \"gold\" in \"materials\" (known: m)");
}

TEST(Params, TopLevelAndFilmChecks) {
  EXPECT_EQ(scene_error("{\"camera\": {\"type\": \"pinhole\"},\n\"lihgts\": []}"),
            "test.json:2: unknown top-level key \"lihgts\" (did you mean \"lights\"?) (known: film, camera, integrator, "
            "materials, shapes, "
            "lights, background, ambient_light, fog, include, description)");
  EXPECT_EQ(scene_error("{}"), "test.json:1: the scene has no \"camera\"");
  EXPECT_EQ(scene_error("{\"camera\": {\"type\": \"pinhole\"},\n\"film\": {\"width\": 0}}"),
            "test.json:2: \"width\" must be in [1, 32768], not 0");
  EXPECT_EQ(scene_error("{\"camera\": {\"type\": \"pinhole\"},\n\"film\": {\"width\": 30000, \"height\": 30000}}"),
            "test.json:2: a film of 30000x30000 pixels is larger than glint renders (at most 2^28 pixels)");
}

TEST(Params, SingularTransformAndQuadricWithoutSurface) {
  EXPECT_EQ(shape_error(R"({"type": "sphere", "transform": [{"scale": [1, 0, 1]}]})"),
            "test.json:4: bad transform: transform matrix is singular (determinant 0)");
  // Nearly singular is a flattening against the largest stretch, not a small determinant: a
  // needle 1e5 long and 0.01 thick is fine, a disc 1e-13 thin is not.
  EXPECT_EQ(shape_error(R"({"type": "sphere", "transform": [{"scale": [0.01, 0.01, 1e5]}, {"rotate": {"axis": [1, 1, 0], "angle": 30}}]})"), "");
  EXPECT_NE(shape_error(R"({"type": "sphere", "transform": [{"scale": [1, 1e-13, 1]}]})").find("singular"),
            std::string::npos);
  EXPECT_EQ(shape_error(R"({"type": "quadric", "coefficients": [0,0,0,0,0,0,0,0,0,1]})"),
            "test.json:4: \"coefficients\": describes no surface: every term in x, y, z is zero");
  // x^2 + xy + y^2 + z^2 + 1 > 0 everywhere (the xy block's eigenvalues are 1/2 and 3/2)
  EXPECT_EQ(shape_error(R"({"type": "quadric", "coefficients": [1,1,1,1,0,0,0,0,0,1]})"),
            "test.json:4: \"coefficients\": has no real points: p^T Q p keeps one sign everywhere");
  // x^2 + y^2 = 0 is the z axis; x^2 = 0 a plane counted twice
  for (const char* semidefinite : {"[1,1,0,0,0,0,0,0,0,0]", "[1,0,0,0,0,0,0,0,0,0]"})
    EXPECT_NE(shape_error(std::string(R"({"type": "quadric", "coefficients": )") + semidefinite + "}")
                  .find("has no surface: Q is semidefinite"),
              std::string::npos)
        << semidefinite;
  // x^2 + 3xy + y^2 + z^2 + 1 = 0 is a hyperboloid (eigenvalues 5/2 and -1/2): a surface
  EXPECT_EQ(shape_error(R"({"type": "quadric", "coefficients": [1,1,1,3,0,0,0,0,0,1]})"), "");
}

TEST(Params, MeshIndicesAndVertices) {
  EXPECT_EQ(shape_error(R"({"type": "mesh", "positions": [0,0,0, 1,0,0, 0,1,0], "indices": [0, 1, 3]})"),
            "test.json:4: \"indices\": index 3 is out of range (the mesh has 3 vertices)");
  std::vector<std::string> warnings;
  scene_from_json(kHead + R"({"type": "mesh", "positions": [0,0,0, 1,0,0, 0,1,0, 2,0,0],
                  "indices": [0, 1, 2, 0, 1, 3, 2, 2, 1]}]})",
                  &warnings);
  ASSERT_EQ(warnings.size(), 3u);  // the degenerate triangles, no material, no lights
  EXPECT_EQ(warnings[0], "test.json:4: warning: skipped 2 degenerate triangles");
  EXPECT_EQ(warnings[1], "test.json:4: warning: shape has no \"material\"; it renders black");
}

TEST(Params, SchemaDescribesItself) {
  const auto* e = plugins().find(PluginKind::Shape, "sphere");
  ASSERT_NE(e, nullptr);
  const std::string d = e->schema.describe();
  EXPECT_NE(d.find("radius (float, 1.0, > 0)"), std::string::npos) << d;
  EXPECT_NE(e->schema.markdown().find("| `radius` | float | `1.0` | > 0 | Radius |"), std::string::npos)
      << e->schema.markdown();
}

}  // namespace
}  // namespace glint::test
