// POV-Ray's user-defined functions (docs/povray_import.md, "Functions"): a function's body is
// read into a tree, calls of other declared functions inlined, float identifiers taken at their
// value, so the tree holds only numbers, the parameters, operators, math functions and pigments
// read at a point. The scene writer turns it into a glint `function` texture's expression;
// a call while parsing (`#declare A = F(1, 2, 3);`) compiles the same text and evaluates it.
#include "glint/frontend/pov/pov_parser.h"
#include "glint/math/expression.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace glint::pov {
namespace {

// POV-Ray's math functions: glint's name for each and how many arguments it takes.
struct MathFunction {
  const char* glint;
  int lo, hi;
};
const std::map<std::string, MathFunction>& math_functions() {
  static const std::map<std::string, MathFunction> f = {
      {"abs", {"abs", 1, 1}},     {"acos", {"acos", 1, 1}},     {"acosh", {"acosh", 1, 1}},
      {"asin", {"asin", 1, 1}},   {"asinh", {"asinh", 1, 1}},   {"atan", {"atan", 1, 1}},
      {"atanh", {"atanh", 1, 1}}, {"atan2", {"atan2", 2, 2}},   {"ceil", {"ceil", 1, 1}},
      {"cos", {"cos", 1, 1}},     {"cosh", {"cosh", 1, 1}},     {"degrees", {"degrees", 1, 1}},
      {"exp", {"exp", 1, 1}},     {"floor", {"floor", 1, 1}},   {"int", {"trunc", 1, 1}},
      {"ln", {"log", 1, 1}},      {"log", {"log10", 1, 1}},     {"max", {"max", 1, 1 << 20}},
      {"min", {"min", 1, 1 << 20}}, {"mod", {"fmod", 2, 2}},    {"pow", {"pow", 2, 2}},
      {"radians", {"radians", 1, 1}}, {"sin", {"sin", 1, 1}},   {"sinh", {"sinh", 1, 1}},
      {"sqrt", {"sqrt", 1, 1}},   {"tan", {"tan", 1, 1}},       {"tanh", {"tanh", 1, 1}},
      {"select", {"select", 3, 4}},
  };
  return f;
}

// POV-Ray's internal functions (functions.inc's `internal(N)`) glint has, by number: how many
// parameters beyond x, y, z and the function in glint's syntax, $0 $1 $2 the point and $3... the
// parameters, as POV-Ray's documentation describes each (docs/povray_import.md, "Functions").
struct Internal {
  int extra;
  const char* text;
};
const std::map<int, Internal>& internal_functions() {
  static const std::map<int, Internal> f = {
      // f_ellipsoid(P0, P1, P2): inverse scales; the unit sphere at threshold 1.
      {17, {3, "sqrt($0*$0*$3*$3 + $1*$1*$4*$4 + $2*$2*$5*$5)"}},
      {57, {0, "sqrt($0*$0 + $1*$1 + $2*$2)"}},  // f_r
      // f_rounded_box(P0 radius, P1 P2 P3 half-sizes): the distance to the box with rounded edges.
      {60, {4, "(sqrt(pow(max(abs($0) - $4 + $3, 0), 2) + pow(max(abs($1) - $5 + $3, 0), 2) + "
               "pow(max(abs($2) - $6 + $3, 0), 2)) + min(max(abs($0) - $4 + $3, abs($1) - $5 + $3, abs($2) - $6 + $3), 0) - $3)"}},
      {61, {1, "(sqrt($0*$0 + $1*$1 + $2*$2) - $3)"}},  // f_sphere(P0 radius)
      // f_torus(P0 major, P1 minor radius), about the y axis.
      {70, {2, "(sqrt(pow(sqrt($0*$0 + $2*$2) - $3, 2) + $1*$1) - $4)"}},
      {76, {0, "noise($0, $1, $2)"}},  // f_noise3d: glint's noise, in [0, 1]
  };
  return f;
}

// Inlining can multiply a body's size; past this many nodes the function is refused.
constexpr size_t kMaxNodes = 100000;

std::shared_ptr<FnNode> number_node(double v) {
  auto n = std::make_shared<FnNode>();
  n->number = v;
  return n;
}

std::shared_ptr<FnNode> operation(std::string op, std::vector<std::shared_ptr<const FnNode>> args) {
  auto n = std::make_shared<FnNode>();
  n->kind = FnNode::Kind::Apply;
  n->op = std::move(op);
  n->args = std::move(args);
  return n;
}

size_t node_count(const FnNode& n) {
  size_t c = 1;
  for (const auto& a : n.args) c += node_count(*a);
  return c;
}

// The body with each parameter replaced by the argument given for it.
std::shared_ptr<const FnNode> substitute(const std::shared_ptr<const FnNode>& body,
                                         const std::vector<std::shared_ptr<const FnNode>>& args) {
  if (body->kind == FnNode::Kind::Param) return args[size_t(body->param)];
  if (body->args.empty()) return body;
  auto copy = std::make_shared<FnNode>(*body);
  for (auto& a : copy->args) a = substitute(a, args);
  return copy;
}

std::string number_text(double v) {
  if (std::isnan(v)) return "(0 / 0)";  // IEEE arithmetic gives them back
  if (std::isinf(v)) return v > 0 ? "(1 / 0)" : "(-1 / 0)";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  if (v >= 0) return buffer;
  std::string text(1, '(');
  return text.append(buffer).append(1, ')');
}

}  // namespace

std::string function_text(const FnNode& n, const std::vector<std::string>& params,
                          const std::function<int(const FnNode&)>& input) {
  auto arg = [&](size_t i) { return function_text(*n.args[i], params, input); };
  switch (n.kind) {
    case FnNode::Kind::Number: return number_text(n.number);
    case FnNode::Kind::Param: return params[size_t(n.param)];
    case FnNode::Kind::Pigment: {
      const std::string i = std::to_string(input(n)), at = arg(0) + ", " + arg(1) + ", " + arg(2);
      auto channel = [&](int c) { return "input(" + i + ", " + std::to_string(c) + ", " + at + ")"; };
      if (n.channel < 3) return channel(n.channel);
      return "(0.297 * " + channel(0) + " + 0.589 * " + channel(1) + " + 0.114 * " + channel(2) + ")";
    }
    case FnNode::Kind::Apply: break;
  }
  if (n.op == "template") {
    std::string out;
    for (size_t i = 0; i < n.text.size(); ++i) {
      if (n.text[i] != '$') {
        out += n.text[i];
        continue;
      }
      size_t k = 0;
      while (i + 1 < n.text.size() && std::isdigit(static_cast<unsigned char>(n.text[i + 1]))) k = 10 * k + size_t(n.text[++i] - '0');
      out += "(" + arg(k) + ")";
    }
    return out;
  }
  if (n.op == "neg") return "(-" + arg(0) + ")";
  if (n.op == "!") return "(!" + arg(0) + ")";
  if (n.op == "?:") return "(" + arg(0) + " ? " + arg(1) + " : " + arg(2) + ")";
  if (!std::isalpha(static_cast<unsigned char>(n.op[0])))  // a binary operator
    return "(" + arg(0) + " " + n.op + " " + arg(1) + ")";
  std::string call = n.op + "(";
  for (size_t i = 0; i < n.args.size(); ++i) call += (i ? ", " : "") + arg(i);
  return call + ")";
}

// At `function` in a declaration: `function [(params)] { body }`, `function { pigment {...} }`
// or `function { pattern {...} }`.
Value Parser::function_value() {
  next();
  auto f = std::make_shared<Function>();
  if (accept("(")) {
    do {
      const std::string name = expect_identifier();
      if (std::find(f->params.begin(), f->params.end(), name) != f->params.end())
        fail("the parameter \"" + name + "\" is named twice");
      f->params.push_back(name);
    } while (accept(","));
    expect(")");
  } else {
    f->params = {"x", "y", "z"};
  }
  expect("{");
  if (accept_word("pigment")) {
    f->pigment = pigment_block();
  } else if (accept_word("pattern")) {
    expect("{");
    auto p = std::make_shared<Pigment>();
    p->where = here();
    pigment_body(*p);
    expect("}");
    // The pattern's value: under a map from black to white, its red.
    if (p->pattern.empty() || p->pattern == "average") fail("a pattern function needs a pattern");
    if (p->pattern == "checker" || p->pattern == "hexagon") {
      for (size_t i = 0; i < p->entries.size(); ++i) {
        auto level = std::make_shared<Pigment>();
        const double v = p->pattern == "checker" ? double(i) : i / 2.0;
        level->color = {v, v, v, 0, 0};
        p->entries[i] = level;
      }
    } else {
      p->color_map = std::make_shared<ColorMap>(ColorMap{{0.0, Color5{0, 0, 0, 0, 0}}, {1.0, Color5{1, 1, 1, 0, 0}}});
      p->pigment_map.clear();
    }
    f->pigment = p;
    f->pattern = true;
  } else if (peek().is_word("transform") || peek().is_word("spline")) {
    unsupported("a vector function (function { " + peek().text + " ... })");
  } else if (accept_word("internal")) {
    expect("(");
    const double number = float_expr();
    expect(")");
    const auto known = internal_functions().find(int(number));
    if (known == internal_functions().end())
      unsupported("POV-Ray's internal function " + std::to_string(int(number)) + " (functions.inc)");
    f->params = {"x", "y", "z"};
    for (int i = 0; i < known->second.extra; ++i) f->params.push_back("P" + std::to_string(i));
    std::vector<std::shared_ptr<const FnNode>> args;
    for (size_t i = 0; i < f->params.size(); ++i) {
      auto param = std::make_shared<FnNode>();
      param->kind = FnNode::Kind::Param;
      param->param = int(i);
      args.push_back(param);
    }
    auto body = operation("template", std::move(args));
    body->text = known->second.text;
    f->body = body;
  } else {
    f->body = function_body(f->params);
  }
  expect("}");
  Value v;
  v.type = Value::Type::Function;
  v.function = f;
  return v;
}

// A function's body, up to its closing '}' (not read). POV-Ray's x and u, y and v are one.
std::shared_ptr<const FnNode> Parser::function_body(const std::vector<std::string>& params) {
  const Token at = peek();
  auto body = fn_condition(params);
  if (node_count(*body) > kMaxNodes)
    fail_at(at, "the function has more than " + std::to_string(kMaxNodes) + " operations once its calls are inlined");
  return body;
}

std::shared_ptr<const FnNode> Parser::fn_condition(const std::vector<std::string>& ps) {
  const Nesting nesting(*this, "functions");
  auto c = fn_binary(ps, 0);
  if (!accept("?")) return c;
  auto a = fn_condition(ps);
  expect(":");
  auto b = fn_condition(ps);
  return operation("?:", {c, a, b});
}

// The binary operators by level, lowest first: | & (comparisons) (+ -) (* /).
std::shared_ptr<const FnNode> Parser::fn_binary(const std::vector<std::string>& ps, int level) {
  static const std::vector<std::vector<std::pair<const char*, const char*>>> levels = {
      {{"|", "||"}},
      {{"&", "&&"}},
      {{"<=", "<="}, {">=", ">="}, {"!=", "!="}, {"=", "=="}, {"<", "<"}, {">", ">"}},
      {{"+", "+"}, {"-", "-"}},
      {{"*", "*"}, {"/", "/"}},
  };
  if (level == int(levels.size())) return fn_unary(ps);
  auto v = fn_binary(ps, level + 1);
  for (;;) {
    const char* op = nullptr;
    for (const auto& [pov, glint_op] : levels[size_t(level)])
      if (peek().is(pov)) op = glint_op;
    if (!op) return v;
    next();
    v = operation(op, {v, fn_binary(ps, level + 1)});
    if (level == 2) return v;  // comparisons do not chain
  }
}

std::shared_ptr<const FnNode> Parser::fn_unary(const std::vector<std::string>& ps) {
  const Nesting nesting(*this, "functions");
  if (accept("-")) return operation("neg", {fn_unary(ps)});
  if (accept("+")) return fn_unary(ps);
  if (accept("!")) return operation("!", {fn_unary(ps)});
  return fn_primary(ps);
}

// Arguments up to ')', after '('.
std::vector<std::shared_ptr<const FnNode>> Parser::fn_arguments(const std::vector<std::string>& ps) {
  std::vector<std::shared_ptr<const FnNode>> args;
  if (accept(")")) return args;
  do args.push_back(fn_condition(ps));
  while (accept(","));
  expect(")");
  return args;
}

std::shared_ptr<const FnNode> Parser::fn_primary(const std::vector<std::string>& ps) {
  const Token t = peek();
  if (t.kind == TokenKind::Number) {
    next();
    return number_node(t.number);
  }
  if (accept("(")) {
    auto v = fn_condition(ps);
    expect(")");
    return v;
  }
  if (t.kind != TokenKind::Identifier) fail_at(t, "expected a value in the function, found " + t.describe());
  const std::string& w = t.text;
  // A parameter; x and u, y and v name the same one.
  for (size_t i = 0; i < ps.size(); ++i) {
    const std::string& p = ps[i];
    if (w == p || (w == "u" && p == "x") || (w == "x" && p == "u") || (w == "v" && p == "y") || (w == "y" && p == "v")) {
      next();
      auto n = std::make_shared<FnNode>();
      n->kind = FnNode::Kind::Param;
      n->param = int(i);
      return n;
    }
  }
  if (w == "pi") return next(), number_node(kPi);
  if (w == "tau") return next(), number_node(2 * kPi);
  if (w == "true" || w == "yes" || w == "on") return next(), number_node(1);
  if (w == "false" || w == "no" || w == "off") return next(), number_node(0);
  if (const auto m = math_functions().find(w); m != math_functions().end() && !lookup(w)) {
    next();
    expect("(");
    auto args = fn_arguments(ps);
    const int n = int(args.size());
    if (n < m->second.lo || n > m->second.hi)
      fail_at(t, w + "() takes " +
                     (m->second.lo == m->second.hi ? std::to_string(m->second.lo)
                                                   : std::to_string(m->second.lo) + " or more") +
                     " arguments, not " + std::to_string(n));
    return operation(m->second.glint, std::move(args));
  }
  if (w == "sum" || w == "prod") unsupported("the function " + w + "() in a function");
  // The scene's own numbers (clock, image_width...) are constants of the function.
  static const std::set<std::string> numbers = {"clock",         "clock_delta", "clock_on",    "initial_clock",
                                                "final_clock",   "frame_number", "initial_frame", "final_frame",
                                                "image_width",   "image_height", "version"};
  if (numbers.count(w) && !lookup(w)) return number_node(as_float(primary()));
  if (!lookup(w)) fail_at(t, "unknown identifier \"" + w + "\" in the function");
  next();
  const Value v = identifier_value(t);
  if (v.type == Value::Type::Float) return number_node(v.f);
  if (v.type == Value::Type::Vector || v.type == Value::Type::Color) {
    // A vector's component: V.x, C.red ...
    const Value c = postfix(v);
    if (c.type != Value::Type::Float) fail_at(t, "\"" + w + "\" is a " + type_name(v.type) + ": a function takes one of its components");
    return number_node(c.f);
  }
  if (v.type != Value::Type::Function) fail_at(t, "\"" + w + "\" is a " + type_name(v.type) + ", not a number or function");
  const Function& f = *v.function;
  expect("(");
  auto args = fn_arguments(ps);
  const size_t wanted = f.body ? f.params.size() : 3;
  if (args.size() != wanted)
    fail_at(t, "\"" + w + "\" takes " + std::to_string(wanted) + " arguments, not " + std::to_string(args.size()));
  if (f.body) return substitute(f.body, args);
  // A pigment (or pattern) read at the point: a colour, of which the function takes one channel.
  auto n = std::make_shared<FnNode>();
  n->kind = FnNode::Kind::Pigment;
  n->pigment = f.pigment;
  n->args = std::move(args);
  if (!f.pattern) {
    if (!accept(".")) fail_at(peek(), "\"" + w + "\" gives a colour: the function takes a channel of it (.x, .red, .gray...)");
    const Token c = next();
    static const std::map<std::string, int> channels = {{"x", 0}, {"red", 0},   {"y", 1},    {"green", 1}, {"z", 2},
                                                        {"blue", 2}, {"gray", 3}, {"grey", 3}};
    const auto k = channels.find(c.text);
    if (c.text == "filter" || c.text == "transmit" || c.text == "t")
      unsupported("a pigment function's ." + c.text);
    if (k == channels.end()) fail_at(c, "no colour channel \"." + c.text + "\"");
    n->channel = k->second;
  }
  return n;
}

// F(args) while parsing: the function's expression, compiled and evaluated.
double Parser::call_function(const Function& f, const Token& at) {
  expect("(");
  std::vector<double> args;
  if (!accept(")")) {
    do args.push_back(float_expr());
    while (accept(","));
    expect(")");
  }
  if (!f.body) unsupported("a pigment function called while the scene is read");
  if (args.size() != f.params.size())
    fail_at(at, "\"" + at.text + "\" takes " + std::to_string(f.params.size()) + " arguments, not " +
                    std::to_string(args.size()));
  std::vector<std::string> names;
  for (size_t i = 0; i < f.params.size(); ++i) names.push_back(std::string(1, 'p').append(std::to_string(i)));
  const std::string text = function_text(*f.body, names, [](const FnNode&) { return 0; });
  try {
    return Expression(text, names).evaluate(args.data());
  } catch (const ExpressionError& e) {
    std::string message = "the function does not compile: ";
    message += e.what();
    fail_at(at, message);
  }
}

// After `isosurface {`: `function { body }` first, then contained_by, threshold, accuracy,
// max_gradient, open, max_trace and all_intersections (glint finds every crossing for CSG
// anyway), in any order.
void Parser::isosurface_body(Object& o) {
  o.type = "isosurface";
  if (!accept_word("function")) fail("an isosurface starts with its function { ... }, found " + peek().describe());
  expect("{");
  o.function = function_body({"x", "y", "z"});
  expect("}");
  Json& p = o.params;
  for (;;) {
    const Token k = peek();
    if (k.is_word("contained_by")) {
      next();
      expect("{");
      const Token shape = next();
      expect("{");
      if (shape.is_word("box")) {
        const Vec3 a = vector_expr();
        comma();
        const Vec3 b = vector_expr();
        p["bounds_min"] = Json::array({std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)});
        p["bounds_max"] = Json::array({std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)});
      } else if (shape.is_word("sphere")) {
        const Vec3 c = vector_expr();
        comma();
        p["sphere_center"] = Json::array({c.x, c.y, c.z});
        p["sphere_radius"] = float_expr();
      } else {
        fail_at(shape, "an isosurface is contained by a box or a sphere, not " + shape.describe());
      }
      expect("}");
      expect("}");
    } else if (k.is_word("threshold") || k.is_word("accuracy") || k.is_word("max_gradient")) {
      next();
      const double v = float_expr();
      if (!k.is_word("threshold") && !(v > 0)) fail_at(k, k.text + " must be above 0");
      p[k.text] = v;
    } else if (k.is_word("open")) {
      next();
      p["open"] = true;
    } else if (k.is_word("max_trace")) {
      next();
      float_expr();
    } else if (k.is_word("all_intersections")) {
      next();
    } else if (k.is_word("evaluate")) {
      unsupported("isosurface evaluate (a max_gradient estimated while rendering)");
    } else if (k.is_word("polarity")) {
      unsupported("isosurface polarity");
    } else {
      return;
    }
  }
}

// After `superellipsoid {`: <e, n>. The surface (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1
// becomes an isosurface of that sum raised to n/2, which scales as the distance from the centre
// does (homogeneous of degree 1), so its gradient stays near 1 where the sum's would grow to 2/n:
// at most sqrt(3) for e, n <= 2 (convex, containing the octahedron), more for the pinched shapes
// of larger exponents, bounded here by 2 max(1, e, n).
void Parser::superellipsoid_body(Object& o) {
  const Token at = peek();
  const auto v = vector_n(2);
  const double e = v[0], n = v[1];
  if (!(e > 0 && n > 0)) fail_at(at, "a superellipsoid's exponents must be above 0");
  if (e < 1e-3 || n < 1e-3 || e > 1e3 || n > 1e3) unsupported("a superellipsoid of exponents beyond 0.001 to 1000");
  auto param = [](int i) {
    auto p = std::make_shared<FnNode>();
    p->kind = FnNode::Kind::Param;
    p->param = i;
    return std::shared_ptr<const FnNode>(p);
  };
  auto body = operation("template", {param(0), param(1), param(2)});
  const std::string E = number_text(2 / e), EN = number_text(e / n), N = number_text(2 / n), H = number_text(n / 2);
  body->text = "(pow(pow(pow(abs($0), " + E + ") + pow(abs($1), " + E + "), " + EN + ") + pow(abs($2), " + N + "), " +
               H + ") - 1)";
  o.type = "isosurface";
  o.function = body;
  o.params["bounds_min"] = Json::array({-1.0001, -1.0001, -1.0001});
  o.params["bounds_max"] = Json::array({1.0001, 1.0001, 1.0001});
  o.params["max_gradient"] = 2 * std::max({1.0, e, n});
  o.params["accuracy"] = 1e-5;
}

}  // namespace glint::pov
