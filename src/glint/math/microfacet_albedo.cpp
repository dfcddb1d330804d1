#include "glint/math/microfacet_albedo.h"

#include "glint/math/microfacet.h"

#include <mutex>
#include <utility>

namespace glint {
namespace {

constexpr int kTableSamples = 24;  // 576 visible normals an entry: within 2e-3 of a 64^2 table

double node(int k, int steps) { return double(k) / (steps - 1); }

// Where x falls between the nodes of a uniform grid over [0, 1]: the lower node and the weight of
// the upper one.
std::pair<int, double> locate(double x, int steps) {
  const double f = std::clamp(x, 0.0, 1.0) * (steps - 1);
  const int k = std::min(int(f), steps - 2);
  return {k, f - k};
}

}  // namespace

const GgxAlbedoTable& GgxAlbedoTable::get() {
  static const GgxAlbedoTable table(kTableSamples);
  return table;
}

GgxAlbedoTable::GgxAlbedoTable(int samples) : samples_(samples) {}

// One roughness row and its averages, on first use: a scene reads a few rows, not all 32.
void GgxAlbedoTable::fill_row(int r) const {
  std::call_once(row_once_[r], [this, r] {
    const int samples = samples_;
    const GgxDistribution ggx(sqr(node(r, kRoughnessSteps)));
    for (int k = 0; k < kMuSteps; ++k) {
      // The grazing node is taken just above the horizon, where the lobe is still defined.
      const double mu = std::max(node(k, kMuSteps), 1e-3);
      const Vec3 wo(std::sqrt(1 - mu * mu), 0, mu);
      const double g1 = ggx.g1(wo);
      double a = 0, b = 0;
      // Visible normals on a samples x samples grid, the estimator of the albedo being G2 / G1.
      // GGX's long tail lies at u.x near 1, so the grid's rows are packed there: u.x = 1 - (1 - t)^3
      // at midpoints t, each row weighted by du/dt = 3 (1 - t)^2 (the weights normalised to sum to
      // one, so that a lobe that loses nothing gets exactly 1).
      double weights = 0;
      for (int i = 0; i < samples; ++i) weights += 3 * sqr(1 - (i + 0.5) / samples) * samples;
      for (int i = 0; i < samples; ++i) {
        const double t = (i + 0.5) / samples, row_weight = 3 * sqr(1 - t);
        for (int j = 0; j < samples; ++j) {
          const Vec3 m = ggx.sample_visible(wo, Vec2(1 - std::pow(1 - t, 3), (j + 0.5) / samples));
          const double cos_om = glm::dot(wo, m);
          const Vec3 wi = 2 * cos_om * m - wo;
          if (wi.z <= 0 || cos_om <= 0) continue;
          const double weight = row_weight * ggx.g2(wo, wi) / g1;
          const double s = std::pow(1 - cos_om, 5);
          a += weight * (1 - s);
          b += weight * s;
        }
      }
      entries_[r][k] = {a / weights, b / weights};
    }
    // 2 * integral of the piecewise-linear albedo times mu, exactly, segment by segment.
    Entry sum{0, 0};
    for (int k = 0; k + 1 < kMuSteps; ++k) {
      const double x0 = node(k, kMuSteps), x1 = node(k + 1, kMuSteps), h = x1 - x0;
      const Entry& e0 = entries_[r][k];
      const Entry& e1 = entries_[r][k + 1];
      sum.a += h * (e0.a * (2 * x0 + x1) + e1.a * (x0 + 2 * x1)) / 6;
      sum.b += h * (e0.b * (2 * x0 + x1) + e1.b * (x0 + 2 * x1)) / 6;
    }
    averages_[r] = {2 * sum.a, 2 * sum.b};
  });
}

SchlickAlbedo GgxAlbedoTable::at(double mu, double roughness) const {
  const std::pair<int, double> rl = locate(roughness, kRoughnessSteps), kl = locate(mu, kMuSteps);
  const int r = rl.first, k = kl.first;
  const double fr = rl.second, fk = kl.second;
  fill_row(r);
  fill_row(r + 1);
  const auto lerp2 = [&](double Entry::*part) {
    const double lo = entries_[r][k].*part * (1 - fk) + entries_[r][k + 1].*part * fk;
    const double hi = entries_[r + 1][k].*part * (1 - fk) + entries_[r + 1][k + 1].*part * fk;
    return lo * (1 - fr) + hi * fr;
  };
  return {lerp2(&Entry::a), lerp2(&Entry::b)};
}

SchlickAlbedo GgxAlbedoTable::average(double roughness) const {
  const auto [r, fr] = locate(roughness, kRoughnessSteps);
  fill_row(r);
  fill_row(r + 1);
  return {averages_[r].a * (1 - fr) + averages_[r + 1].a * fr, averages_[r].b * (1 - fr) + averages_[r + 1].b * fr};
}

}  // namespace glint
