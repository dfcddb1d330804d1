// The running language: the token stream with its directives, identifiers and scopes, macros,
// loops and include files (docs/povray_import.md, "Language").
#include "glint/frontend/pov/pov_parser.h"
#include "glint/contract/files.h"

#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

namespace glint::pov {

namespace {

constexpr int kMaxMacroDepth = 200;
constexpr size_t kMaxFrames = 300;

std::string read_text(const std::filesystem::path& path, const SourceLocation& where) {
  try {
    return read_whole_file(path, kMaxSceneTextBytes);
  } catch (const std::exception& e) {
    throw SceneError(where, e.what());
  }
}

bool opens_block(const std::string& d) {
  return d == "if" || d == "ifdef" || d == "ifndef" || d == "while" || d == "for" || d == "switch" || d == "macro";
}

}  // namespace

const char* type_name(Value::Type t) {
  switch (t) {
    case Value::Type::Float: return "float";
    case Value::Type::Vector: return "vector";
    case Value::Type::Color: return "colour";
    case Value::Type::String: return "string";
    case Value::Type::Array: return "array";
    case Value::Type::Object: return "object";
    case Value::Type::Texture: return "texture";
    case Value::Type::Pigment: return "pigment";
    case Value::Type::Finish: return "finish";
    case Value::Type::Normal: return "normal";
    case Value::Type::Interior: return "interior";
    case Value::Type::Material: return "material";
    case Value::Type::Light: return "light_source";
    case Value::Type::Camera: return "camera";
    case Value::Type::Transform: return "transform";
    case Value::Type::ColorMap: return "color_map";
    case Value::Type::SkySphere: return "sky_sphere";
    case Value::Type::Function: return "function";
    case Value::Type::Unsupported: return "unsupported item";
  }
  return "value";
}

ParsedScene Parser::parse_file(const std::filesystem::path& path) {
  const std::string text = read_text(path, {path.string(), 0});
  return parse_text(text, path.string(), path.parent_path());
}

ParsedScene Parser::parse_text(const std::string& text, const std::string& name, const std::filesystem::path& dir) {
  scene_ = ParsedScene{};
  scene_.inputs.push_back(name);
  steps_ = 0;
  macros_.clear();
  default_texture_.reset();
  scopes_.assign(1, Scope{});
  frames_.clear();
  scene_dir_ = dir;
  push_file(tokenize(text, name), dir, false);
  run();
  return std::move(scene_);
}

void Parser::run() {
  while (peek().kind != TokenKind::End) top_level_item();
  const Frame& f = frames_.back();
  if (!f.blocks.empty()) throw SceneError({f.file->file, f.blocks.back().line}, "this block has no #end");
}

// ---------------------------------------------------------------------------------------------
// The token stream

SourceLocation Parser::here() const {
  const Frame& f = frames_.back();
  return {f.file->file, f.file->tokens[f.pos].line};
}

void Parser::fail(const std::string& message) const { throw SceneError(here(), message); }

void Parser::fail_at(const Token& t, const std::string& message) const {
  throw SceneError({frames_.back().file->file, t.line}, message);
}

void Parser::unsupported(const std::string& feature) const {
  throw Unsupported(here(), feature + " is not supported yet");
}

void Parser::count_step() {
  if (++steps_ > options_.max_steps)
    fail("the scene runs for more than " + std::to_string(options_.max_steps) +
         " steps; a #while that never ends, or a macro that never returns?");
}

Token Parser::raw_next() {
  Frame& f = frames_.back();
  Token t = f.file->tokens[f.pos];
  if (t.kind != TokenKind::End) ++f.pos;
  count_step();
  return t;
}

const Token& Parser::peek() {
  for (;;) {
    Frame& f = frames_.back();
    const Token& t = f.file->tokens[f.pos];
    if (t.kind == TokenKind::End) {
      if (frames_.size() == 1) return t;
      if (f.is_macro) fail("the macro's body ends without #end");
      if (!f.blocks.empty()) throw SceneError({f.file->file, f.blocks.back().line}, "this block has no #end");
      pop_frame();
      continue;
    }
    if (t.kind == TokenKind::Directive) {
      if (frames_.size() <= directive_guard_) return t;  // ends the directive's argument
      const Token d = raw_next();
      directive(d);
      continue;
    }
    // A macro's name stands for its body. While a directive reads its argument the body is
    // entered by primary() instead, so that a call on the next line stays the next statement.
    if (t.kind == TokenKind::Identifier && frames_.size() > directive_guard_ && expand_macro()) continue;
    return t;
  }
}

// At a macro's name: calls it (the body's tokens come next) and says so.
bool Parser::expand_macro() {
  const Token& t = raw_peek();
  if (t.kind != TokenKind::Identifier) return false;
  const auto m = macros_.find(t.text);
  if (m == macros_.end() || lookup(t.text)) return false;
  raw_next();
  call_macro(m->first, m->second);
  return true;
}

Token Parser::next() {
  peek();
  return raw_next();
}

void Parser::expect(const char* symbol) {
  const Token t = next();
  if (!t.is(symbol)) fail_at(t, std::string("expected \"") + symbol + "\", found " + t.describe());
}

bool Parser::accept(const char* symbol) {
  if (!peek().is(symbol)) return false;
  next();
  return true;
}

bool Parser::accept_word(const char* word) {
  if (!peek().is_word(word)) return false;
  next();
  return true;
}

std::string Parser::expect_identifier() {
  const Token t = raw_next();
  if (t.kind != TokenKind::Identifier) fail_at(t, "expected an identifier, found " + t.describe());
  return t.text;
}

void Parser::push_file(std::shared_ptr<const TokenFile> file, const std::filesystem::path& dir, bool standard) {
  if (frames_.size() >= kMaxFrames) fail("include files or macros nest deeper than " + std::to_string(kMaxFrames));
  files_.push_back(file);  // tokens stay alive for the whole parse: peek() hands out references
  Frame f;
  f.file = std::move(file);
  f.dir = dir;
  f.standard_include = standard;
  f.opens_scope = frames_.size() > 0;  // #local in an include file is local to it
  if (f.opens_scope) scopes_.emplace_back();
  frames_.push_back(std::move(f));
}

void Parser::pop_frame() {
  const Frame& f = frames_.back();
  if (f.opens_scope) scopes_.pop_back();
  if (f.is_macro) --macro_depth_;
  frames_.pop_back();
}

// ---------------------------------------------------------------------------------------------
// Identifiers

const Value* Parser::lookup(const std::string& name) const {
  for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s) {
    const auto it = s->values.find(name);
    if (it != s->values.end()) return &it->second;
  }
  return nullptr;
}

Value* Parser::lookup_mutable(const std::string& name) {
  for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s) {
    const auto it = s->values.find(name);
    if (it != s->values.end()) return &it->second;
  }
  return nullptr;
}

// #local: the current macro or include file. #declare: the most local existing one, else global.
void Parser::assign(const std::string& name, Value value, bool local) {
  if (local) {
    scopes_.back().values[name] = std::move(value);
    return;
  }
  for (size_t i = scopes_.size(); i-- > 0;) {
    Scope& s = scopes_[i];
    const auto it = s.values.find(name);
    if (it == s.values.end()) continue;
    it->second = value;
    const auto ref = s.references.find(name);
    if (ref == s.references.end()) return;
    // A parameter passed by reference: set the caller's identifier too, from the scopes outside.
    for (size_t j = i; j-- > 0;) {
      const auto outer = scopes_[j].values.find(ref->second);
      if (outer != scopes_[j].values.end()) {
        outer->second = std::move(value);
        return;
      }
    }
    return;
  }
  scopes_.front().values[name] = std::move(value);
}

bool Parser::is_defined(const std::string& name) const { return lookup(name) || macros_.count(name); }

const Value& Parser::identifier_value(const Token& t) {
  const Value* v = lookup(t.text);
  if (!v) fail_at(t, "unknown identifier \"" + t.text + "\"");
  if (v->type == Value::Type::Unsupported)
    throw Unsupported({frames_.back().file->file, t.line},
                      v->s + " (through \"" + t.text + "\", declared at " + v->where.str() + ")");
  return *v;
}

// At an identifier (or array element) holding a value of `type`: reads it. Otherwise reads
// nothing; an identifier declared from a feature glint lacks is the error here.
std::optional<Value> Parser::base_value(Value::Type type) {
  const Token t = peek();
  if (t.kind != TokenKind::Identifier) return std::nullopt;
  const Value* v = lookup(t.text);
  if (!v) return std::nullopt;
  if (v->type == Value::Type::Array && raw_peek_after_is("[")) {
    Value e = primary();
    if (e.type != type)
      fail_at(t, "this element of \"" + t.text + "\" is a " + type_name(e.type) + ", not a " + type_name(type));
    return e;
  }
  const Value& checked = identifier_value(t);
  if (checked.type != type) return std::nullopt;
  next();
  return checked;
}

// Whether the raw token after the next one is `symbol` (in the current file).
bool Parser::raw_peek_after_is(const char* symbol) const {
  const Frame& f = frames_.back();
  return f.pos + 1 < f.file->tokens.size() && f.file->tokens[f.pos + 1].is(symbol);
}

// ---------------------------------------------------------------------------------------------
// Directives

double Parser::condition() {
  DirectiveGuard guard(directive_guard_, frames_.size());
  return float_expr();
}

Parser::Nesting::Nesting(Parser& p, const char* what) : parser(p) {
  if (++parser.nesting_ > kMax) {
    --parser.nesting_;
    parser.fail(std::string(what) + " nest more than " + std::to_string(kMax) + " deep");
  }
}

void Parser::directive(const Token& t) {
  const Nesting nesting(*this, "directives and expressions");
  const std::string& d = t.text;
  if (d == "declare" || d == "local") return declare(d == "local");
  if (d == "include") {
    std::string name;
    {
      DirectiveGuard guard(directive_guard_, frames_.size());
      name = string_expr();
    }
    return include(name, here_of(t));
  }
  if (d == "version") {
    DirectiveGuard guard(directive_guard_, frames_.size());
    scene_.version = float_expr();
    scene_.version_given = true;
    accept(";");
    return;
  }
  if (d == "if") return if_directive(condition() != 0, t.line);
  if (d == "ifdef" || d == "ifndef") {
    expect("(");
    const std::string name = expect_identifier();
    bool defined = is_defined(name);
    if (defined && peek().is("[")) {  // an array element
      const Value* a = lookup(name);
      next();
      const int i = int(float_expr());
      expect("]");
      defined = a->type == Value::Type::Array && i >= 0 && size_t(i) < a->array->items.size() &&
                a->array->items[size_t(i)].has_value();
    }
    expect(")");
    return if_directive(defined == (d == "ifdef"), t.line);
  }
  if (d == "else" || d == "elseif") {
    Frame& f = frames_.back();
    if (f.blocks.empty() || (f.blocks.back().kind != Block::If && f.blocks.back().kind != Block::Switch))
      fail_at(t, "#" + d + " without #if");
    // The branch that ran ends here: skip the others up to #end.
    skip_branch(true);
    f.blocks.pop_back();
    return;
  }
  if (d == "end") return end_directive();
  if (d == "while") return while_directive(frames_.back().pos, t.line);
  if (d == "for") return for_directive(t.line);
  if (d == "switch") return switch_directive(t.line);
  if (d == "case" || d == "range") {
    Frame& f = frames_.back();
    if (f.blocks.empty() || f.blocks.back().kind != Block::Switch) fail_at(t, "#" + d + " outside #switch");
    // A clause that runs falls through into the next one (docs: #case, #range).
    expect("(");
    float_expr();
    if (d == "range") {
      expect(",");
      float_expr();
    }
    expect(")");
    return;
  }
  if (d == "break") {
    Frame& f = frames_.back();
    size_t levels = 0;
    for (size_t i = f.blocks.size(); i-- > 0;) {
      const Block::Kind k = f.blocks[i].kind;
      if (k == Block::Switch || k == Block::While || k == Block::For) {
        levels = f.blocks.size() - i;
        break;
      }
    }
    if (levels == 0) fail_at(t, "#break outside #switch, #while or #for");
    for (size_t i = 0; i < levels; ++i) {  // out of each block, innermost first
      skip_branch(true);
      f.blocks.pop_back();
    }
    return;
  }
  if (d == "macro") return macro_definition();
  if (d == "undef") {
    const std::string name = expect_identifier();
    for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s)
      if (s->values.erase(name)) return;
    macros_.erase(name);
    return;
  }
  if (d == "warning" || d == "debug" || d == "error" || d == "render" || d == "statistics")
    return message_directive(d);
  if (d == "default") return default_directive();
  if (d == "fopen" || d == "fclose" || d == "read" || d == "write") return file_directive(d);
  fail_at(t, "unknown directive #" + d);
}

void Parser::declare(bool local) {
  // raw: up to its '=' a declaration is plain tokens; a directive there is an error, not a
  // statement to run (`#declare X #end` inside a #while would otherwise re-enter the loop).
  if (raw_peek().is_word("deprecated")) {
    raw_next();
    if (raw_peek().is_word("once")) raw_next();
    if (raw_peek().kind == TokenKind::String) raw_next();
  }
  const Token name = raw_next();
  if (name.kind != TokenKind::Identifier) fail_at(name, "#declare needs an identifier, found " + name.describe());
  std::vector<int> index;
  while (raw_peek().is("[")) {
    raw_next();
    index.push_back(int(std::floor(float_expr())));
    expect("]");
  }
  const Token equals = raw_next();
  if (!equals.is("=")) fail_at(equals, "expected \"=\" after #declare " + name.text + ", found " + equals.describe());

  // A feature glint does not translate makes the identifier unusable, not the scene: the
  // standard includes declare much that a scene never uses.
  const size_t depth = frames_.size();
  const Frame saved = frames_.back();
  const size_t scopes = scopes_.size();
  Value value;
  try {
    // An item ends with its '}', an expression only where the next token is not part of it.
    std::optional<DirectiveGuard> guard;
    // raw: a macro call is an expression; a value chosen by #if/#ifdef runs its directives
    if (!starts_item(raw_peek()) && raw_peek().kind != TokenKind::Directive)
      guard.emplace(directive_guard_, frames_.size());
    value = parse_rvalue();
  } catch (const Unsupported& e) {
    if (!e.deferrable()) throw;
    while (frames_.size() > depth) pop_frame();
    scopes_.resize(scopes);
    frames_.back() = saved;
    no_greater_ = 0;
    skip_rvalue();
    value.type = Value::Type::Unsupported;
    value.s = e.message();
    value.where = e.where();
  }
  store(name, index, std::move(value), local);
  DirectiveGuard guard(directive_guard_, frames_.size());
  accept(";");
}

bool Parser::starts_item(const Token& t) const {
  static const std::set<std::string> items = {"texture", "pigment", "finish", "normal", "interior", "material",
                                              "camera", "light_source", "transform", "array", "function", "spline",
                                              "color_map", "colour_map", "pigment_map", "normal_map", "texture_map",
                                              "slope_map", "density", "media", "fog", "rainbow", "sky_sphere",
                                              "density_map", "material_map"};
  return t.kind == TokenKind::Identifier && (is_object_keyword(t.text) || items.count(t.text));
}

void Parser::store(const Token& name, const std::vector<int>& index, Value value, bool local) {
  if (index.empty()) return assign(name.text, std::move(value), local);
  Value* a = local ? nullptr : lookup_mutable(name.text);
  if (local) {
    auto it = scopes_.back().values.find(name.text);
    if (it != scopes_.back().values.end()) a = &it->second;
  }
  if (!a || a->type != Value::Type::Array) fail_at(name, "\"" + name.text + "\" is not an array");
  const Array& arr = *a->array;
  if (index.size() != arr.sizes.size())
    fail_at(name, "\"" + name.text + "\" has " + std::to_string(arr.sizes.size()) + " dimensions, not " +
                      std::to_string(index.size()));
  size_t flat = 0;
  for (size_t k = 0; k < index.size(); ++k) {
    if (index[k] < 0 || index[k] >= arr.sizes[k])
      fail_at(name, "index " + std::to_string(index[k]) + " is outside \"" + name.text + "\" (size " +
                        std::to_string(arr.sizes[k]) + ")");
    flat = flat * size_t(arr.sizes[k]) + size_t(index[k]);
  }
  a->array->items[flat] = std::move(value);
}

// Skips the rest of a declaration glint cannot translate: a block, or an expression up to ';'.
void Parser::skip_rvalue() {
  int depth = 0;
  for (;;) {
    const Token& t = raw_peek();
    if (t.kind == TokenKind::End) return;
    if (depth == 0 && (t.is(";") || t.kind == TokenKind::Directive)) return;
    if (t.is("{") || t.is("(") || t.is("[")) {
      ++depth;
    } else if (t.is("}") || t.is(")") || t.is("]")) {
      if (depth == 0) return;
      raw_next();
      if (--depth > 0) continue;
      // A block or a call ends the value unless an operator, a block (a function's body) or,
      // for layered textures, another texture { } goes on.
      const Token& after = raw_peek();
      static const std::set<std::string> operators = {"+", "-", "*", "/", "?", ":", "&", "|", "<", ">",
                                                      "=", ".", "[", "!", "<=", ">=", "!="};
      const bool goes_on = (after.kind == TokenKind::Symbol && operators.count(after.text)) || after.is("{") ||
                           after.is_word("texture");  // function (x) { ... }
      if (!goes_on) return;
      continue;
    }
    raw_next();
  }
}

// A file a scene names: beside the scene, beside the file naming it, or in an include folder.
std::filesystem::path Parser::find_file(const std::string& name, bool* standard) const {
  std::vector<std::filesystem::path> dirs = {scene_dir_, frames_.back().dir};
  const size_t own = dirs.size();
  dirs.insert(dirs.end(), options_.include_dirs.begin(), options_.include_dirs.end());
  for (size_t i = 0; i < dirs.size(); ++i) {
    const std::filesystem::path p = std::filesystem::path(name).is_absolute() ? std::filesystem::path(name) : dirs[i] / name;
    std::error_code ec;
    if (std::filesystem::exists(p, ec) && !std::filesystem::is_directory(p, ec)) {  // a FIFO is found, then refused
      if (standard) *standard = i >= own;
      return p;
    }
  }
  return {};
}

void Parser::include(const std::string& name, const SourceLocation& where) {
  if (const auto w = written_.find(name); w != written_.end()) {  // a file this scene wrote
    auto& cached = include_cache_["written:" + name];
    if (!cached) cached = tokenize(w->second, name);
    push_file(cached, scene_dir_, false);
    return;
  }
  bool standard = false;
  const std::filesystem::path found = find_file(name, &standard);
  if (found.empty())
    throw SceneError(where, "cannot find include file \"" + name + "\" beside the scene or in the include "
                                "folders (--pov-include adds one)");
  if (const std::string problem = read_scope_problem(found); !problem.empty())
    throw SceneError(where, "cannot include \"" + name + "\": " + problem);
  auto& cached = include_cache_[found.string()];
  if (!cached) {
    cached = tokenize(read_text(found, where), found.string());
    scene_.inputs.push_back(found);
  }
  push_file(cached, found.parent_path(), standard);
}

void Parser::if_directive(bool taken, int line) {
  if (taken) {
    frames_.back().blocks.push_back(Block(Block::If, line));
    return;
  }
  for (;;) {
    skip_branch(false);
    const Token d = raw_next();  // the #else, #elseif or #end that stopped the skip
    if (d.text == "end") return;
    if (d.text == "else") {
      frames_.back().blocks.push_back(Block(Block::Else, line));
      return;
    }
    if (condition() != 0) {  // #elseif (cond)
      frames_.back().blocks.push_back(Block(Block::If, line));
      return;
    }
  }
}

// Skips tokens up to the #else/#elseif/#case/#range (not when to_end_only) or #end that belongs to
// the current block. With to_end_only the #end is consumed; otherwise the stopping directive is left
// next.
void Parser::skip_branch(bool to_end_only) {
  int depth = 0;
  const SourceLocation start = here();
  for (;;) {
    const Token& t = raw_peek();
    if (t.kind == TokenKind::End) throw SceneError(start, "this block has no #end");
    if (t.kind == TokenKind::Directive) {
      if (opens_block(t.text)) {
        ++depth;
      } else if (t.text == "end") {
        if (depth == 0) {
          if (to_end_only) raw_next();
          return;
        }
        --depth;
      } else if (depth == 0 && !to_end_only &&
                 (t.text == "else" || t.text == "elseif" || t.text == "case" || t.text == "range")) {
        return;
      }
    }
    raw_next();
  }
}

void Parser::end_directive() {
  Frame& f = frames_.back();
  if (f.blocks.empty()) {
    if (f.is_macro) return pop_frame();
    fail("#end without #if, #while, #for, #switch or #macro");
  }
  Block& b = f.blocks.back();
  if (b.kind == Block::While) {
    f.pos = b.condition;
    if (condition() != 0) return;
    skip_branch(true);
    frames_.back().blocks.pop_back();
    return;
  }
  if (b.kind == Block::For) {
    Value* counter = lookup_mutable(b.counter);
    if (!counter || counter->type != Value::Type::Float) fail("the #for counter \"" + b.counter + "\" is gone");
    counter->f += b.step;
    if (b.step > 0 ? counter->f <= b.end + 1e-9 * std::abs(b.end) : counter->f >= b.end - 1e-9 * std::abs(b.end)) {
      f.pos = b.start;
      return;
    }
  }
  f.blocks.pop_back();
}

void Parser::while_directive(size_t at, int line) {
  if (condition() != 0) {
    Block b(Block::While, line);
    b.condition = at;
    frames_.back().blocks.push_back(b);
    return;
  }
  skip_branch(true);
}

void Parser::for_directive(int line) {
  expect("(");
  const std::string counter = expect_identifier();
  expect(",");
  const double start = float_expr();
  expect(",");
  const double end = float_expr();
  double step = 1;
  if (accept(",")) step = float_expr();
  expect(")");
  if (step == 0) fail("the #for step is 0: the loop would never end");
  assign(counter, Value::number(start), false);
  if (step > 0 ? start > end : start < end) return skip_branch(true);
  Block b(Block::For, line);
  b.start = frames_.back().pos;
  b.counter = counter;
  b.end = end;
  b.step = step;
  frames_.back().blocks.push_back(b);
}

void Parser::switch_directive(int line) {
  const double value = condition();
  for (;;) {
    skip_branch(false);
    const Token d = raw_next();
    if (d.text == "end") return;
    if (d.text == "else") break;
    if (d.text == "elseif") fail_at(d, "#elseif inside #switch");
    expect("(");
    const double a = float_expr();
    bool match;
    if (d.text == "range") {
      expect(",");
      const double b = float_expr();
      match = a <= value && value <= b;
    } else {
      match = std::abs(a - value) <= 1e-10 * std::max(1.0, std::abs(value));
    }
    expect(")");
    if (match) break;
  }
  frames_.back().blocks.push_back(Block(Block::Switch, line));
}

void Parser::macro_definition() {
  const Token name = raw_next();
  if (name.kind != TokenKind::Identifier) fail_at(name, "#macro needs a name, found " + name.describe());
  Macro m;
  m.file = frames_.back().file;
  m.dir = frames_.back().dir;
  m.line = name.line;
  if (!raw_next().is("(")) fail_at(name, "#macro " + name.text + " needs a parameter list in ( )");
  while (!raw_peek().is(")")) {
    if (!m.params.empty() && !raw_next().is(",")) fail("expected \",\" between macro parameters");
    if (raw_peek().is_word("optional")) raw_next();
    m.params.push_back(expect_identifier());
  }
  raw_next();
  m.body = frames_.back().pos;
  skip_branch(true);
  macros_[name.text] = std::move(m);
}

void Parser::call_macro(const std::string& name, const Macro& m) {
  if (macro_depth_ >= kMaxMacroDepth)
    fail("macro \"" + name + "\" calls itself more than " + std::to_string(kMaxMacroDepth) +
         " deep; does its recursion end?");
  Scope args;
  expect("(");
  for (size_t i = 0; !peek().is(")"); ++i) {
    if (i > 0) expect(",");
    if (i >= m.params.size())
      fail("macro \"" + name + "\" takes " + std::to_string(m.params.size()) + " parameters");
    const Token& a = raw_peek();
    if (a.kind == TokenKind::Identifier && lookup(a.text) && (raw_peek_after_is(",") || raw_peek_after_is(")")))
      args.references[m.params[i]] = a.text;
    args.values[m.params[i]] = parse_rvalue();
  }
  next();
  if (args.values.size() != m.params.size())
    fail("macro \"" + name + "\" takes " + std::to_string(m.params.size()) + " parameters, not " +
         std::to_string(args.values.size()));
  if (frames_.size() >= kMaxFrames) fail("macros nest deeper than " + std::to_string(kMaxFrames));
  Frame f;
  f.file = m.file;
  f.pos = m.body;
  f.is_macro = true;
  f.opens_scope = true;
  f.dir = m.dir;
  frames_.push_back(std::move(f));
  scopes_.push_back(std::move(args));
  ++macro_depth_;
}

void Parser::message_directive(const std::string& kind) {
  const SourceLocation where = here();
  std::string text;
  {
    DirectiveGuard guard(directive_guard_, frames_.size());
    text = string_expr();
  }
  if (kind == "error") throw SceneError(where, "#error: " + text);
  std::string line = text;
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  if (kind == "warning") scene_.messages.push_back(where.str() + ": warning: " + line);
  else if (!line.empty()) scene_.messages.push_back(where.str() + ": " + line);
}

void Parser::default_directive() {
  expect("{");
  auto t = std::make_shared<Texture>(*default_texture());
  while (!accept("}")) {
    const Token k = next();
    if (k.is_word("texture")) {
      *t = *texture_block();  // it starts from the current default
    } else if (k.is_word("pigment")) {
      t->pigment = pigment_block();
    } else if (k.is_word("finish")) {
      expect("{");
      finish_block(t->finish);
    } else if (k.is_word("normal")) {
      t->normal = normal_block();
    } else {
      fail_at(k, "#default takes texture, pigment, finish or normal, not " + k.describe());
    }
  }
  default_texture_ = t;
}

Value Parser::parse_rvalue() {
  const Token t = peek();
  if (t.kind == TokenKind::Identifier) {
    const std::string& w = t.text;
    Value v;
    if (is_object_keyword(w)) {
      v.type = Value::Type::Object;
      v.object = object_item();
      return v;
    }
    if (w == "texture") {
      next();
      v.type = Value::Type::Texture;
      v.texture = texture_block();
      if (raw_peek().is_word("texture")) {
        // Layered: each further texture lies on top of the ones before it.
        auto layered = std::make_shared<Texture>();
        layered->where = v.texture->where;
        add_layer(*layered, v.texture);
        while (raw_peek().is_word("texture")) {
          next();
          add_layer(*layered, texture_block());
        }
        v.texture = layered;
      }
      return v;
    }
    if (w == "pigment") {
      next();
      v.type = Value::Type::Pigment;
      v.pigment = pigment_block();
      return v;
    }
    if (w == "finish") {
      next();
      expect("{");
      auto f = std::make_shared<Finish>(default_texture()->finish);
      finish_block(*f);
      v.type = Value::Type::Finish;
      v.finish = f;
      return v;
    }
    if (w == "normal") {
      next();
      v.type = Value::Type::Normal;
      v.normal = normal_block();
      return v;
    }
    if (w == "interior") {
      next();
      v.type = Value::Type::Interior;
      v.interior = std::make_shared<Interior>(interior_block());
      return v;
    }
    if (w == "material") {
      next();
      Object holder;
      material_block(holder);
      auto m = std::make_shared<Material>();
      m->texture = holder.texture;
      m->interior = holder.interior;
      v.type = Value::Type::Material;
      v.material = m;
      return v;
    }
    if (w == "camera") {
      next();
      v.type = Value::Type::Camera;
      v.camera = std::make_shared<Camera>(camera_block());
      return v;
    }
    if (w == "light_source") {
      next();
      v.type = Value::Type::Light;
      v.light = light_block();
      return v;
    }
    if (w == "transform") {
      next();
      v.type = Value::Type::Transform;
      v.transform = transform_block();
      return v;
    }
    if (w == "array") return array_value();
    if (w == "color_map" || w == "colour_map") {
      next();
      v.type = Value::Type::ColorMap;
      v.color_map = color_map_block();
      return v;
    }
    if (w == "sky_sphere") {
      next();
      v.type = Value::Type::SkySphere;
      v.sky_sphere = std::make_shared<SkySphere>(sky_sphere_block());
      return v;
    }
    if (w == "function") return function_value();
    static const char* later[] = {"spline", "pigment_map", "normal_map",
                                  "texture_map", "slope_map", "density", "media", "fog", "rainbow",
                                  "density_map", "material_map", "isosurface"};
    for (const char* k : later)
      if (w == k) unsupported(std::string(k) + " as an identifier's value");
  }
  return expression();
}

}  // namespace glint::pov
