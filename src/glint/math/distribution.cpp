#include "glint/math/distribution.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace glint {

Distribution1D::Distribution1D(std::vector<double> f) : f_(std::move(f)) {
  if (f_.empty()) throw std::invalid_argument("a distribution needs at least one bin");
  const double n = double(f_.size());
  cdf_.assign(f_.size() + 1, 0.0);
  for (size_t i = 0; i < f_.size(); ++i) {
    f_[i] = std::isfinite(f_[i]) ? std::abs(f_[i]) : 0.0;
    cdf_[i + 1] = cdf_[i] + f_[i] / n;
  }
  integral_ = cdf_.back();
  if (!(integral_ > 0)) {
    std::fill(f_.begin(), f_.end(), 1.0);
    for (size_t i = 1; i < cdf_.size(); ++i) cdf_[i] = double(i) / n;
    integral_ = 0;  // the function's own integral; the density used is uniform
    return;
  }
  for (double& c : cdf_) c /= integral_;
  cdf_.back() = 1.0;
}

double Distribution1D::sample(double u, double* pdf, int* bin) const {
  // The last bin whose CDF start is <= u, skipping bins of zero probability.
  const int n = size();
  int i = int(std::upper_bound(cdf_.begin(), cdf_.end(), u) - cdf_.begin()) - 1;
  i = std::clamp(i, 0, n - 1);
  while (i > 0 && cdf_[i + 1] - cdf_[i] <= 0) --i;
  const double width = cdf_[i + 1] - cdf_[i];
  const double offset = width > 0 ? std::clamp((u - cdf_[i]) / width, 0.0, 1.0) : 0.5;
  if (pdf) *pdf = width * n;
  if (bin) *bin = i;
  return std::min((i + offset) / n, 0x1.fffffffffffffp-1);
}

double Distribution1D::pdf(double x) const {
  if (!(x >= 0 && x <= 1)) return 0.0;
  const int n = size();
  const int i = std::min(int(x * n), n - 1);
  return probability(i) * n;
}

Distribution2D::Distribution2D(const std::vector<double>& f, int nu, int nv) : nu_(nu), nv_(nv) {
  if (nu < 1 || nv < 1 || f.size() != size_t(nu) * size_t(nv))
    throw std::invalid_argument("a 2D distribution needs nu * nv values");
  conditional_.reserve(nv);
  std::vector<double> rows(nv);
  for (int v = 0; v < nv; ++v) {
    conditional_.emplace_back(std::vector<double>(f.begin() + size_t(v) * nu, f.begin() + size_t(v + 1) * nu));
    rows[v] = conditional_.back().integral();
  }
  marginal_ = Distribution1D(std::move(rows));
}

Vec2 Distribution2D::sample(const Vec2& u, double* pdf) const {
  double pdf_v, pdf_u;
  int row;
  const double v = marginal_.sample(u[1], &pdf_v, &row);
  const double x = conditional_[row].sample(u[0], &pdf_u);
  if (pdf) *pdf = pdf_v * pdf_u;
  return Vec2(x, v);
}

double Distribution2D::pdf(const Vec2& p) const {
  if (!(p.x >= 0 && p.x <= 1 && p.y >= 0 && p.y <= 1)) return 0.0;
  const int row = std::min(int(p.y * nv_), nv_ - 1);
  return marginal_.pdf(p.y) * conditional_[row].pdf(p.x);
}

}  // namespace glint
