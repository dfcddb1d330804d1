// glint's expression language against the values C++ computes for the same formulas, its
// precedence, and the errors a bad text gets.
#include "glint/math/expression.h"
#include "glint/math/noise.h"

#include <gtest/gtest.h>

#include <cmath>

namespace glint {
namespace {

double eval(const std::string& text, double x = 0.3, double y = -1.7, double z = 2.5) {
  const double v[3] = {x, y, z};
  return Expression(text, {"x", "y", "z"}).evaluate(v);
}

TEST(Expression, ArithmeticFollowsCPrecedence) {
  EXPECT_DOUBLE_EQ(eval("1 + 2 * 3 - 4 / 8"), 1 + 2 * 3 - 4.0 / 8);
  EXPECT_DOUBLE_EQ(eval("-x * -y"), -0.3 * 1.7);
  EXPECT_DOUBLE_EQ(eval("(x + y) * z"), (0.3 - 1.7) * 2.5);
  EXPECT_DOUBLE_EQ(eval("10 - 4 - 3"), 3);  // left to right
  EXPECT_DOUBLE_EQ(eval("1.5e1 + .5"), 15.5);
  EXPECT_DOUBLE_EQ(eval("x < y || z >= 2.5 && !(x == 0.3)"), 0);
  EXPECT_DOUBLE_EQ(eval("x != y"), 1);
  EXPECT_DOUBLE_EQ(eval("x > 0 ? y : z"), -1.7);
  EXPECT_DOUBLE_EQ(eval("x > 1 ? y : x > 0 ? 7 : 8"), 7);
}

TEST(Expression, FunctionsAreCmaths) {
  EXPECT_DOUBLE_EQ(eval("pow(abs(y), 2.2) + sqrt(z)"), std::pow(1.7, 2.2) + std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(eval("atan2(y, x) + fmod(z, 1)"), std::atan2(-1.7, 0.3) + 0.5);
  EXPECT_DOUBLE_EQ(eval("log(z) + log10(z) + exp(x)"), std::log(2.5) + std::log10(2.5) + std::exp(0.3));
  EXPECT_DOUBLE_EQ(eval("floor(y) + ceil(y) + trunc(y)"), -2 - 1 - 1);
  EXPECT_DOUBLE_EQ(eval("min(x, y, z) + max(x, y, z)"), -1.7 + 2.5);
  EXPECT_DOUBLE_EQ(eval("degrees(pi) + radians(180)"), 180 + M_PI);
  EXPECT_DOUBLE_EQ(eval("select(y, 1, 2) + select(x, 1, 2) + select(0, 1, 2, 3)"), 1 + 2 + 2);
  EXPECT_DOUBLE_EQ(eval("sin(x) * cos(y) + tanh(z)"), std::sin(0.3) * std::cos(-1.7) + std::tanh(2.5));
  EXPECT_DOUBLE_EQ(eval("noise(x, y, z * 2)"), pov_noise(Vec3(0.3, -1.7, 5)));
}

TEST(Expression, InputsAreReadAtTheirPoint) {
  struct Inputs : ExpressionInputs {
    double input(int index, int channel, const Vec3& p) const override { return 100 * index + 10 * channel + p.x + p.y * p.z; }
  } inputs;
  const Expression e("input(1, 2, x * 2, y, 1) - input(0, 0, 0, 0, 0)", {"x", "y", "z"}, 2);
  const double v[3] = {0.25, 3, 9};
  EXPECT_DOUBLE_EQ(e.evaluate(v, &inputs), 120 + 0.5 + 3);
}

TEST(Expression, DeepExpressionsUseTheHeapStack) {
  std::string text = "0";
  for (int i = 1; i <= 100; ++i) text = std::to_string(i) + " + (" + text + ")";
  std::string right = "1";
  for (int i = 0; i < 100; ++i) right = "(" + right + " + 1)";
  EXPECT_DOUBLE_EQ(eval(text), 5050);
  std::string list = "min(9";
  for (int i = 0; i < 99; ++i) list += ", " + std::to_string(i % 7 + 2);
  EXPECT_DOUBLE_EQ(eval(list + ")"), 2);  // a long argument list
  EXPECT_DOUBLE_EQ(eval(right), 101);
}

TEST(Expression, BadTextIsRefusedWithWhere) {
  auto error = [](const std::string& text, int inputs = 0) {
    try {
      Expression(text, {"x", "y", "z"}, inputs);
    } catch (const ExpressionError& e) {
      return std::string(e.what()) + " @" + std::to_string(e.offset());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error("x +"), "the expression ends where a value was expected @3");
  EXPECT_EQ(error("w * 2"), "unknown name \"w\" @0");
  EXPECT_EQ(error("x * foo(1)"), "unknown function \"foo\" @4");
  EXPECT_EQ(error("pow(x)"), "pow() takes 2 arguments, not 1 @0");
  EXPECT_EQ(error("(x"), "expected \")\" @2");
  EXPECT_EQ(error("x $ y"), "unexpected \"$\" @2");
  EXPECT_EQ(error("input(0, 0, x, y, z)"), "input() names an input texture, and there are none @0");
  EXPECT_EQ(error("input(2, 0, x, y, z)", 2), "input()'s input must be a whole number from 0 to 1 @6");
  EXPECT_EQ(error("input(0, 3, x, y, z)", 1), "input()'s channel must be a whole number from 0 to 2 @9");
  EXPECT_EQ(error(std::string(300, '(') + "1" + std::string(300, ')')).substr(0, 40),
            "the expression nests deeper than 256 lev");
  EXPECT_EQ(error(std::string(300, '-') + "1").substr(0, 40), "the expression nests deeper than 256 lev");
}

}  // namespace
}  // namespace glint
