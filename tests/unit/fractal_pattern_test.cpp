// The fractal pattern against orbits worked by hand: escape iterations of the Mandelbrot and
// Julia sets, the colourings of the last point and the smallest modulus, and the magnet formulas'
// convergence to their fixed point 1.
#include "test_util.h"

#include <complex>

namespace glint::test {
namespace {

std::function<double(double, double)> fractal(const std::string& more) {
  const auto t = make_texture(R"({"type": "fractal", "frequency": 0, "color_map": [[0, 0], [1, 1]], )" + more + "}");
  return [t](double x, double y) {
    Hit hit;
    hit.p_object = Vec3(x, y, 0);
    return t->evaluate(hit).x;
  };
}

TEST(FractalPattern, MandelbrotOrbitsStartAtTheirPointAndEscapePastTwo) {
  const auto m = fractal(R"("iterations": 10)");
  // c = 1: z = 1, 2 (|z|^2 = 4 stays), 5 escapes at the second step: 1/10.
  EXPECT_DOUBLE_EQ(m(1, 0), 0.1);
  // c = -2 stays on the real axis at 2 forever; c = 0 stays at 0: both inside (1).
  EXPECT_DOUBLE_EQ(m(-2, 0), 1.0);
  EXPECT_DOUBLE_EQ(m(0, 0), 1.0);
  // Far away the first step escapes: 0.
  EXPECT_DOUBLE_EQ(m(3, 3), 0.0);
  // Exponent 3 from c = 1: 1, 2 (stays), 9 escapes at the second step as well; c = 0.9: 0.9,
  // 1.629, 5.22 escapes at the second.
  const auto cubic = fractal(R"("iterations": 10, "exponent": 3)");
  EXPECT_DOUBLE_EQ(cubic(1, 0), 0.1);
  EXPECT_DOUBLE_EQ(cubic(0.9, 0), 0.1);
}

TEST(FractalPattern, ColouringsReadTheOrbit) {
  // Exterior 2: the last point's real part times the factor: c = 1 ends at 5, 0.1 * 5.
  EXPECT_NEAR(fractal(R"("iterations": 10, "exterior": 2, "exterior_factor": 0.1)")(1, 0), 0.5, 1e-12);
  // Exterior 7: the escape iteration (1) modulo 3 over 3.
  EXPECT_NEAR(fractal(R"("iterations": 10, "exterior": 7, "exterior_factor": 3)")(1, 0), 1.0 / 3, 1e-12);
  // Interior 1: the smallest modulus of the orbit, start included: c = -0.5 runs -0.5, -0.25, ...
  const double c = -0.5;
  std::complex<double> z = c;
  double smallest = std::abs(z);
  for (int i = 0; i < 30; ++i) smallest = std::min(smallest, std::abs(z = z * z + c));
  EXPECT_NEAR(fractal(R"("iterations": 30, "interior": 1)")(c, 0), smallest, 1e-12);
  // Interior 6 as POV-Ray renders it: re^2 + factor im^2 of the last point (Julia c = 0 from
  // 0.5i stays on the imaginary axis: 0.5i, -0.25, 0.0625, ...).
  const double last = std::pow(0.5, 1 << 3);  // three steps square it three times
  EXPECT_NEAR(fractal(R"("set": "julia", "c": [0, 0], "iterations": 3, "interior": 6, "interior_factor": 0.5)")(0, 0.5),
              last * last, 1e-15);
}

TEST(FractalPattern, MagnetOrbitsEndAtTheirFixedPoint) {
  // Far from the set the magnet-1 orbit from 0 reaches 1 within a few steps: a small value.
  const auto magnet = fractal(R"("formula": "magnet1", "iterations": 50)");
  const double far = magnet(40, 0);
  EXPECT_LT(far, 0.1);
  // Worked by hand for c = 40: z1 = (39/38)^2, and the orbit is within 0.01 of 1 at the step
  // where |z - 1|^2 < 1e-4 first holds.
  std::complex<double> z = 0, cc = 40;
  int n = 0;
  for (; n < 50; ++n) {
    const auto q = (z * z + cc - 1.0) / (2.0 * z + cc - 2.0);
    z = q * q;
    if (std::norm(z - 1.0) < 1e-4) break;
  }
  EXPECT_DOUBLE_EQ(far, n / 50.0);
  // A magnet takes no exponent.
  EXPECT_THROW(fractal(R"("formula": "magnet2", "exponent": 3)"), SceneError);
  // Julia needs its constant.
  EXPECT_THROW(fractal(R"("set": "julia")"), SceneError);
}

}  // namespace
}  // namespace glint::test
