// What the material tests share: a scene holding materials, a hit on the plane z = 0 seen from
// a direction, and the checks every lobe gets (chi-square of its sampling against its density,
// weights equal to eval / pdf, the directional albedo).
#pragma once

#include "chi_square.h"
#include "test_util.h"

#include "glint/math/sampling.h"

#include <cstdio>

namespace glint::test {

inline constexpr double kMinPValue = 1e-3;
inline constexpr int kSamples = 1000000;
inline const std::vector<uint64_t> kSeeds = {11, 12};

inline std::unique_ptr<Scene> material_scene(const std::string& materials) {
  return scene_from_json(R"({"film": {"width": 4, "height": 4},
    "camera": {"type": "pinhole", "position": [0, 0, 10], "look_at": [0, 0, 0]},
    "materials": {)" + materials + R"(}, "shapes": []})");
}

// A hit on a surface with normal +z, seen along wo (front_face from the side of wo).
inline Hit hit_seen_from(const Vec3& wo) {
  Hit h;
  h.t = 1;
  h.ng = h.ns = Vec3(0, 0, 1);
  h.dpdu = Vec3(1, 0, 0);
  h.dpdv = Vec3(0, 1, 0);
  h.wo = wo;
  h.front_face = wo.z > 0;
  return h;
}

inline Vec3 direction_at(double theta_degrees, double phi_degrees = 0) {
  const double t = radians(theta_degrees), p = radians(phi_degrees);
  return Vec3(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
}

// Chi-square of m.sample against m.pdf at this hit, binned about axis, for each seed; and every
// sample's weight is eval / pdf.
inline void expect_lobe_matches_pdf(const Material& m, const Hit& hit, const Vec3& axis, const std::string& what) {
  int checked = 0;
  const auto sample = [&](const Vec2& u) -> std::optional<Vec3> {
    const auto s = m.sample(hit, hit.wo, u);
    if (!s) return std::nullopt;
    if (checked++ < 2000) {
      EXPECT_NEAR(m.pdf(hit, hit.wo, s->wi) / s->pdf, 1.0, 1e-6) << what;
      const Color expected = m.eval(hit, hit.wo, s->wi) / s->pdf;
      EXPECT_NEAR(s->weight.x, expected.x, 1e-6 * (1 + expected.x)) << what;
      EXPECT_TRUE(is_finite(s->weight)) << what;
    }
    return s->wi;
  };
  const auto pdf = [&](const Vec3& w) { return m.pdf(hit, hit.wo, glm::normalize(w)); };
  const auto results = chi_square_directions(sample, pdf, axis, kSamples, kSeeds);
  for (size_t k = 0; k < results.size(); ++k) {
    const ChiSquareResult& r = results[k];
    const double returned = 1.0 - double(r.failed_samples) / kSamples;
    std::printf("  chi-square %-46s seed %d: p = %.4f (X2 %.1f, dof %d, pdf integral %.5f, returned %.5f)\n",
                what.c_str(), int(kSeeds[k]), r.p_value, r.statistic, r.dof, r.pdf_integral, returned);
    EXPECT_GT(r.p_value, kMinPValue) << what << ", " << r.worst_bin;
    // The density integrates to the fraction of samples the routine returns.
    EXPECT_NEAR(r.pdf_integral, returned, 3e-3) << what;
  }
}

// Directional albedo: the mean sample weight, with its standard error.
inline std::pair<double, double> albedo(const Material& m, const Hit& hit, int n) {
  Pcg32 rng(21);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double a = rng.next_double();
    const auto s = m.sample(hit, hit.wo, Vec2(a, rng.next_double()));
    const double w = s ? s->weight.x : 0.0;
    sum += w;
    sum2 += w * w;
  }
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

}  // namespace glint::test
