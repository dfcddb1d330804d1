// A scalar expression over named variables, compiled once and evaluated per point: what a
// `function` texture and an isosurface compute (docs/expressions.md gives the language). The
// text is C-like: numbers, variables, + - * /, comparisons, && || !, c ? a : b, the math
// functions of <cmath> by name, noise(x, y, z) (glint's solid noise in [0, 1]), and
// input(i, c, x, y, z), channel c of input texture i at a point. It compiles to a postfix
// program, so evaluating allocates nothing for ordinary depths.
#pragma once

#include "glint/math/math.h"

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

// A text that does not compile: what is wrong and where (0-based offset into the text).
class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(const std::string& message, size_t offset) : std::runtime_error(message), offset_(offset) {}
  size_t offset() const { return offset_; }

 private:
  size_t offset_;
};

// What input(i, c, x, y, z) reads: channel c (0 red, 1 green, 2 blue) of input i at point p.
class ExpressionInputs {
 public:
  virtual ~ExpressionInputs() = default;
  virtual double input(int index, int channel, const Vec3& p) const = 0;
};

class Expression {
 public:
  // Compiles text over the variables, in the order evaluate() takes their values; `inputs` is how
  // many input textures input() may name. Throws ExpressionError.
  Expression(std::string_view text, std::vector<std::string> variables, int inputs = 0);

  double evaluate(const double* values, const ExpressionInputs* inputs = nullptr) const;

  enum class Op : uint8_t;
  struct Step {
    Op op;
    int a = 0, b = 0;  // a variable's index; a call's argument count; input()'s index and channel
    double value = 0;  // a constant
    double (*unary)(double) = nullptr;
    double (*binary)(double, double) = nullptr;
  };

 private:
  std::vector<Step> program_;
  size_t depth_ = 0;  // the deepest the evaluation stack grows
};

}  // namespace glint
