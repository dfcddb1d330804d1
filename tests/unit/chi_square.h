// Pearson's chi-square goodness-of-fit test of a sampling routine against the density it claims
// (as pbrt-v4's bsdfs_test.cpp and Mitsuba's chi2.py do): histogram the samples, integrate the
// density over the same bins, pool the bins whose expected count is small, and turn the statistic
// into a p-value with the regularised incomplete gamma function.
#pragma once

#include "glint/math/math.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace glint::test {

// Q(a, x) = Gamma(a, x) / Gamma(a), the upper regularised incomplete gamma function.
double regularized_gamma_q(double a, double x);
// P(X >= statistic) for X chi-square distributed with dof degrees of freedom.
double chi_square_p_value(double statistic, int dof);

struct ChiSquareResult {
  double p_value = 0;
  double statistic = 0;
  int dof = 0;
  double pdf_integral = 0;   // the density integrated over every bin (1 unless samples can fail)
  int failed_samples = 0;    // samples the routine did not return
  std::string worst_bin;     // where observed and expected differ most, for failure messages
};

// Observed counts against expected counts; bins expecting fewer than min_expected are pooled
// into one. A sample in a bin where nothing is expected fails the test outright (p = 0).
ChiSquareResult chi_square_test(const std::vector<double>& observed, const std::vector<double>& expected,
                                double min_expected = 5.0);

// A routine that maps a uniform point of [0,1)^2 to a unit direction, or fails.
using DirectionSampler = std::function<std::optional<Vec3>(const Vec2&)>;
using DirectionPdf = std::function<double(const Vec3&)>;  // density per unit solid angle

// Tests sample against pdf over the sphere of directions, binned about `axis`: theta bins are
// equal steps of sqrt(theta / pi), finer near the axis (put a narrow lobe there), phi bins equal.
// The expected counts are the density's shape, scaled to the samples returned; pdf_integral
// (which the caller checks against the fraction returned) catches a density of the wrong scale.
// The density is integrated over each bin adaptively, so that discontinuities (cone edges) do
// not bias the expectation.
ChiSquareResult chi_square_directions(const DirectionSampler& sample, const DirectionPdf& pdf, const Vec3& axis,
                                      int sample_count, uint64_t seed, int theta_bins = 40, int phi_bins = 60);
// The same for several seeds, one result each (the density is integrated once).
std::vector<ChiSquareResult> chi_square_directions(const DirectionSampler& sample, const DirectionPdf& pdf,
                                                   const Vec3& axis, int sample_count,
                                                   const std::vector<uint64_t>& seeds, int theta_bins = 40,
                                                   int phi_bins = 60);

// Numeric integral of pdf over the sphere with the same quadrature.
double integrate_over_sphere(const DirectionPdf& pdf, const Vec3& axis, int theta_bins = 40, int phi_bins = 60);

}  // namespace glint::test
