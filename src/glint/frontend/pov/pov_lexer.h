// Tokens of POV-Ray's scene description language (docs/povray_import.md, "Tokens"). A file is
// split into tokens once, up front: loops and macros then replay a range of the token list
// instead of re-reading text.
#pragma once

#include "glint/contract/document.h"

#include <memory>
#include <string>
#include <vector>

namespace glint::pov {

enum class TokenKind {
  Number,      // 1, 2.5, .5e-3
  String,      // "text", escapes resolved
  Identifier,  // keywords and user identifiers alike; the parser tells them apart
  Directive,   // #declare, # if, ... (text is the word after '#')
  Symbol,      // { } ( ) [ ] < > , ; = + - * / ? : ! . & | <= >= !=
  End,         // end of the file
};

struct Token {
  TokenKind kind = TokenKind::End;
  std::string text;
  double number = 0;
  int line = 0;

  bool is(const char* symbol) const { return kind == TokenKind::Symbol && text == symbol; }
  bool is_word(const char* word) const { return kind == TokenKind::Identifier && text == word; }
  std::string describe() const;  // for error messages: `"{"`, `identifier Foo`, `end of file`
};

// One file's tokens; `file` is the name errors give.
struct TokenFile {
  std::string file;
  std::vector<Token> tokens;  // always ends with an End token
};

// Throws SceneError at the line of an unterminated comment or string, or a character POV-Ray
// does not know.
std::shared_ptr<const TokenFile> tokenize(const std::string& text, const std::string& file);

}  // namespace glint::pov
