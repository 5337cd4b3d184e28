// Lexer for the .glint material language (grammar in docs/language.md).
//
// Turns source bytes into tokens with 1-based line/column positions. It never
// throws: malformed input yields diagnostics and the lexer resynchronises, so
// binary garbage produces errors rather than crashes.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "glint/base/diagnostics.hpp"

namespace glint {

enum class TokenKind {
  identifier,
  number,
  string,     // value holds the unescaped contents
  hex_color,  // value holds the digits after '#'
  lbrace, rbrace, lparen, rparen, lbracket, rbracket,
  colon, semicolon, comma, star, equals,
  end_of_file,
};

const char* token_kind_name(TokenKind kind);

struct Token {
  TokenKind kind = TokenKind::end_of_file;
  std::string text;  // identifier, number spelling, string contents, hex digits
  uint32_t line = 0;
  uint32_t column = 0;
};

// Lexes `source` (named `file` in diagnostics). The result always ends with an
// end_of_file token.
std::vector<Token> lex(std::string_view file, std::string_view source, DiagnosticSink& sink);

}  // namespace glint
