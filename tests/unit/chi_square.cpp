#include "chi_square.h"

#include "glint/math/sampling.h"

#include <algorithm>
#include <cstdio>

namespace glint::test {
namespace {

// Series for the lower function P(a, x), good for x < a + 1 (Abramowitz and Stegun 6.5.29).
double gamma_p_series(double a, double x) {
  double term = 1.0 / a, sum = term;
  for (int n = 1; n < 1000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * 1e-16) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Continued fraction for Q(a, x), good for x >= a + 1, evaluated by the modified Lentz method.
double gamma_q_fraction(double a, double x) {
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1) < 1e-16) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

struct SphereBins {
  Vec3 axis, t, b;
  int nt, np;
  SphereBins(const Vec3& a, int theta_bins, int phi_bins) : axis(glm::normalize(a)), nt(theta_bins), np(phi_bins) {
    orthonormal_basis(axis, t, b);
  }
  // The bin coordinates: s = sqrt(theta / pi) in [0, 1], phi / 2 pi in [0, 1).
  Vec3 direction(double s, double f) const {
    const double theta = kPi * s * s, phi = 2 * kPi * f;
    const double st = std::sin(theta);
    return st * std::cos(phi) * t + st * std::sin(phi) * b + std::cos(theta) * axis;
  }
  int bin(const Vec3& w) const {
    const double c = glm::dot(w, axis);
    const double theta = std::atan2(glm::length(w - c * axis), c);
    double phi = std::atan2(glm::dot(w, b), glm::dot(w, t));
    if (phi < 0) phi += 2 * kPi;
    const int it = std::clamp(int(std::sqrt(theta / kPi) * nt), 0, nt - 1);
    const int ip = std::clamp(int(phi / (2 * kPi) * np), 0, np - 1);
    return it * np + ip;
  }
  // Mass of pdf over [s0, s1] x [f0, f1] by Simpson's rule in both coordinates, with
  // d(omega) = sin(theta) d(theta) d(phi) = sin(pi s^2) 2 pi s ds 2 pi df. Its nodes include the
  // cell's edges, so that a step of the density anywhere in a cell changes the estimate when the
  // cell is split (Gauss nodes miss a step close to an edge).
  double cell(const DirectionPdf& pdf, double s0, double s1, double f0, double f1) const {
    static constexpr double node[3] = {0.0, 0.5, 1.0};
    static constexpr double weight[3] = {1.0 / 6, 4.0 / 6, 1.0 / 6};
    double sum = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double s = s0 + (s1 - s0) * node[i], f = f0 + (f1 - f0) * node[j];
        sum += weight[i] * weight[j] * pdf(direction(s, f)) * std::sin(kPi * s * s) * 4 * kPi * kPi * s;
      }
    return sum * (s1 - s0) * (f1 - f0);
  }
  // Refines the cell into quarters while that changes its mass by more than 1e-5 of it, so that
  // discontinuities of the density (cone edges) are followed down to 1/256 of a bin; Richardson's
  // correction of Simpson's rule where it has converged. Every bin is split at least twice, so
  // that a light seen edge-on (a sliver narrower than a bin) is not missed between the nodes.
  static constexpr int kMaxDepth = 8, kMinDepth = 2;
  double integrate(const DirectionPdf& pdf, double s0, double s1, double f0, double f1, double coarse,
                   int depth) const {
    const double sm = 0.5 * (s0 + s1), fm = 0.5 * (f0 + f1);
    const double q[4] = {cell(pdf, s0, sm, f0, fm), cell(pdf, sm, s1, f0, fm), cell(pdf, s0, sm, fm, f1),
                         cell(pdf, sm, s1, fm, f1)};
    const double fine = q[0] + q[1] + q[2] + q[3];
    const bool converged = depth <= kMaxDepth - kMinDepth && std::abs(fine - coarse) <= 1e-5 * std::abs(fine) + 1e-14;
    if (depth == 0 || converged) return fine + (fine - coarse) / 15;
    return integrate(pdf, s0, sm, f0, fm, q[0], depth - 1) + integrate(pdf, sm, s1, f0, fm, q[1], depth - 1) +
           integrate(pdf, s0, sm, fm, f1, q[2], depth - 1) + integrate(pdf, sm, s1, fm, f1, q[3], depth - 1);
  }
  std::vector<double> masses(const DirectionPdf& pdf) const {
    std::vector<double> m(nt * np);
    for (int it = 0; it < nt; ++it)
      for (int ip = 0; ip < np; ++ip) {
        const double s0 = double(it) / nt, s1 = double(it + 1) / nt, f0 = double(ip) / np, f1 = double(ip + 1) / np;
        m[it * np + ip] = integrate(pdf, s0, s1, f0, f1, cell(pdf, s0, s1, f0, f1), kMaxDepth);
      }
    return m;
  }
};

}  // namespace

double regularized_gamma_q(double a, double x) {
  if (x <= 0) return 1.0;
  return x < a + 1 ? 1.0 - gamma_p_series(a, x) : gamma_q_fraction(a, x);
}

double chi_square_p_value(double statistic, int dof) {
  return dof > 0 ? regularized_gamma_q(0.5 * dof, 0.5 * statistic) : 1.0;
}

ChiSquareResult chi_square_test(const std::vector<double>& observed, const std::vector<double>& expected,
                                double min_expected) {
  ChiSquareResult r;
  double pooled_observed = 0, pooled_expected = 0, worst = -1;
  int bins = 0;
  for (size_t i = 0; i < observed.size(); ++i) {
    if (expected[i] <= 0 && observed[i] > 0) {
      r.p_value = 0;
      r.worst_bin = "bin " + std::to_string(i) + ": " + std::to_string(observed[i]) + " samples where the pdf is 0";
      return r;
    }
    if (expected[i] < min_expected) {
      pooled_observed += observed[i];
      pooled_expected += expected[i];
      continue;
    }
    const double term = sqr(observed[i] - expected[i]) / expected[i];
    if (term > worst) {
      worst = term;
      char text[160];
      std::snprintf(text, sizeof text, "bin %zu: observed %.0f, expected %.1f", i, observed[i], expected[i]);
      r.worst_bin = text;
    }
    r.statistic += term;
    ++bins;
  }
  if (pooled_expected > 0) {
    r.statistic += sqr(pooled_observed - pooled_expected) / pooled_expected;
    ++bins;
  } else if (pooled_observed > 0) {
    r.worst_bin = "samples in bins where the pdf is 0";
    return r;
  }
  r.dof = bins - 1;
  r.p_value = chi_square_p_value(r.statistic, r.dof);
  return r;
}

std::vector<ChiSquareResult> chi_square_directions(const DirectionSampler& sample, const DirectionPdf& pdf,
                                                   const Vec3& axis, int sample_count,
                                                   const std::vector<uint64_t>& seeds, int theta_bins,
                                                   int phi_bins) {
  const SphereBins bins(axis, theta_bins, phi_bins);
  const std::vector<double> masses = bins.masses(pdf);
  double integral = 0;
  for (double m : masses) integral += m;
  std::vector<ChiSquareResult> results;
  for (uint64_t seed : seeds) {
    std::vector<double> observed(masses.size(), 0.0);
    Pcg32 rng(seed, seed * 2 + 1);
    int failed = 0;
    for (int i = 0; i < sample_count; ++i) {
      const double a = rng.next_double();
      const auto w = sample(Vec2(a, rng.next_double()));
      if (!w || !is_finite(*w)) {
        ++failed;
        continue;
      }
      ++observed[bins.bin(glm::normalize(*w))];
    }
    // The shape of the density against the samples returned; its integral is for the caller to
    // compare with the fraction returned (quadrature is good to about 1e-4, too coarse to test a
    // failure rate near 0 against 10^6 samples).
    const double scale = integral > 0 ? (sample_count - failed) / integral : 0.0;
    std::vector<double> expected(masses.size());
    for (size_t i = 0; i < masses.size(); ++i) expected[i] = masses[i] * scale;
    ChiSquareResult r = chi_square_test(observed, expected);
    r.pdf_integral = integral;
    r.failed_samples = failed;
    results.push_back(r);
  }
  return results;
}

ChiSquareResult chi_square_directions(const DirectionSampler& sample, const DirectionPdf& pdf, const Vec3& axis,
                                      int sample_count, uint64_t seed, int theta_bins, int phi_bins) {
  return chi_square_directions(sample, pdf, axis, sample_count, std::vector<uint64_t>{seed}, theta_bins,
                               phi_bins)[0];
}

double integrate_over_sphere(const DirectionPdf& pdf, const Vec3& axis, int theta_bins, int phi_bins) {
  double sum = 0;
  for (double m : SphereBins(axis, theta_bins, phi_bins).masses(pdf)) sum += m;
  return sum;
}

}  // namespace glint::test
