// The principled and diffuse materials against what is known: the albedo table against a finer
// quadrature and Schlick's closed form at roughness 0, white furnaces (a white metal and a white
// dielectric reflect everything at every angle and roughness, to 2 %), energy never created for
// any colour, reciprocity, chi-square of the sampling, and the delta limit.
#include "lobe_test_util.h"

#include "glint/math/microfacet_albedo.h"

namespace glint::test {
namespace {

std::string principled(double metallic, double roughness, const std::string& more = "") {
  return R"({"type": "principled", "metallic": )" + std::to_string(metallic) +
         R"(, "roughness": )" + std::to_string(roughness) + more + "}";
}

const Material& only_material(const std::unique_ptr<Scene>& scene) { return *scene->materials.at("m"); }

TEST(GgxAlbedoTable, AgreesWithAFinerQuadratureAndSchlickAtRoughnessZero) {
  const GgxAlbedoTable& table = GgxAlbedoTable::get();
  const GgxAlbedoTable fine(64);
  double worst = 0;
  for (double r = 0; r <= 1; r += 0.05)
    for (double mu = 0.01; mu <= 1; mu += 0.03) {
      const double d = std::max(std::abs(table.at(mu, r).total() - fine.at(mu, r).total()),
                                std::abs(table.at(mu, r).b - fine.at(mu, r).b));
      worst = std::max(worst, d);
    }
  std::printf("  albedo table against a 64^2 quadrature: largest difference %.2e\n", worst);
  EXPECT_LT(worst, 2e-3);  // a tenth of the 2 % the furnace allows
  // A mirror: A = 1 - (1 - mu)^5, B = (1 - mu)^5 exactly, at the nodes.
  for (int k = 1; k < GgxAlbedoTable::kMuSteps; ++k) {
    const double mu = double(k) / (GgxAlbedoTable::kMuSteps - 1), s = std::pow(1 - mu, 5);
    EXPECT_NEAR(table.at(mu, 0).a, 1 - s, 1e-4) << mu;
    EXPECT_NEAR(table.at(mu, 0).b, s, 1e-4) << mu;
  }
  // Single scattering loses energy as roughness grows; the hemispherical averages say how much.
  EXPECT_GT(table.average(0).total(), 0.999);
  EXPECT_LT(table.average(1).total(), 0.6);
  EXPECT_GT(table.average(1).total(), 0.4);
}

TEST(Principled, WhiteMetalAndWhiteDielectricPassTheFurnace) {
  const GgxAlbedoTable& table = GgxAlbedoTable::get();
  for (double metallic : {1.0, 0.0}) {
    for (double roughness : {0.1, 0.5, 1.0}) {
      auto scene = material_scene(R"("m": )" + principled(metallic, roughness, R"(, "base_color": 1)"));
      const Material& m = only_material(scene);
      for (double incidence : {0.0, 45.0, 70.0, 85.0}) {
        const Hit hit = hit_seen_from(direction_at(incidence, 20));
        const auto [a, se] = albedo(m, hit, 200000);
        const double single = table.at(hit.wo.z, roughness).total();
        std::printf("  furnace %s roughness %.1f incidence %2.0f: albedo %.4f +- %.4f (single scattering alone %.4f)\n",
                    metallic > 0 ? "metal     " : "dielectric", roughness, incidence, a, se, single);
        EXPECT_NEAR(a, 1.0, 0.02) << metallic << " " << roughness << " " << incidence;
      }
    }
  }
}

TEST(Principled, NeverReflectsMoreThanArrives) {
  const std::vector<std::string> materials = {
      principled(0, 0.3, R"(, "base_color": [0.9, 0.5, 0.1])"),
      principled(1, 0.7, R"(, "base_color": [0.95, 0.64, 0.54])"),
      principled(0.5, 0.2, R"(, "base_color": 1, "ior": 2.5)"),
      principled(0, 0.6, R"(, "base_color": 1, "specular_color": [1, 3, 5])"),
      principled(0, 0.6, R"(, "base_color": 0, "specular": 0.3)"),
  };
  for (const std::string& json : materials) {
    auto scene = material_scene(R"("m": )" + json);
    const Material& m = only_material(scene);
    for (double incidence : {0.0, 60.0, 88.0}) {
      const Hit hit = hit_seen_from(direction_at(incidence));
      const auto [a, se] = albedo(m, hit, 100000);
      EXPECT_LE(a, 1 + 4 * se) << json << " " << incidence;
    }
  }
}

TEST(Principled, IsReciprocal) {
  auto scene = material_scene(R"("m": )" + principled(0.3, 0.4, R"(, "base_color": [0.7, 0.4, 0.2], "ior": 1.8)"));
  const Material& m = only_material(scene);
  Pcg32 rng(9);
  for (int i = 0; i < 300; ++i) {
    Vec3 a = sample_cosine_hemisphere(Vec2(rng.next_double(), rng.next_double()));
    Vec3 b = sample_cosine_hemisphere(Vec2(rng.next_double(), rng.next_double()));
    a = glm::normalize(Vec3(a.x, a.y, a.z + 0.01));
    b = glm::normalize(Vec3(b.x, b.y, b.z + 0.01));
    const Color fab = m.eval(hit_seen_from(a), a, b) / b.z, fba = m.eval(hit_seen_from(b), b, a) / a.z;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(fab[c], fba[c], 1e-9 * (1 + fab[c]));
  }
}

// One test per (metallic, roughness), so that ctest spreads the 24 million samples over cores.
class PrincipledSampling : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(PrincipledSampling, SamplesMatchPdf) {
  const auto [metallic, roughness] = GetParam();
  auto scene = material_scene(R"("m": )" + principled(metallic, roughness, R"(, "base_color": [0.8, 0.6, 0.3])"));
  const Material& m = only_material(scene);
  for (double incidence : {0.0, 45.0, 80.0}) {
    const Hit hit = hit_seen_from(direction_at(incidence, 40));
    const Vec3 mirror = Vec3(-hit.wo.x, -hit.wo.y, hit.wo.z);
    char what[96];
    std::snprintf(what, sizeof what, "principled metallic %.1f roughness %.2f, incidence %.0f", metallic, roughness,
                  incidence);
    expect_lobe_matches_pdf(m, hit, mirror, what);
  }
}

INSTANTIATE_TEST_SUITE_P(MetallicRoughness, PrincipledSampling,
                         ::testing::Values(std::pair{1.0, 0.3}, std::pair{0.0, 0.5}, std::pair{0.5, 0.15},
                                           std::pair{0.0, 1.0}));

TEST(Principled, SmoothCoatingIsADeltaBranchOverTheBase) {
  auto scene = material_scene(R"("m": )" + principled(0, 0, R"(, "base_color": 1)"));
  const Material& m = only_material(scene);
  EXPECT_EQ(m.lobes(), unsigned(kLobeSpecular | kLobeReflection | kLobeDiffuse));
  for (double incidence : {0.0, 50.0, 80.0}) {
    const Hit hit = hit_seen_from(direction_at(incidence));
    SpecularBranch b[2];
    ASSERT_EQ(m.specular_branches(hit, hit.wo, b), 1);
    const double f = 0.04 + 0.96 * std::pow(1 - hit.wo.z, 5);  // Schlick, ior 1.5
    EXPECT_NEAR(b[0].weight.x, f, 1e-12);
    EXPECT_NEAR(glm::dot(b[0].direction, Vec3(-hit.wo.x, -hit.wo.y, hit.wo.z)), 1, 1e-12);
    // The base takes what the coating leaves: together, all of it.
    const auto [a, se] = albedo(m, hit, 100000);
    EXPECT_NEAR(a + f, 1.0, 4 * se + 2e-3) << incidence;
  }
  // Metal 1 as a constant: no base.
  auto metal = material_scene(R"("m": )" + principled(1, 0.4));
  EXPECT_EQ(only_material(metal).lobes(), unsigned(kLobeGlossy | kLobeReflection));
}

TEST(Diffuse, IsLambertian) {
  auto scene = material_scene(R"("m": {"type": "diffuse", "reflectance": [0.5, 0.25, 1]})");
  const Material& m = only_material(scene);
  const Hit hit = hit_seen_from(direction_at(35));
  const Vec3 wi = direction_at(60, 200);
  const Color f = m.eval(hit, hit.wo, wi);
  EXPECT_NEAR(f.x, 0.5 * 0.5 / kPi, 1e-12);
  EXPECT_NEAR(f.z, 0.5 / kPi, 1e-12);
  EXPECT_TRUE(is_black(m.eval(hit, hit.wo, Vec3(0, 0.6, -0.8))));
  const auto [a, se] = albedo(m, hit, 20000);
  EXPECT_NEAR(a, 0.5, 1e-9);  // every cosine sample weighs exactly the reflectance
  expect_lobe_matches_pdf(m, hit, Vec3(0, 0, 1), "diffuse");
}

}  // namespace
}  // namespace glint::test
