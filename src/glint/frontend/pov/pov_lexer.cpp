#include "glint/frontend/pov/pov_lexer.h"

#include <cctype>
#include <cstdlib>

namespace glint::pov {

std::string Token::describe() const {
  switch (kind) {
    case TokenKind::Number: return "number " + text;
    case TokenKind::String: return "string \"" + text + "\"";
    case TokenKind::Identifier: return "\"" + text + "\"";
    case TokenKind::Directive: return "#" + text;
    case TokenKind::Symbol: return "\"" + text + "\"";
    case TokenKind::End: return "end of file";
  }
  return text;
}

namespace {

bool is_ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

class Lexer {
 public:
  Lexer(const std::string& text, const std::string& file) : s_(text), file_(file) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    for (;;) {
      skip_space_and_comments();
      Token t;
      t.line = line_;
      if (i_ >= s_.size()) {
        out.push_back(t);
        return out;
      }
      const char c = s_[i_];
      if (is_digit(c) || (c == '.' && i_ + 1 < s_.size() && is_digit(s_[i_ + 1]))) {
        number(t);
      } else if (is_ident_start(c)) {
        t.kind = TokenKind::Identifier;
        t.text = word();
      } else if (c == '"') {
        string(t);
      } else if (c == '#') {
        ++i_;
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
        if (i_ >= s_.size() || !is_ident_start(s_[i_])) continue;  // a stray '#': POV-Ray reads past it
        t.kind = TokenKind::Directive;
        t.text = word();
      } else {
        symbol(t);
      }
      out.push_back(std::move(t));
    }
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw SceneError({file_, line_}, message); }

  void skip_space_and_comments() {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '\n') {
        ++line_;
        ++i_;
      } else if (std::isspace(static_cast<unsigned char>(c)) || c == '\x1a') {  // ^Z ends old DOS files
        ++i_;
      } else if (c == '/' && i_ + 1 < s_.size() && s_[i_ + 1] == '/') {
        while (i_ < s_.size() && s_[i_] != '\n') ++i_;
      } else if (c == '/' && i_ + 1 < s_.size() && s_[i_ + 1] == '*') {
        block_comment();
      } else {
        return;
      }
    }
  }

  // POV-Ray's block comments nest.
  void block_comment() {
    const int start = line_;
    int depth = 0;
    while (i_ < s_.size()) {
      if (s_.compare(i_, 2, "/*") == 0) {
        ++depth;
        i_ += 2;
      } else if (s_.compare(i_, 2, "*/") == 0) {
        i_ += 2;
        if (--depth == 0) return;
      } else {
        if (s_[i_] == '\n') ++line_;
        ++i_;
      }
    }
    throw SceneError({file_, start}, "this /* comment is never closed");
  }

  std::string word() {
    const size_t start = i_;
    while (i_ < s_.size() && is_ident_char(s_[i_])) ++i_;
    return s_.substr(start, i_ - start);
  }

  void number(Token& t) {
    const size_t start = i_;
    while (i_ < s_.size() && is_digit(s_[i_])) ++i_;
    if (i_ < s_.size() && s_[i_] == '.') {
      ++i_;
      while (i_ < s_.size() && is_digit(s_[i_])) ++i_;
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      size_t j = i_ + 1;
      if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
      if (j < s_.size() && is_digit(s_[j])) {
        i_ = j;
        while (i_ < s_.size() && is_digit(s_[i_])) ++i_;
      }
    }
    t.kind = TokenKind::Number;
    t.text = s_.substr(start, i_ - start);
    t.number = std::strtod(t.text.c_str(), nullptr);
  }

  void string(Token& t) {
    const int start = line_;
    ++i_;
    t.kind = TokenKind::String;
    while (i_ < s_.size() && s_[i_] != '"') {
      char c = s_[i_++];
      if (c == '\n') ++line_;
      if (c == '\\' && i_ < s_.size()) {
        const char e = s_[i_++];
        switch (e) {
          case 'n': c = '\n'; break;
          case 't': c = '\t'; break;
          case 'r': c = '\r'; break;
          case 'a': c = '\a'; break;
          case 'b': c = '\b'; break;
          case 'f': c = '\f'; break;
          case 'v': c = '\v'; break;
          case '0': c = '\0'; break;
          case '\\': case '"': case '\'': c = e; break;
          default:  // POV-Ray keeps an unknown escape as written (Windows paths)
            t.text += '\\';
            c = e;
        }
      }
      t.text += c;
    }
    if (i_ >= s_.size()) throw SceneError({file_, start}, "this string is never closed (a '\"' is missing)");
    ++i_;
  }

  void symbol(Token& t) {
    static const char* two[] = {"<=", ">=", "!="};
    for (const char* s : two) {
      if (s_.compare(i_, 2, s) == 0) {
        t.kind = TokenKind::Symbol;
        t.text = s;
        i_ += 2;
        return;
      }
    }
    const char c = s_[i_];
    static const std::string one = "{}()[]<>,;=+-*/?:!.&|";
    if (one.find(c) == std::string::npos) {
      const unsigned char u = static_cast<unsigned char>(c);
      fail(std::isprint(u) ? std::string("unexpected character '") + c + "'"
                           : "unexpected byte " + std::to_string(int(u)) + " (is this a POV-Ray scene?)");
    }
    t.kind = TokenKind::Symbol;
    t.text = std::string(1, c);
    ++i_;
  }

  const std::string& s_;
  std::string file_;
  size_t i_ = 0;
  int line_ = 1;
};

}  // namespace

std::shared_ptr<const TokenFile> tokenize(const std::string& text, const std::string& file) {
  auto out = std::make_shared<TokenFile>();
  out->file = file;
  out->tokens = Lexer(text, file).run();
  // Blocks and parentheses nest at most this deep in one file: the parser descends recursively.
  constexpr int kMaxNesting = 256;
  int depth = 0;
  for (const Token& t : out->tokens) {
    if (t.is("{") || t.is("(") || t.is("[")) ++depth;
    else if (t.is("}") || t.is(")") || t.is("]")) --depth;
    if (depth > kMaxNesting)
      throw SceneError({file, t.line}, "braces, parentheses and brackets nest more than " + std::to_string(kMaxNesting) +
                                           " deep");
  }
  return out;
}

}  // namespace glint::pov
