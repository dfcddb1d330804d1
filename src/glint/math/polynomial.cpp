#include "glint/math/polynomial.h"

#include <cmath>
#include <limits>

namespace glint {

double polynomial_eval(const std::vector<double>& c, double t) {
  double v = 0;
  for (size_t i = c.size(); i-- > 0;) v = v * t + c[i];
  return v;
}

namespace {

std::vector<double> derivative(const std::vector<double>& c) {
  std::vector<double> d;
  for (size_t i = 1; i < c.size(); ++i) d.push_back(double(i) * c[i]);
  return d;
}

// The root of a monotonic piece with f(a), f(b) of opposite signs.
double bracketed_root(const std::vector<double>& c, const std::vector<double>& dc, double a, double b, double fa) {
  double t = 0.5 * (a + b);
  for (int i = 0; i < 100; ++i) {
    const double f = polynomial_eval(c, t);
    if (f == 0) return t;
    if ((f < 0) == (fa < 0)) a = t, fa = f;
    else b = t;
    const double df = polynomial_eval(dc, t);
    double next = df != 0 ? t - f / df : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);  // Newton left the bracket: bisect
    if (next == t || b - a <= 4 * std::numeric_limits<double>::epsilon() * (std::abs(a) + std::abs(b))) return next;
    t = next;
  }
  return t;
}

}  // namespace

std::vector<double> polynomial_roots(const std::vector<double>& coefficients, double lo, double hi) {
  std::vector<double> c = coefficients;
  while (!c.empty() && c.back() == 0) c.pop_back();  // the true degree
  std::vector<double> roots;
  if (c.size() < 2 || !(lo <= hi)) return roots;
  if (c.size() == 2) {
    const double t = -c[0] / c[1];
    if (t >= lo && t <= hi) roots.push_back(t);
    return roots;
  }
  const std::vector<double> dc = derivative(c);
  std::vector<double> cuts{lo};
  for (double t : polynomial_roots(dc, lo, hi))
    if (t > cuts.back()) cuts.push_back(t);
  if (hi > cuts.back()) cuts.push_back(hi);
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    const double fa = polynomial_eval(c, a), fb = polynomial_eval(c, b);
    if (fa == 0) {
      if (roots.empty() || roots.back() != a) roots.push_back(a);
    } else if ((fa < 0) != (fb < 0) && fb != 0) {
      roots.push_back(bracketed_root(c, dc, a, b, fa));
    }
    if (fb == 0 && i + 2 == cuts.size()) roots.push_back(b);
  }
  return roots;
}

}  // namespace glint
