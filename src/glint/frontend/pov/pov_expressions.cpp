// Float, vector, colour and string expressions with POV-Ray's operators, built-in constants and
// functions (docs/povray_import.md, "Expressions").
#include "glint/frontend/pov/pov_parser.h"
#include "glint/frontend/pov/pov_transforms.h"
#include "glint/math/srgb.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

namespace glint::pov {

namespace {

size_t component_of(const std::string& name) {
  if (name == "x" || name == "u" || name == "red") return 0;
  if (name == "y" || name == "v" || name == "green") return 1;
  if (name == "z" || name == "blue") return 2;
  if (name == "t" || name == "filter") return 3;
  if (name == "transmit") return 4;
  return size_t(-1);
}

// %g with POV-Ray's str() width and precision rules.
std::string format_float(double value, int width, int precision) {
  char fmt[32], buf[512];
  const int prec = precision < 0 ? 6 : std::min(precision, 60);
  const int w = std::min(std::abs(width), 200);
  std::snprintf(fmt, sizeof fmt, width < 0 ? "%%0%d.%df" : "%%%d.%df", w, prec);
  std::snprintf(buf, sizeof buf, fmt, value);
  return buf;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Conversions

double Parser::as_float(const Value& v) const {
  if (v.type == Value::Type::Float) return v.f;
  fail(std::string("expected a float, found a ") + type_name(v.type));
}

std::vector<double> Parser::as_vector(const Value& v, size_t n) const {
  if (v.type == Value::Type::Float) return std::vector<double>(n, v.f);
  if (v.type == Value::Type::Vector || v.type == Value::Type::Color) {
    std::vector<double> out(n, 0.0);
    for (size_t i = 0; i < n && i < v.v.size(); ++i) out[i] = v.v[i];
    return out;
  }
  fail(std::string("expected a vector, found a ") + type_name(v.type));
}

Value Parser::expression() { return conditional(); }

// Whether an optional float argument follows (`metallic`, `metallic 0.5`, `hollow off`).
bool Parser::starts_float(const Token& t) const {
  if (t.kind == TokenKind::Number || t.is("(") || t.is("-") || t.is("+") || t.is("!")) return true;
  if (t.kind != TokenKind::Identifier) return false;
  static const std::set<std::string> words = {"on", "off", "true", "false", "yes", "no", "pi", "clock",
                                              "abs", "int", "min", "max", "pow", "sqrt", "select", "mod"};
  if (words.count(t.text)) return true;
  const Value* v = lookup(t.text);
  return v && v->type == Value::Type::Float;
}

double Parser::float_expr() {
  const double f = as_float(expression());
  if (!std::isfinite(f)) fail("this expression is not a finite number");
  return f;
}

Vec3 Parser::vector_expr() {
  const auto c = as_vector(expression(), 3);
  if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2])) fail("this vector is not finite");
  return {c[0], c[1], c[2]};
}

std::vector<double> Parser::vector_n(size_t n) { return as_vector(expression(), n); }

std::string Parser::string_expr() {
  const Value v = expression();
  if (v.type != Value::Type::String) fail(std::string("expected a string, found a ") + type_name(v.type));
  return v.s;
}

Color5 Parser::color_expr() {
  const Value v = color_literal(false);
  const auto c = as_vector(v, 5);
  Color5 out;
  for (size_t i = 0; i < 5; ++i) {
    if (!std::isfinite(c[i])) fail("this colour is not finite");
    out[i] = c[i];
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Operators, lowest precedence first

Value Parser::conditional() {
  Value c = logical_or();
  if (!accept("?")) return c;
  Value a = conditional();
  expect(":");
  Value b = conditional();
  return as_float(c) != 0 ? a : b;
}

Value Parser::logical_or() {
  Value v = logical_and();
  while (accept("|")) {
    const Value r = logical_and();
    v = Value::number((as_float(v) != 0) || (as_float(r) != 0));
  }
  return v;
}

Value Parser::logical_and() {
  Value v = comparison();
  while (accept("&")) {
    const Value r = comparison();
    v = Value::number((as_float(v) != 0) && (as_float(r) != 0));
  }
  return v;
}

Value Parser::comparison() {
  Value v = additive();
  for (;;) {
    const Token& t = peek();
    if (t.kind != TokenKind::Symbol) return v;
    const std::string op = t.text;
    if (op != "<" && op != "<=" && op != "=" && op != "!=" && op != ">=" && !(op == ">" && no_greater_ == 0)) return v;
    // Only numbers and strings compare; after a vector, or before one, '<' opens the next vector
    // (POV-Ray lets the comma between parameters out: box { <0, 0, 0> <1, 1, 1> }).
    if (v.type != Value::Type::Float && v.type != Value::Type::String) return v;
    if (op == "<" && vector_follows()) return v;
    next();
    const Value r = additive();
    if (v.type == Value::Type::String && r.type == Value::Type::String) {
      const int c = v.s.compare(r.s);
      v = Value::number(op == "=" ? c == 0 : op == "!=" ? c != 0 : op == "<" ? c < 0 : op == "<=" ? c <= 0
                        : op == ">" ? c > 0 : c >= 0);
      continue;
    }
    const double a = as_float(v), b = as_float(r);
    v = Value::number(op == "=" ? a == b : op == "!=" ? a != b : op == "<" ? a < b : op == "<=" ? a <= b
                      : op == ">" ? a > b : a >= b);
  }
}

namespace {

// a op b with POV-Ray's promotion of floats and short vectors; fail reports a type error.
Value arithmetic(const Value& a, const Value& b, char op, const std::function<void(const std::string&)>& fail) {
  if (a.type == Value::Type::Float && b.type == Value::Type::Float) {
    switch (op) {
      case '+': return Value::number(a.f + b.f);
      case '-': return Value::number(a.f - b.f);
      case '*': return Value::number(a.f * b.f);
      default:
        if (b.f == 0) fail("division by zero");
        return Value::number(a.f / b.f);
    }
  }
  if (!a.is_numeric() || !b.is_numeric())
    fail(std::string("cannot apply '") + op + "' to a " + type_name(a.type) + " and a " + type_name(b.type));
  const bool color = a.type == Value::Type::Color || b.type == Value::Type::Color;
  const size_t n = color ? 5 : std::max(a.type == Value::Type::Float ? 0 : a.v.size(), b.type == Value::Type::Float ? 0 : b.v.size());
  auto widen = [n](const Value& v) {
    std::vector<double> out(n, v.type == Value::Type::Float ? v.f : 0.0);
    if (v.type != Value::Type::Float)
      for (size_t i = 0; i < n && i < v.v.size(); ++i) out[i] = v.v[i];
    return out;
  };
  auto x = widen(a);
  const auto y = widen(b);
  for (size_t i = 0; i < n; ++i) {
    switch (op) {
      case '+': x[i] += y[i]; break;
      case '-': x[i] -= y[i]; break;
      case '*': x[i] *= y[i]; break;
      default:
        if (y[i] == 0) fail("division by zero (in a vector component)");
        x[i] /= y[i];
    }
  }
  Value r = Value::vector(std::move(x));
  if (color) r.type = Value::Type::Color;
  return r;
}

}  // namespace

Value Parser::additive() {
  Value v = multiplicative();
  for (;;) {
    const Token& t = peek();
    if (!t.is("+") && !t.is("-")) return v;
    const char op = t.text[0];
    next();
    v = arithmetic(v, multiplicative(), op, [this](const std::string& m) { fail(m); });
  }
}

Value Parser::multiplicative() {
  Value v = unary();
  for (;;) {
    const Token& t = peek();
    if (!t.is("*") && !t.is("/")) return v;
    const char op = t.text[0];
    next();
    v = arithmetic(v, unary(), op, [this](const std::string& m) { fail(m); });
  }
}

Value Parser::unary() {
  if (accept("-")) return arithmetic(Value::number(0), unary(), '-', [this](const std::string& m) { fail(m); });
  if (accept("+")) return unary();
  if (accept("!")) return Value::number(as_float(unary()) == 0);
  return postfix(primary());
}

Value Parser::postfix(Value v) {
  while (peek().is(".")) {
    next();
    const Token c = next();
    if (c.kind != TokenKind::Identifier) fail_at(c, "expected a component name after '.'");
    if (c.text == "gray" || c.text == "grey" || c.text == "hf") {
      const auto rgb = as_vector(v, 3);
      v = Value::number(0.297 * rgb[0] + 0.589 * rgb[1] + 0.114 * rgb[2]);
      continue;
    }
    const size_t k = component_of(c.text);
    if (k == size_t(-1)) fail_at(c, "no component \"." + c.text + "\"");
    if (v.type != Value::Type::Vector && v.type != Value::Type::Color)
      fail_at(c, std::string("\".") + c.text + "\" needs a vector or colour, not a " + type_name(v.type));
    if (k >= v.v.size()) fail_at(c, "this vector has no component \"." + c.text + "\"");
    v = Value::number(v.v[k]);
  }
  return v;
}

// ---------------------------------------------------------------------------------------------
// Primaries

// At '<' (not yet read): whether a vector literal starts here, that is a ',' comes before the
// matching '>' (outside parentheses). Reads ahead in the current file only.
bool Parser::vector_follows() const {
  const Frame& f = frames_.back();
  const auto& toks = f.file->tokens;
  int parens = 0;
  bool comma = false;
  for (size_t i = f.pos + 1; i < toks.size() && i < f.pos + 4096; ++i) {
    const Token& t = toks[i];
    if (t.kind == TokenKind::End || t.kind == TokenKind::Directive || t.is(";") || t.is("{") || t.is("}")) return false;
    if (t.is("(")) ++parens;
    if (t.is(")") && --parens < 0) return false;
    if (parens == 0 && t.is(",")) comma = true;
    if (parens == 0 && t.is(">")) return comma;
  }
  return false;
}

std::vector<double> Parser::number_list() {
  expect("<");
  ++no_greater_;
  std::vector<double> c;
  c.push_back(as_float(expression()));
  while (!peek().is(">")) {  // old scenes write <0 20 0>, or <1, 2, 3,>
    if (accept(",") && peek().is(">")) break;
    c.push_back(as_float(expression()));
  }
  --no_greater_;
  expect(">");
  return c;
}

Value Parser::vector_literal() {
  std::vector<double> c = number_list();
  if (c.size() < 2 || c.size() > 5) fail("a vector has 2 to 5 components, not " + std::to_string(c.size()));
  return Value::vector(std::move(c));
}

Value Parser::color_literal(bool bare_float_is_rgb) {
  Color5 c{0, 0, 0, 0, 0};
  bool any = false;
  for (;;) {
    const Token& t = peek();
    if (t.kind != TokenKind::Identifier) break;
    const std::string w = t.text;
    if (w == "color" || w == "colour") {
      if (any) break;  // the next colour (checker color A color B)
      next();
      continue;
    }
    const bool srgb = w.rfind("srgb", 0) == 0;
    const std::string form = srgb ? w.substr(1) : w;
    if (form == "rgb" || form == "rgbf" || form == "rgbt" || form == "rgbft") {
      if (any) break;
      next();
      const size_t n = form == "rgb" ? 3 : form == "rgbft" ? 5 : 4;
      const auto v = as_vector(additive(), n);
      c = {v[0], v[1], v[2], 0, 0};
      if (form == "rgbf") c[3] = v[3];
      if (form == "rgbt") c[4] = v[3];
      if (form == "rgbft") c[3] = v[3], c[4] = v[4];
      if (srgb) {
        if (!scene_.assumed_gamma && !scene_.version_given) fail("srgb colours need assumed_gamma (or #version 3.7) first");
        for (size_t i = 0; i < 3; ++i) c[i] = srgb_to_linear(c[i]);
      }
      any = true;
      continue;
    }
    const size_t k = component_of(w);
    if (k != size_t(-1) && (w == "red" || w == "green" || w == "blue" || w == "filter" || w == "transmit")) {
      next();
      c[k] = float_expr_additive();
      any = true;
      continue;
    }
    if (any) break;
    // An identifier, a float or a vector, then perhaps modifiers.
    const Value v = additive();
    if (v.type == Value::Type::Float && bare_float_is_rgb) {
      c = {v.f, v.f, v.f, 0, 0};
    } else {
      const auto x = as_vector(v, 5);
      std::copy(x.begin(), x.end(), c.begin());
    }
    any = true;
  }
  if (!any) {
    const Value v = additive();
    const auto x = as_vector(v, 5);
    std::copy(x.begin(), x.end(), c.begin());
  }
  return Value::color(c);
}

double Parser::float_expr_additive() { return as_float(additive()); }

Value Parser::primary() {
  // Braces and parentheses are limited by the lexer; keyword chains (`color color ...`) are not.
  const Nesting nesting(*this, "expressions");
  const Token t = peek();
  if (t.kind == TokenKind::Number) {
    next();
    return Value::number(t.number);
  }
  if (t.kind == TokenKind::String) {
    next();
    return Value::string(t.text);
  }
  if (t.is("(")) {
    next();
    const int saved = no_greater_;
    no_greater_ = 0;
    Value v = expression();
    no_greater_ = saved;
    expect(")");
    return v;
  }
  if (t.is("<")) return vector_literal();
  if (t.kind != TokenKind::Identifier) fail_at(t, "expected an expression, found " + t.describe());

  const std::string& w = t.text;
  if (expand_macro()) return starts_item(peek()) ? parse_rvalue() : primary();
  static const std::map<std::string, std::vector<double>> constants = {
      {"x", {1, 0, 0}}, {"y", {0, 1, 0}}, {"z", {0, 0, 1}}, {"t", {0, 0, 0, 1}}, {"u", {1, 0}}, {"v", {0, 1}}};
  if (const auto c = constants.find(w); c != constants.end()) {
    next();
    return Value::vector(c->second);
  }
  if (w == "pi") return next(), Value::number(kPi);
  if (w == "tau") return next(), Value::number(2 * kPi);
  if (w == "true" || w == "yes" || w == "on") return next(), Value::number(1);
  if (w == "false" || w == "no" || w == "off") return next(), Value::number(0);
  if (w == "clock") return next(), Value::number(options_.clock);
  if (w == "clock_delta") return next(), Value::number(1);
  if (w == "clock_on" || w == "initial_clock" || w == "final_clock" || w == "frame_number" ||
      w == "initial_frame" || w == "final_frame")
    return next(), Value::number(0);
  if (w == "image_width") return next(), Value::number(options_.image_width);
  if (w == "image_height") return next(), Value::number(options_.image_height);
  if (w == "version") return next(), Value::number(scene_.version);
  // The colour keywords exactly: an identifier that merely starts with "rgb" (rgb_white) is not one.
  static const std::set<std::string> kRgbWords = {"rgb", "rgbf", "rgbt", "rgbft", "srgb", "srgbf", "srgbt", "srgbft"};
  if (w == "color" || w == "colour" || kRgbWords.count(w) || w == "red" || w == "green" || w == "blue" ||
      w == "filter" || w == "transmit")
    return color_literal(kRgbWords.count(w) > 0);

  bool found = false;
  Value b = builtin(w, found);
  if (found) return b;

  next();
  // A copy: the peek() below may end a macro body and with it the scope v lives in.
  const Value v = identifier_value(t);
  if (v.type == Value::Type::Function && peek().is("(")) return Value::number(call_function(*v.function, t));
  if (v.type != Value::Type::Array || !peek().is("[")) return v;
  // An array element: A[i] or A[i][j]...
  const Array& a = *v.array;
  size_t flat = 0;
  for (size_t k = 0; k < a.sizes.size(); ++k) {
    expect("[");
    const double i = std::floor(float_expr());
    expect("]");
    if (i < 0 || i >= a.sizes[k])
      fail("index " + std::to_string(long(i)) + " is outside \"" + w + "\" (size " + std::to_string(a.sizes[k]) + ")");
    flat = flat * size_t(a.sizes[k]) + size_t(i);
  }
  if (!a.items[flat]) fail("element " + std::to_string(flat) + " of \"" + w + "\" has no value yet");
  const Value& e = *a.items[flat];
  if (e.type == Value::Type::Unsupported)
    throw Unsupported(here_of(t), e.s + " (through an element of \"" + w + "\", declared at " + e.where.str() + ")");
  return e;
}

Value Parser::array_value() {
  next();  // array
  auto a = std::make_shared<Array>();
  size_t total = 1;
  while (raw_peek().is("[")) {  // raw: a directive after `array[N]` is the next statement
    raw_next();
    const double n = float_expr();
    expect("]");
    if (n < 1 || n > 1e7) fail("an array dimension must be 1 to 10000000, not " + std::to_string(n));
    a->sizes.push_back(int(n));
    total *= size_t(n);
    if (total > 10'000'000) fail("the array is larger than 10000000 elements");
  }
  if (a->sizes.empty()) fail("an array needs its size: array[N]");
  a->items.resize(total);
  if (raw_peek().is("{")) {
    raw_next();
    // Nested initialiser lists, flattened row by row.
    size_t i = 0;
    std::function<void(size_t)> fill = [&](size_t dim) {
      for (int k = 0; k < a->sizes[dim]; ++k) {
        if (k > 0) comma();
        if (dim + 1 < a->sizes.size()) {
          expect("{");
          fill(dim + 1);
          expect("}");
        } else {
          a->items[i++] = parse_rvalue();
        }
      }
      accept(",");
    };
    fill(0);
    expect("}");
  }
  Value v;
  v.type = Value::Type::Array;
  v.array = a;
  return v;
}

Value Parser::builtin(const std::string& name, bool& found) {
  static const std::set<std::string> names = {
      "abs", "acos", "acosh", "asc", "asin", "asinh", "atan", "atan2", "atanh", "ceil", "cos", "cosh",
      "defined", "degrees", "dimensions", "dimension_size", "div", "exp", "file_exists", "floor", "int", "ln",
      "log", "max", "min", "mod", "pow", "radians", "rand", "seed", "select", "sin", "sinh", "sqrt", "strcmp",
      "strlen", "tan", "tanh", "val", "vdot", "vlength", "bitwise_and", "bitwise_or", "bitwise_xor",
      "vaxis_rotate", "vcross", "vnormalize", "vrotate", "chr", "concat", "str", "strlwr", "strupr", "substr",
      "vstr", "vturbulence", "min_extent", "max_extent", "trace", "datetime", "inside", "eval_pigment"};
  found = names.count(name) > 0;
  if (!found) return {};
  const Token at = next();
  if (name == "vturbulence" || name == "min_extent" || name == "max_extent" || name == "trace" ||
      name == "datetime" || name == "inside" || name == "eval_pigment")
    throw Unsupported(here_of(at), "the function " + name + "() is not supported yet", name != "trace");
  expect("(");
  if (name == "defined") {
    const std::string id = expect_identifier();
    expect(")");
    return Value::number(is_defined(id));
  }
  if (name == "dimensions" || name == "dimension_size") {
    const std::string id = expect_identifier();
    const Value* v = lookup(id);
    if (!v || v->type != Value::Type::Array) fail("\"" + id + "\" is not an array");
    double r = double(v->array->sizes.size());
    if (name == "dimension_size") {
      expect(",");
      const int d = int(float_expr());
      if (d < 1 || size_t(d) > v->array->sizes.size()) fail("\"" + id + "\" has no dimension " + std::to_string(d));
      r = v->array->sizes[size_t(d - 1)];
    }
    expect(")");
    return Value::number(r);
  }
  std::vector<Value> args;
  if (!peek().is(")")) {
    args.push_back(expression());
    while (accept(",")) args.push_back(expression());
  }
  expect(")");
  auto need = [&](size_t lo, size_t hi) {
    if (args.size() < lo || args.size() > hi)
      fail_at(at, name + "() takes " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi)) +
                      " arguments, not " + std::to_string(args.size()));
  };
  auto f = [&](size_t i) { return as_float(args[i]); };
  auto s = [&](size_t i) {
    if (args[i].type != Value::Type::String) fail_at(at, name + "() needs a string as argument " + std::to_string(i + 1));
    return args[i].s;
  };
  auto v3 = [&](size_t i) {
    const auto c = as_vector(args[i], 3);
    return Vec3(c[0], c[1], c[2]);
  };
  auto vec = [](const Vec3& p) { return Value::vector({p.x, p.y, p.z}); };
  using F1 = double (*)(double);
  static const std::map<std::string, F1> unary = {
      {"abs", [](double a) { return std::abs(a); }},   {"acos", [](double a) { return std::acos(a); }},
      {"acosh", [](double a) { return std::acosh(a); }}, {"asin", [](double a) { return std::asin(a); }},
      {"asinh", [](double a) { return std::asinh(a); }}, {"atan", [](double a) { return std::atan(a); }},
      {"atanh", [](double a) { return std::atanh(a); }}, {"ceil", [](double a) { return std::ceil(a); }},
      {"cos", [](double a) { return std::cos(a); }},     {"cosh", [](double a) { return std::cosh(a); }},
      {"degrees", [](double a) { return a * 180 / kPi; }}, {"exp", [](double a) { return std::exp(a); }},
      {"floor", [](double a) { return std::floor(a); }}, {"int", [](double a) { return std::trunc(a); }},
      {"ln", [](double a) { return std::log(a); }},      {"log", [](double a) { return std::log10(a); }},
      {"radians", [](double a) { return a * kPi / 180; }}, {"sin", [](double a) { return std::sin(a); }},
      {"sinh", [](double a) { return std::sinh(a); }},   {"sqrt", [](double a) { return std::sqrt(a); }},
      {"tan", [](double a) { return std::tan(a); }},     {"tanh", [](double a) { return std::tanh(a); }},
  };
  if (const auto u = unary.find(name); u != unary.end()) {
    need(1, 1);
    return Value::number(u->second(f(0)));
  }
  if (name == "atan2") return need(2, 2), Value::number(std::atan2(f(0), f(1)));
  if (name == "pow") return need(2, 2), Value::number(std::pow(f(0), f(1)));
  if (name == "mod") {
    need(2, 2);
    if (f(1) == 0) fail_at(at, "mod() by zero");
    return Value::number(std::fmod(f(0), f(1)));
  }
  if (name == "div") {
    need(2, 2);
    if (f(1) == 0) fail_at(at, "div() by zero");
    return Value::number(std::trunc(f(0) / f(1)));
  }
  if (name == "max" || name == "min") {
    if (args.empty()) need(1, 1);
    double r = f(0);
    for (size_t i = 1; i < args.size(); ++i) r = name == "max" ? std::max(r, f(i)) : std::min(r, f(i));
    return Value::number(r);
  }
  if (name == "select") {
    need(3, 4);
    const double a = f(0);
    if (args.size() == 3) return a < 0 ? args[1] : args[2];
    return a < 0 ? args[1] : a == 0 ? args[2] : args[3];
  }
  if (name == "bitwise_and" || name == "bitwise_or" || name == "bitwise_xor") {
    need(2, 64);
    auto r = int64_t(f(0));
    for (size_t i = 1; i < args.size(); ++i) {
      const auto b = int64_t(f(i));
      r = name == "bitwise_and" ? (r & b) : name == "bitwise_or" ? (r | b) : (r ^ b);
    }
    return Value::number(double(r));
  }
  if (name == "seed") {
    need(1, 1);
    const int id = int(random_streams_.size());
    // splitmix64 seeded by the value: a fixed sequence per seed (not POV-Ray's own sequence)
    random_streams_[id] = uint64_t(int64_t(f(0))) * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull;
    return Value::number(id);
  }
  if (name == "rand") {
    need(1, 1);
    const auto it = random_streams_.find(int(f(0)));
    if (it == random_streams_.end()) fail_at(at, "rand() needs a stream from seed()");
    uint64_t z = (it->second += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return Value::number(double(z >> 11) * 0x1.0p-53);
  }
  if (name == "vdot") return need(2, 2), Value::number(glm::dot(v3(0), v3(1)));
  if (name == "vlength") return need(1, 1), Value::number(glm::length(v3(0)));
  if (name == "vcross") return need(2, 2), vec(glm::cross(v3(0), v3(1)));
  if (name == "vnormalize") {
    need(1, 1);
    const Vec3 a = v3(0);
    if (glm::length(a) == 0) fail_at(at, "vnormalize() of a zero vector");
    return vec(glm::normalize(a));
  }
  if (name == "vrotate") return need(2, 2), vec(apply_vector(rotation(v3(1)), v3(0)));
  if (name == "vaxis_rotate") {
    need(3, 3);
    if (glm::length(v3(1)) == 0) fail_at(at, "vaxis_rotate() about a zero axis");
    return vec(apply_vector(axis_rotation(v3(1), f(2)), v3(0)));
  }
  if (name == "strlen") return need(1, 1), Value::number(double(s(0).size()));
  if (name == "strcmp") return need(2, 2), Value::number(double(s(0).compare(s(1))));
  if (name == "asc") return need(1, 1), Value::number(s(0).empty() ? 0 : double(static_cast<unsigned char>(s(0)[0])));
  if (name == "val") return need(1, 1), Value::number(std::atof(s(0).c_str()));
  if (name == "file_exists") {
    need(1, 1);
    std::error_code ec;
    return Value::number(std::filesystem::exists(scene_dir_ / s(0), ec));
  }
  if (name == "chr") return need(1, 1), Value::string(std::string(1, char(int(f(0)))));
  if (name == "concat") {
    std::string r;
    for (size_t i = 0; i < args.size(); ++i) r += s(i);
    return Value::string(r);
  }
  if (name == "str") return need(3, 3), Value::string(format_float(f(0), int(f(1)), int(f(2))));
  if (name == "strlwr" || name == "strupr") {
    need(1, 1);
    std::string r = s(0);
    for (char& c : r) c = char(name == "strlwr" ? std::tolower(static_cast<unsigned char>(c)) : std::toupper(static_cast<unsigned char>(c)));
    return Value::string(r);
  }
  if (name == "substr") {
    need(3, 3);
    const std::string a = s(0);
    const long p = long(f(1)), n = long(f(2));
    if (p < 1 || n < 0 || size_t(p - 1 + n) > a.size()) fail_at(at, "substr() reaches outside its string");
    return Value::string(a.substr(size_t(p - 1), size_t(n)));
  }
  if (name == "vstr") {
    need(5, 5);
    const int n = std::clamp(int(f(0)), 1, 5);
    const auto c = as_vector(args[1], size_t(n));
    std::string r;
    for (int i = 0; i < n; ++i) r += (i ? s(2) : "") + format_float(c[size_t(i)], int(f(3)), int(f(4)));
    return Value::string(r);
  }
  fail_at(at, "the function " + name + "() is not known");
}

}  // namespace glint::pov
