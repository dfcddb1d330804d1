// Plugin loading: the ABI version is read first; a mismatch or a non-plugin is a clear error.
#include "test_util.h"

namespace glint::test {
namespace {

const std::string kDir = GLINT_TEST_PLUGIN_DIR;

TEST(Plugins, EveryBuiltInPluginIsFound) {
  for (const char* name : {"pinhole", "thin_lens", "orthographic"}) EXPECT_NE(plugins().find(PluginKind::Camera, name), nullptr);
  for (const char* name : {"sphere", "quadric", "mesh"}) EXPECT_NE(plugins().find(PluginKind::Shape, name), nullptr);
  for (const char* name : {"phong", "mirror", "glass"}) EXPECT_NE(plugins().find(PluginKind::Material, name), nullptr);
  for (const char* name : {"point", "directional"}) EXPECT_NE(plugins().find(PluginKind::Light, name), nullptr);
  EXPECT_NE(plugins().find(PluginKind::Texture, "checker"), nullptr);
  EXPECT_NE(plugins().find(PluginKind::Integrator, "whitted"), nullptr);
  EXPECT_TRUE(plugins().load_errors().empty());
}

TEST(Plugins, WrongAbiIsRefusedBeforeRegistering) {
  Registry r;
  EXPECT_EQ(r.load_library(kDir + "/test_plugin_wrong_abi.so"),
            kDir + "/test_plugin_wrong_abi.so: built for plugin ABI 999, but this glint has ABI " +
                std::to_string(kPluginAbiVersion) + "; rebuild the plugin");
  EXPECT_TRUE(r.entries().empty());
}

TEST(Plugins, NotAPluginIsRefused) {
  Registry r;
  EXPECT_EQ(r.load_library(kDir + "/test_plugin_not_a_plugin.so"),
            kDir + "/test_plugin_not_a_plugin.so: not a glint plugin (it exports no glint_plugin_abi_version)");
}

TEST(Plugins, LoadErrorsAreCollectedAndNamedWhenAPluginIsMissing) {
  Registry r;
  r.load_directories({kDir});
  EXPECT_EQ(r.load_errors().size(), 2u);
  auto doc = Document::parse_string(R"({"camera": {"type": "pinhole"}})", "s.json");
  try {
    build_scene(describe_json_scene(std::move(doc)), r, {}, nullptr);
    FAIL();
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.substr(0, 47), "s.json:1: unknown camera type \"pinhole\" (known:");
    EXPECT_NE(m.find("note: " + kDir + "/test_plugin_wrong_abi.so: built for plugin ABI 999"), std::string::npos);
  }
}

}  // namespace
}  // namespace glint::test
