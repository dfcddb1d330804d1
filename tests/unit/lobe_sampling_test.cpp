// Material lobes and the lens: sampling against the claimed density (chi-square, p > 1e-3 for
// every seed), weights equal to eval / pdf, densities that integrate to the fraction of samples
// returned, energy (white furnace), reciprocity, and the limit of small roughness.
#include "lobe_test_util.h"

#include "glint/math/microfacet.h"
#include "glint/math/sampling.h"

#include <cstdio>

namespace glint::test {
namespace {

TEST(LobeSampling, GgxNormalsAndVisibleNormalsIntegrateToOne) {
  // Projected normals integrate to 1 (the microfacets cover the macro-surface), and so do the
  // normals visible from any direction: the "weak white furnace" that ties Smith's G1 to D
  // (Heitz 2014, eq. 18).
  for (double alpha : {0.05, 0.3, 1.0}) {
    const GgxDistribution ggx(alpha);
    const double projected = integrate_over_sphere([&](const Vec3& m) { return ggx.d(m) * std::max(0.0, m.z); },
                                                   Vec3(0, 0, 1));
    EXPECT_NEAR(projected, 1.0, 1e-3) << alpha;
    for (double theta : {0.0, 50.0, 85.0}) {
      const Vec3 w = direction_at(theta);
      const double visible = integrate_over_sphere([&](const Vec3& m) { return ggx.visible_pdf(w, m); }, Vec3(0, 0, 1));
      std::printf("  GGX alpha %.2f: projected normals %.6f, visible from %2.0f degrees %.6f\n", alpha, projected,
                  theta, visible);
      EXPECT_NEAR(visible, 1.0, 1e-3) << alpha << " " << theta;
    }
  }
}

TEST(LobeSampling, GlossyMirrorSamplesMatchPdf) {
  for (double roughness : {0.3, 0.6, 1.0}) {
    auto scene = material_scene(R"("m": {"type": "mirror", "fresnel": true, "roughness": )" +
                                std::to_string(roughness) + "}");
    const Material& m = *scene->materials.at("m");
    EXPECT_EQ(m.lobes(), unsigned(kLobeGlossy | kLobeReflection));
    for (double incidence : {0.0, 45.0, 80.0}) {
      const Hit hit = hit_seen_from(direction_at(incidence, 30));
      const Vec3 mirror = Vec3(-hit.wo.x, -hit.wo.y, hit.wo.z);
      char what[80];
      std::snprintf(what, sizeof what, "mirror roughness %.1f, incidence %.0f", roughness, incidence);
      expect_lobe_matches_pdf(m, hit, mirror, what);
    }
  }
}

TEST(LobeSampling, RoughGlassSamplesMatchPdfFromBothSides) {
  for (double roughness : {0.3, 0.7}) {
    auto scene = material_scene(R"("g": {"type": "glass", "ior": 1.5, "roughness": )" + std::to_string(roughness) +
                                "}");
    const Material& g = *scene->materials.at("g");
    EXPECT_EQ(g.lobes(), unsigned(kLobeGlossy | kLobeReflection | kLobeTransmission));
    for (double incidence : {10.0, 60.0, 85.0}) {
      for (bool inside : {false, true}) {  // inside: beyond the critical angle 41.8 degrees, TIR
        Vec3 wo = direction_at(incidence, 70);
        if (inside) wo.z = -wo.z;
        const Hit hit = hit_seen_from(wo);
        char what[80];
        std::snprintf(what, sizeof what, "glass roughness %.1f, incidence %.0f, %s", roughness, incidence,
                      inside ? "inside" : "outside");
        expect_lobe_matches_pdf(g, hit, Vec3(0, 0, 1), what);
      }
    }
  }
}

TEST(LobeSampling, PhongCosineSamplingMatchesPdf) {
  auto scene = material_scene(R"("p": {"type": "phong", "color": [0.8, 0.5, 0.2], "diffuse": 0.9})");
  const Material& p = *scene->materials.at("p");
  expect_lobe_matches_pdf(p, hit_seen_from(direction_at(40)), Vec3(0, 0, 1), "phong, cosine-weighted");
}

TEST(LobeSampling, ChiSquareRejectsAWrongLobePdf) {
  // The glossy mirror's samples against the pdf of a rougher lobe: the test must see it.
  auto scene = material_scene(R"("a": {"type": "mirror", "roughness": 0.5}, "b": {"type": "mirror", "roughness": 0.55})");
  const Material& a = *scene->materials.at("a");
  const Material& b = *scene->materials.at("b");
  const Hit hit = hit_seen_from(direction_at(30));
  const auto sample = [&](const Vec2& u) -> std::optional<Vec3> {
    const auto s = a.sample(hit, hit.wo, u);
    return s ? std::optional<Vec3>(s->wi) : std::nullopt;
  };
  const auto pdf = [&](const Vec3& w) { return b.pdf(hit, hit.wo, glm::normalize(w)); };
  const ChiSquareResult r = chi_square_directions(sample, pdf, Vec3(0, 0, 1), kSamples, 3);
  std::printf("  chi-square of roughness 0.5 samples against the 0.55 pdf: p = %.3g (X2 %.0f, dof %d)\n", r.p_value,
              r.statistic, r.dof);
  EXPECT_LT(r.p_value, 1e-9);
}

TEST(LobeSampling, GlossyMirrorWhiteFurnace) {
  // A white mirror without Fresnel reflects at most what arrives; single-scattering GGX loses
  // little at low roughness and more at grazing, high roughness.
  for (double roughness : {0.05, 0.2, 0.5, 1.0}) {
    auto scene = material_scene(R"("m": {"type": "mirror", "roughness": )" + std::to_string(roughness) + "}");
    const Material& m = *scene->materials.at("m");
    for (double incidence : {0.0, 60.0, 85.0}) {
      const Hit hit = hit_seen_from(direction_at(incidence));
      const auto [a, se] = albedo(m, hit, 200000);
      // The same albedo by quadrature of eval over the sphere.
      const double q = integrate_over_sphere(
          [&](const Vec3& w) { return m.eval(hit, hit.wo, glm::normalize(w)).x; }, Vec3(-hit.wo.x, -hit.wo.y, hit.wo.z));
      std::printf("  mirror furnace roughness %.2f incidence %2.0f: albedo %.5f +- %.5f, quadrature %.5f\n", roughness,
                  incidence, a, se, q);
      EXPECT_LE(a, 1 + 4 * se);
      EXPECT_NEAR(a, q, 4 * se + 2e-3);
      if (roughness <= 0.2 && incidence <= 60) EXPECT_GT(a, 0.99);
    }
  }
}

TEST(LobeSampling, RoughGlassConservesEnergyAndTendsToSmoothGlass) {
  for (double roughness : {0.02, 0.3, 0.8}) {
    auto scene = material_scene(R"("g": {"type": "glass", "ior": 1.5, "roughness": )" + std::to_string(roughness) +
                                R"(}, "s": {"type": "glass", "ior": 1.5})");
    const Material& g = *scene->materials.at("g");
    const Material& smooth = *scene->materials.at("s");
    for (double incidence : {0.0, 50.0, 80.0}) {
      for (bool inside : {false, true}) {
        Vec3 wo = direction_at(incidence);
        if (inside) wo.z = -wo.z;
        const Hit hit = hit_seen_from(wo);
        const auto [a, se] = albedo(g, hit, 200000);
        // The smooth branch's reflectance at the same angle.
        SpecularBranch b[2];
        const int n = smooth.specular_branches(hit, hit.wo, b);
        const double fresnel = b[0].weight.x, total = n == 2 ? b[0].weight.x + b[1].weight.x : b[0].weight.x;
        std::printf("  glass furnace roughness %.2f incidence %2.0f %s: albedo %.5f +- %.5f (smooth %.5f, F %.4f)\n",
                    roughness, incidence, inside ? "inside " : "outside", a, se, total, fresnel);
        EXPECT_LE(a, 1 + 4 * se);
        if (roughness < 0.05) EXPECT_NEAR(a, total, 4 * se + 5e-3);
      }
    }
  }
}

TEST(LobeSampling, ReflectionIsReciprocal) {
  // f(wo, wi) = f(wi, wo): eval includes |cos wi|, so eval(wo, wi) / |cos wi| is symmetric.
  auto scene = material_scene(R"("m": {"type": "mirror", "roughness": 0.4, "fresnel": true, "ior": 1.7},
                                 "g": {"type": "glass", "roughness": 0.4, "ior": 1.5})");
  Pcg32 rng(5);
  for (const char* name : {"m", "g"}) {
    const Material& m = *scene->materials.at(name);
    for (int i = 0; i < 200; ++i) {
      Vec3 a = sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double()));
      Vec3 b = sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double()));
      a.z = std::abs(a.z) + 0.01;
      b.z = std::abs(b.z) + 0.01;
      a = glm::normalize(a);
      b = glm::normalize(b);
      const double fab = m.eval(hit_seen_from(a), a, b).x / b.z, fba = m.eval(hit_seen_from(b), b, a).x / a.z;
      EXPECT_NEAR(fab, fba, 1e-9 * (1 + fab)) << name;
    }
  }
}

TEST(LobeSampling, RoughnessZeroKeepsTheDeltaLobes) {
  auto scene = material_scene(R"("m": {"type": "mirror"}, "g": {"type": "glass"})");
  const Material& m = *scene->materials.at("m");
  const Material& g = *scene->materials.at("g");
  EXPECT_EQ(m.lobes(), unsigned(kLobeSpecular | kLobeReflection));
  EXPECT_EQ(g.lobes(), unsigned(kLobeSpecular | kLobeReflection | kLobeTransmission));
  const Hit hit = hit_seen_from(direction_at(30));
  SpecularBranch b[2];
  EXPECT_EQ(m.specular_branches(hit, hit.wo, b), 1);
  EXPECT_EQ(g.specular_branches(hit, hit.wo, b), 2);
  EXPECT_FALSE(m.sample(hit, hit.wo, Vec2(0.3)).has_value());
  EXPECT_TRUE(is_black(g.eval(hit, hit.wo, Vec3(0, 0, 1))));
}

TEST(LensSampling, ThinLensRayOriginsAreUniformOverTheAperture) {
  auto scene = scene_from_json(R"({"film": {"width": 4, "height": 4},
    "camera": {"type": "thin_lens", "position": [1, 2, 3], "look_at": [0, 0, 0], "aperture_radius": 0.25},
    "shapes": []})");
  const Camera& camera = scene->camera();
  // The lens plane's axes: the camera's right and up, perpendicular to the view direction.
  const Vec3 forward = glm::normalize(Vec3(-1, -2, -3));
  const Vec3 right = glm::normalize(glm::cross(forward, Vec3(0, 1, 0))), up = glm::cross(right, forward);
  const int nr = 9, np = 15, n = 400000;
  std::vector<double> observed(nr * np, 0.0), expected(nr * np, double(n) / (nr * np));
  Pcg32 rng(8);
  for (int i = 0; i < n; ++i) {
    CameraSample cs;
    cs.film = Vec2(rng.next_double(), rng.next_double());
    const double a = rng.next_double();
    cs.lens = Vec2(a, rng.next_double());
    const Ray r = camera.generate_ray(cs);
    const Vec3 offset = (r.origin - Vec3(1, 2, 3)) / 0.25;
    ASSERT_NEAR(glm::dot(offset, forward), 0, 1e-12);
    const double x = glm::dot(offset, right), y = glm::dot(offset, up), r2 = x * x + y * y;
    ASSERT_LE(r2, 1 + 1e-12);
    double phi = std::atan2(y, x);
    if (phi < 0) phi += 2 * kPi;
    ++observed[std::min(nr - 1, int(r2 * nr)) * np + std::min(np - 1, int(phi / (2 * kPi) * np))];
  }
  const ChiSquareResult r = chi_square_test(observed, expected);
  std::printf("  chi-square thin-lens aperture: p = %.4f (X2 %.1f, dof %d)\n", r.p_value, r.statistic, r.dof);
  EXPECT_GT(r.p_value, kMinPValue) << r.worst_bin;
}

// For even dof = 2k, P(X >= x) = exp(-x/2) sum_{i<k} (x/2)^i / i! (a Poisson tail).
double even_dof_p_value(double x, int dof) {
  double term = std::exp(-x / 2), sum = 0;
  for (int i = 0; i < dof / 2; ++i) {
    sum += term;
    term *= (x / 2) / (i + 1);
  }
  return sum;
}

TEST(ChiSquare, PValuesMatchClosedForms) {
  for (int dof : {2, 10, 116, 400})
    for (double ratio : {0.5, 0.9, 1.0, 1.2, 1.5}) {
      const double x = ratio * dof, exact = even_dof_p_value(x, dof);
      EXPECT_NEAR(chi_square_p_value(x, dof) / exact, 1.0, 1e-9) << dof << " " << x;
    }
  // dof 1: P(X >= x) = erfc(sqrt(x / 2)).
  EXPECT_NEAR(chi_square_p_value(4.0, 1), std::erfc(std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(chi_square_p_value(30.0, 1), std::erfc(std::sqrt(15.0)), 1e-20);
}

}  // namespace
}  // namespace glint::test
