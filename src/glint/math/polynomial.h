// Real roots of a polynomial inside an interval, robustly: the roots of p' split the interval into
// pieces where p is monotonic, and each sign change is then found by safeguarded Newton steps
// (bisection whenever Newton leaves the bracket). Recursion on the derivative down to degree 1
// needs no closed form, so a quartic (a torus) is solved as robustly as a line.
#pragma once

#include <vector>

namespace glint {

// c[i] is the coefficient of t^i. Roots in [lo, hi], ascending.
std::vector<double> polynomial_roots(const std::vector<double>& c, double lo, double hi);

double polynomial_eval(const std::vector<double>& c, double t);

}  // namespace glint
