// POV-Ray's file I/O directives (docs/povray_import.md, "Language"): #fopen, #write, #read,
// #fclose. A scene's writes are kept in memory, for its own #read and #include of them later in
// the same parse, and never reach the disk: rendering a scene must not write files it names (a
// scene from elsewhere could otherwise overwrite any file the user can). Reads of files the scene
// did not write come from disk, found and checked as includes are.
#include "glint/contract/files.h"
#include "glint/frontend/pov/pov_parser.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>

namespace glint::pov {

namespace {

// A float as POV-Ray writes one: a signed literal that reads back to the same double.
std::string float_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// The next literal of a #read data file at pos: a string, a float or a vector; nullopt at its end.
std::optional<Value> read_literal(const std::string& text, size_t& pos, std::string& error) {
  auto skip = [&] {
    while (pos < text.size() && (std::isspace(static_cast<unsigned char>(text[pos])) || text[pos] == ',')) ++pos;
  };
  auto number = [&]() -> std::optional<double> {
    skip();
    const char* start = text.c_str() + pos;
    char* end = nullptr;
    const double v = std::strtod(start, &end);
    if (end == start) return std::nullopt;
    pos += size_t(end - start);
    return v;
  };
  skip();
  if (pos >= text.size()) return std::nullopt;
  if (text[pos] == '"') {
    std::string s;
    for (++pos; pos < text.size() && text[pos] != '"'; ++pos) {
      if (text[pos] == '\\' && pos + 1 < text.size()) {
        const char e = text[++pos];
        s += e == 'n' ? '\n' : e == 't' ? '\t' : e;
      } else {
        s += text[pos];
      }
    }
    if (pos >= text.size()) {
      error = "a string that never ends";
      return std::nullopt;
    }
    ++pos;
    return Value::string(s);
  }
  if (text[pos] == '<') {
    ++pos;
    std::vector<double> v;
    for (;;) {
      skip();
      if (pos < text.size() && text[pos] == '>') break;
      const auto x = number();
      if (!x || v.size() == 5) {
        error = "a vector that is not 2 to 5 numbers in < >";
        return std::nullopt;
      }
      v.push_back(*x);
    }
    ++pos;
    if (v.size() < 2) {
      error = "a vector of fewer than 2 numbers";
      return std::nullopt;
    }
    return Value::vector(v);
  }
  if (const auto x = number()) return Value::number(*x);
  error = text.substr(pos, 20);
  error.insert(0, 1, '"');
  error += "\", which is not a string, float or vector literal";
  return std::nullopt;
}

}  // namespace

void Parser::file_directive(const std::string& d) {
  const SourceLocation where = here();
  DirectiveGuard guard(directive_guard_, frames_.size());
  if (d == "fopen") {
    const std::string handle = expect_identifier();
    const std::string name = string_expr();
    const Token mode = next();
    OpenFile f;
    f.name = name;
    if (mode.is_word("write") || mode.is_word("append")) {
      if (mode.is_word("write") || !written_.count(name)) written_[name].clear();
      scene_.messages.push_back(where.str() + ": warning: #fopen \"" + name + "\" " + mode.text +
                                ": glint keeps what a scene writes in memory, for its own #read and #include; "
                                "no file is written");
    } else if (mode.is_word("read")) {
      f.reading = true;
      if (const auto w = written_.find(name); w != written_.end()) {
        f.text = w->second;
      } else {
        const std::filesystem::path found = find_file(name);
        if (found.empty()) throw SceneError(where, "cannot find \"" + name + "\" to #read beside the scene or in the include folders");
        if (const std::string problem = read_scope_problem(found); !problem.empty())
          throw SceneError(where, "cannot #read \"" + name + "\": " + problem);
        try {
          f.text = read_whole_file(found, kMaxSceneTextBytes);
        } catch (const std::exception& e) {
          throw SceneError(where, e.what());
        }
        scene_.inputs.push_back(found);
      }
    } else {
      fail_at(mode, "#fopen needs read, write or append, found " + mode.describe());
    }
    open_files_[handle] = std::move(f);
    scopes_.front().values[handle] = Value::string(name);  // defined() tells an open file
    return;
  }
  if (d == "fclose") {
    const std::string handle = expect_identifier();
    open_files_.erase(handle);
    scopes_.front().values.erase(handle);
    return;
  }
  expect("(");
  const Token h = next();
  const auto it = open_files_.find(h.text);
  if (h.kind != TokenKind::Identifier || it == open_files_.end())
    fail_at(h, "#" + d + " needs a file opened by #fopen, found " + h.describe());
  OpenFile& f = it->second;
  if (d == "write") {
    if (f.reading) fail_at(h, "#write to \"" + f.name + "\", which was opened for reading");
    std::string& out = written_[f.name];
    while (!peek().is(")")) {  // the commas may be left out, as elsewhere in POV-Ray's syntax
      accept(",");
      const Token& k = peek();
      if (k.kind == TokenKind::Identifier && (k.text.rfind("uint", 0) == 0 || k.text.rfind("sint", 0) == 0))
        unsupported("binary #write (" + k.text + ")");
      const Value v = expression();
      if (v.type == Value::Type::String) {
        out += v.s;
      } else if (v.type == Value::Type::Float) {
        out += float_text(v.f);
      } else if (v.type == Value::Type::Vector || v.type == Value::Type::Color) {
        out += "<";
        for (size_t i = 0; i < v.v.size(); ++i) {
          if (i) out += ',';
          out += float_text(v.v[i]);
        }
        out += ">";
      } else {
        fail(std::string("#write takes strings, floats and vectors, not a ") + type_name(v.type));
      }
    }
    if (out.size() > kMaxSceneTextBytes)
      throw SceneError(where, "#write: \"" + f.name + "\" grows past " + std::to_string(kMaxSceneTextBytes >> 20) +
                                  " MiB, the most glint keeps of a file a scene writes");
    expect(")");
    return;
  }
  // #read: each identifier takes the next literal; past the end the file closes and its handle
  // is undefined, which is how scenes find the end (#while (defined(F))).
  if (!f.reading) fail_at(h, "#read from \"" + f.name + "\", which was opened for writing");
  const std::string handle = h.text;
  while (!peek().is(")")) {
    accept(",");
    const std::string name = expect_identifier();
    std::string error;
    const auto v = read_literal(f.text, f.pos, error);
    if (!error.empty()) throw SceneError(where, "#read of \"" + f.name + "\": " + error);
    if (!v) {
      open_files_.erase(handle);
      scopes_.front().values.erase(handle);
      while (!peek().is(")")) accept(","), expect_identifier();
      break;
    }
    auto scope = scopes_.rbegin();
    while (scope != scopes_.rend() && !scope->values.count(name)) ++scope;
    (scope == scopes_.rend() ? scopes_.front() : *scope).values[name] = *v;
  }
  expect(")");
}

}  // namespace glint::pov
