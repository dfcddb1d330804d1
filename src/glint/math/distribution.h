// Piecewise-constant distributions over [0,1) and [0,1)^2, sampled by inverting their CDFs
// (pbrt-v4's PiecewiseConstant1D and PiecewiseConstant2D, section A.4): importance sampling of
// tabulated functions such as an environment map's brightness.
#pragma once

#include "glint/math/math.h"

#include <vector>

namespace glint {

// A density proportional to |f| over n equal bins of [0,1). A function that is zero everywhere
// (or has no bins' worth of weight) becomes the uniform density, so sampling never fails.
class Distribution1D {
 public:
  Distribution1D() : Distribution1D(std::vector<double>{1.0}) {}
  explicit Distribution1D(std::vector<double> f);

  // x in [0,1) with density pdf(x); bin is the bin it fell in.
  double sample(double u, double* pdf = nullptr, int* bin = nullptr) const;
  double pdf(double x) const;             // 0 outside [0,1]
  double probability(int bin) const { return cdf_[bin + 1] - cdf_[bin]; }
  double integral() const { return integral_; }  // of |f| over [0,1] (mean of the bins)
  int size() const { return int(f_.size()); }

 private:
  std::vector<double> f_;
  std::vector<double> cdf_;  // n + 1 entries from 0 to 1
  double integral_ = 0;
};

// A density over [0,1)^2 proportional to |f| on an nu x nv grid of cells (f[v * nu + u], rows in
// v): v from the marginal density of the rows, then u from that row's conditional density.
class Distribution2D {
 public:
  Distribution2D(const std::vector<double>& f, int nu, int nv);

  Vec2 sample(const Vec2& u, double* pdf = nullptr) const;  // density pdf(p)
  double pdf(const Vec2& p) const;                          // 0 outside the square
  double integral() const { return marginal_.integral(); }
  int nu() const { return nu_; }
  int nv() const { return nv_; }

 private:
  int nu_, nv_;
  std::vector<Distribution1D> conditional_;
  Distribution1D marginal_;
};

}  // namespace glint
