#include "glint/math/expression.h"

#include "glint/math/noise.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>

namespace glint {

enum class Expression::Op : uint8_t {
  Constant, Variable, Negate, Not, Add, Subtract, Multiply, Divide, Less, LessEqual, Greater, GreaterEqual,
  Equal, NotEqual, And, Or, Choose, Unary, Binary, Min, Max, Select3, Select4, Input, Noise,
};

namespace {

using Op = Expression::Op;
using Step = Expression::Step;

constexpr int kMaxNesting = 256;  // deeper text is refused, not a stack overflow

double truncate(double a) { return std::trunc(a); }
double degrees(double a) { return a * 180 / kPi; }
double radians(double a) { return a * kPi / 180; }

const std::map<std::string, double (*)(double), std::less<>>& unary_functions() {
  static const std::map<std::string, double (*)(double), std::less<>> f = {
      {"abs", [](double a) { return std::abs(a); }},
      {"acos", [](double a) { return std::acos(a); }},
      {"acosh", [](double a) { return std::acosh(a); }},
      {"asin", [](double a) { return std::asin(a); }},
      {"asinh", [](double a) { return std::asinh(a); }},
      {"atan", [](double a) { return std::atan(a); }},
      {"atanh", [](double a) { return std::atanh(a); }},
      {"ceil", [](double a) { return std::ceil(a); }},
      {"cos", [](double a) { return std::cos(a); }},
      {"cosh", [](double a) { return std::cosh(a); }},
      {"degrees", degrees},
      {"exp", [](double a) { return std::exp(a); }},
      {"floor", [](double a) { return std::floor(a); }},
      {"log", [](double a) { return std::log(a); }},
      {"log10", [](double a) { return std::log10(a); }},
      {"radians", radians},
      {"sin", [](double a) { return std::sin(a); }},
      {"sinh", [](double a) { return std::sinh(a); }},
      {"sqrt", [](double a) { return std::sqrt(a); }},
      {"tan", [](double a) { return std::tan(a); }},
      {"tanh", [](double a) { return std::tanh(a); }},
      {"trunc", truncate},
  };
  return f;
}

const std::map<std::string, double (*)(double, double), std::less<>>& binary_functions() {
  static const std::map<std::string, double (*)(double, double), std::less<>> f = {
      {"atan2", [](double a, double b) { return std::atan2(a, b); }},
      {"fmod", [](double a, double b) { return std::fmod(a, b); }},
      {"pow", [](double a, double b) { return std::pow(a, b); }},
  };
  return f;
}

class Compiler {
 public:
  Compiler(std::string_view text, const std::vector<std::string>& variables, int inputs)
      : text_(text), variables_(variables), inputs_(inputs) {
    if (text_.find('\0') != std::string::npos) throw ExpressionError("the expression holds a NUL byte", text_.find('\0'));
  }

  std::vector<Step> compile() {
    expression(0);
    skip_space();
    if (at_ < text_.size()) fail("unexpected \"" + std::string(1, text_[at_]) + "\"");
    return std::move(program_);
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw ExpressionError(message, at_); }

  void skip_space() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
  }
  bool accept(std::string_view symbol) {
    skip_space();
    if (std::string_view(text_).substr(at_, symbol.size()) != symbol) return false;
    // "<" must not take the first half of "<=", nor "=" of "==".
    if (symbol.size() == 1 && (symbol == "<" || symbol == ">" || symbol == "!" || symbol == "=") &&
        at_ + 1 < text_.size() && text_[at_ + 1] == '=')
      return false;
    at_ += symbol.size();
    return true;
  }
  void expect(std::string_view symbol) {
    if (!accept(symbol)) fail("expected \"" + std::string(symbol) + "\"");
  }
  void emit(Op op, int a = 0, int b = 0) { program_.push_back(Step{op, a, b}); }

  void expression(int depth) {
    if (depth > kMaxNesting) fail("the expression nests deeper than " + std::to_string(kMaxNesting) + " levels");
    logical_or(depth);
    if (accept("?")) {
      expression(depth + 1);
      expect(":");
      expression(depth + 1);
      emit(Op::Choose);
    }
  }
  void logical_or(int depth) {
    logical_and(depth);
    while (accept("||")) {
      logical_and(depth);
      emit(Op::Or);
    }
  }
  void logical_and(int depth) {
    relation(depth);
    while (accept("&&")) {
      relation(depth);
      emit(Op::And);
    }
  }
  void relation(int depth) {
    sum(depth);
    static const std::pair<const char*, Op> ops[] = {{"<=", Op::LessEqual}, {">=", Op::GreaterEqual},
                                                     {"==", Op::Equal},     {"!=", Op::NotEqual},
                                                     {"<", Op::Less},       {">", Op::Greater}};
    for (const auto& [symbol, op] : ops)
      if (accept(symbol)) {
        sum(depth);
        emit(op);
        return;
      }
  }
  void sum(int depth) {
    product(depth);
    for (;;) {
      if (accept("+")) {
        product(depth);
        emit(Op::Add);
      } else if (accept("-")) {
        product(depth);
        emit(Op::Subtract);
      } else {
        return;
      }
    }
  }
  void product(int depth) {
    unary(depth);
    for (;;) {
      if (accept("*")) {
        unary(depth);
        emit(Op::Multiply);
      } else if (accept("/")) {
        unary(depth);
        emit(Op::Divide);
      } else {
        return;
      }
    }
  }
  void unary(int depth) {
    if (depth > kMaxNesting) fail("the expression nests deeper than " + std::to_string(kMaxNesting) + " levels");
    if (accept("-")) {
      unary(depth + 1);
      emit(Op::Negate);
    } else if (accept("+")) {
      unary(depth + 1);
    } else if (accept("!")) {
      unary(depth + 1);
      emit(Op::Not);
    } else {
      primary(depth);
    }
  }

  // Comma-separated arguments up to ')'; returns how many.
  int arguments(int depth) {
    int n = 0;
    if (accept(")")) return 0;
    do {
      expression(depth + 1);
      ++n;
    } while (accept(","));
    expect(")");
    return n;
  }

  void primary(int depth) {
    skip_space();
    if (at_ >= text_.size()) fail("the expression ends where a value was expected");
    const char c = text_[at_];
    if (accept("(")) {
      expression(depth + 1);
      expect(")");
      return;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (!std::isalpha(static_cast<unsigned char>(c)) && c != '_') fail("unexpected \"" + std::string(1, c) + "\"");
    const size_t start = at_;
    while (at_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[at_])) || text_[at_] == '_')) ++at_;
    const std::string name(text_.substr(start, at_ - start));
    if (!accept("(")) {
      const auto v = std::find(variables_.begin(), variables_.end(), name);
      if (v != variables_.end()) return emit(Op::Variable, int(v - variables_.begin()));
      if (name == "pi") return constant(kPi);
      at_ = start;
      fail("unknown name \"" + name + "\"");
    }
    const size_t call = start;
    if (name == "input") return input(depth, call);
    const int n = arguments(depth);
    auto arity = [&](int lo, int hi) {
      if (n < lo || n > hi) {
        at_ = call;
        fail(name + "() takes " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi)) +
             " arguments, not " + std::to_string(n));
      }
    };
    if (const auto f = unary_functions().find(name); f != unary_functions().end()) {
      arity(1, 1);
      program_.push_back(Step{Op::Unary, 0, 0, 0, f->second});
    } else if (const auto g = binary_functions().find(name); g != binary_functions().end()) {
      arity(2, 2);
      program_.push_back(Step{Op::Binary, 0, 0, 0, nullptr, g->second});
    } else if (name == "min" || name == "max") {
      arity(1, 1 << 20);
      emit(name == "min" ? Op::Min : Op::Max, n);
    } else if (name == "select") {
      arity(3, 4);
      emit(n == 3 ? Op::Select3 : Op::Select4);
    } else if (name == "noise") {
      arity(3, 3);
      emit(Op::Noise);
    } else {
      at_ = call;
      fail("unknown function \"" + name + "\"");
    }
  }

  // input(i, c, x, y, z): i and c are whole constants, the point any expressions.
  void input(int depth, size_t call) {
    auto whole = [&](const char* what, int limit) {
      skip_space();
      const size_t start = at_;
      char* end = nullptr;
      const long v = std::strtol(text_.data() + at_, &end, 10);
      at_ = size_t(end - text_.data());
      if (at_ == start || v < 0 || v >= limit) {
        at_ = start;
        fail(std::string("input()'s ") + what + " must be a whole number from 0 to " + std::to_string(limit - 1));
      }
      expect(",");
      return int(v);
    };
    if (inputs_ == 0) {
      at_ = call;
      fail("input() names an input texture, and there are none");
    }
    const int index = whole("input", inputs_), channel = whole("channel", 3);
    int n = 0;
    do {
      expression(depth + 1);
      ++n;
    } while (n < 3 && accept(","));
    expect(")");
    if (n != 3) {
      at_ = call;
      fail("input() takes an input, a channel and a point x, y, z");
    }
    emit(Op::Input, index, channel);
  }

  void number() {
    const char* begin = text_.data() + at_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) fail("expected a number");
    at_ += size_t(end - begin);
    constant(v);
  }
  void constant(double v) { program_.push_back(Step{Op::Constant, 0, 0, v}); }

  std::string text_;  // owned: strtod and strtol need the terminating NUL
  const std::vector<std::string>& variables_;
  int inputs_;
  size_t at_ = 0;
  std::vector<Step> program_;
};

// How many values a step takes off the stack (it then pushes one).
int pops(const Step& s) {
  switch (s.op) {
    case Op::Constant:
    case Op::Variable: return 0;
    case Op::Negate:
    case Op::Not:
    case Op::Unary: return 1;
    case Op::Choose:
    case Op::Select3:
    case Op::Input:
    case Op::Noise: return 3;
    case Op::Select4: return 4;
    case Op::Min:
    case Op::Max: return s.a;
    default: return 2;
  }
}

}  // namespace

Expression::Expression(std::string_view text, std::vector<std::string> variables, int inputs) {
  program_ = Compiler(text, variables, inputs).compile();
  size_t depth = 0;
  for (const Step& s : program_) {
    depth = depth - size_t(pops(s)) + 1;
    depth_ = std::max(depth_, depth);
  }
}

double Expression::evaluate(const double* values, const ExpressionInputs* inputs) const {
  constexpr size_t kLocal = 64;
  double local[kLocal];
  local[0] = 0;  // a program always leaves one value; this only quiets the compiler
  std::vector<double> heap;
  double* stack = local;
  if (depth_ > kLocal) {
    heap.resize(depth_);
    stack = heap.data();
  }
  size_t n = 0;  // values on the stack
  for (const Step& s : program_) {
    double* top = stack + n;
    switch (s.op) {
      case Op::Constant: stack[n++] = s.value; continue;
      case Op::Variable: stack[n++] = values[s.a]; continue;
      case Op::Negate: top[-1] = -top[-1]; continue;
      case Op::Not: top[-1] = top[-1] == 0 ? 1.0 : 0.0; continue;
      case Op::Unary: top[-1] = s.unary(top[-1]); continue;
      case Op::Min:
      case Op::Max: {
        double* args = top - s.a;
        double m = args[0];
        for (int i = 1; i < s.a; ++i) m = s.op == Op::Min ? std::min(m, args[i]) : std::max(m, args[i]);
        n -= size_t(s.a) - 1;
        stack[n - 1] = m;
        continue;
      }
      case Op::Choose:  // c ? a : b
        top[-3] = top[-3] != 0 ? top[-2] : top[-1];
        n -= 2;
        continue;
      case Op::Select3:  // a < 0 ? b : c
        top[-3] = top[-3] < 0 ? top[-2] : top[-1];
        n -= 2;
        continue;
      case Op::Select4:  // a < 0 ? b : a == 0 ? c : d
        top[-4] = top[-4] < 0 ? top[-3] : top[-4] == 0 ? top[-2] : top[-1];
        n -= 3;
        continue;
      case Op::Input:
        top[-3] = inputs ? inputs->input(s.a, s.b, Vec3(top[-3], top[-2], top[-1])) : 0.0;
        n -= 2;
        continue;
      case Op::Noise:
        top[-3] = pov_noise(Vec3(top[-3], top[-2], top[-1]));
        n -= 2;
        continue;
      default: break;
    }
    const double a = top[-2], b = top[-1];
    double r = 0;
    switch (s.op) {
      case Op::Add: r = a + b; break;
      case Op::Subtract: r = a - b; break;
      case Op::Multiply: r = a * b; break;
      case Op::Divide: r = a / b; break;
      case Op::Less: r = a < b; break;
      case Op::LessEqual: r = a <= b; break;
      case Op::Greater: r = a > b; break;
      case Op::GreaterEqual: r = a >= b; break;
      case Op::Equal: r = a == b; break;
      case Op::NotEqual: r = a != b; break;
      case Op::And: r = a != 0 && b != 0; break;
      case Op::Or: r = a != 0 || b != 0; break;
      case Op::Binary: r = s.binary(a, b); break;
      default: break;
    }
    top[-2] = r;
    --n;
  }
  return stack[0];
}

}  // namespace glint
