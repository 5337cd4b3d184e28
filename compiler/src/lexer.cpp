#include "glint/compiler/lexer.hpp"

#include <optional>
#include <utility>

#include <fmt/format.h>

namespace glint {

const char* token_kind_name(TokenKind kind) {
  switch (kind) {
    case TokenKind::identifier: return "identifier";
    case TokenKind::number: return "number";
    case TokenKind::string: return "string";
    case TokenKind::hex_color: return "hex colour";
    case TokenKind::lbrace: return "'{'";
    case TokenKind::rbrace: return "'}'";
    case TokenKind::lparen: return "'('";
    case TokenKind::rparen: return "')'";
    case TokenKind::lbracket: return "'['";
    case TokenKind::rbracket: return "']'";
    case TokenKind::colon: return "':'";
    case TokenKind::semicolon: return "';'";
    case TokenKind::comma: return "','";
    case TokenKind::star: return "'*'";
    case TokenKind::equals: return "'='";
    case TokenKind::end_of_file: return "end of file";
  }
  return "token";
}

namespace {

bool is_ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_hex(char c) { return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }

// Well-formed UTF-8: lead byte, then the right number of continuation bytes
// (overlong two-byte forms rejected).
bool valid_utf8(std::string_view s) {
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    size_t extra;
    if (c < 0x80) extra = 0;
    else if (c >= 0xc2 && c < 0xe0) extra = 1;
    else if (c >= 0xe0 && c < 0xf0) extra = 2;
    else if (c >= 0xf0 && c < 0xf5) extra = 3;
    else return false;
    if (i + extra >= s.size() && extra > 0) return false;  // truncated sequence
    for (size_t k = 1; k <= extra; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return false;
    i += extra + 1;
  }
  return true;
}

// The code point that starts `s` and its length in bytes, when `s` starts
// with a well-formed multi-byte UTF-8 sequence (no overlongs, no surrogates).
std::optional<std::pair<uint32_t, size_t>> decode_utf8(std::string_view s) {
  if (s.empty()) return std::nullopt;
  const unsigned char c = static_cast<unsigned char>(s[0]);
  size_t extra;
  uint32_t cp;
  if (c >= 0xc2 && c < 0xe0) extra = 1, cp = c & 0x1f;
  else if (c >= 0xe0 && c < 0xf0) extra = 2, cp = c & 0x0f;
  else if (c >= 0xf0 && c < 0xf5) extra = 3, cp = c & 0x07;
  else return std::nullopt;
  if (s.size() <= extra) return std::nullopt;
  for (size_t k = 1; k <= extra; ++k) {
    const unsigned char d = static_cast<unsigned char>(s[k]);
    if ((d & 0xc0) != 0x80) return std::nullopt;
    cp = (cp << 6) | (d & 0x3f);
  }
  if ((extra == 2 && cp < 0x800) || (extra == 3 && (cp < 0x10000 || cp > 0x10ffff)) ||
      (cp >= 0xd800 && cp < 0xe000))
    return std::nullopt;
  return std::pair{cp, extra + 1};
}

class Lexer {
 public:
  Lexer(std::string_view file, std::string_view src, DiagnosticSink& sink)
      : file_(file), src_(src), sink_(sink) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    size_t stray_run_errors = 0;
    // Editors write a UTF-8 byte-order mark at the start of a file: skip it
    // (columns unchanged). Anywhere else it is a stray character.
    if (src_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
    while (true) {
      skip_space_and_comments();
      if (pos_ >= src_.size()) break;
      uint32_t line = line_, col = col_;
      char c = src_[pos_];
      auto single = [&](TokenKind k) {
        advance();
        out.push_back({k, std::string(1, c), line, col});
      };
      switch (c) {
        case '{': single(TokenKind::lbrace); continue;
        case '}': single(TokenKind::rbrace); continue;
        case '(': single(TokenKind::lparen); continue;
        case ')': single(TokenKind::rparen); continue;
        case '[': single(TokenKind::lbracket); continue;
        case ']': single(TokenKind::rbracket); continue;
        case ':': single(TokenKind::colon); continue;
        case ';': single(TokenKind::semicolon); continue;
        case ',': single(TokenKind::comma); continue;
        case '*': single(TokenKind::star); continue;
        case '=': single(TokenKind::equals); continue;
        case '"': lex_string(out, line, col); continue;
        case '#': lex_hex(out, line, col); continue;
        default: break;
      }
      if (is_ident_start(c)) {
        size_t start = pos_;
        while (pos_ < src_.size() && (is_ident_start(src_[pos_]) || is_digit(src_[pos_]))) advance();
        out.push_back({TokenKind::identifier, std::string(src_.substr(start, pos_ - start)), line, col});
        continue;
      }
      if (is_digit(c) || c == '-' || c == '+' || c == '.') {
        lex_number(out, line, col);
        continue;
      }
      // A run of stray bytes is one error: binary garbage should not produce
      // one message per byte.
      size_t start = pos_;
      advance();  // always progress: a lone '/' is a token start but no token
      while (pos_ < src_.size() && !is_token_start(src_[pos_])) advance();
      if (stray_run_errors++ < 16) {
        unsigned char b = static_cast<unsigned char>(src_[start]);
        std::string shown = (b >= 0x21 && b < 0x7f) ? fmt::format("'{}'", static_cast<char>(b))
                                                     : fmt::format("byte 0x{:02x}", b);
        // A well-formed non-ASCII character is named as one (U+6750 '材'),
        // not by its first byte; names are ASCII.
        std::string hint;
        if (auto cp = decode_utf8(src_.substr(start))) {
          shown = fmt::format("U+{:04X} '{}'", cp->first, src_.substr(start, cp->second));
          hint = "; names are ASCII letters, digits and '_'";
        }
        report(DiagCode::stray_character, {std::string(file_), line, col},
                    fmt::format("stray character {} in material source{}", shown, hint));
      }
    }
    out.push_back({TokenKind::end_of_file, "", line_, col_});
    return out;
  }

 private:
  static bool is_token_start(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '/' || is_ident_start(c) ||
           is_digit(c) || std::string_view("{}()[]:;,*=\"#-+.").find(c) != std::string_view::npos;
  }

  // Every lexer error goes through here: at most kMaxErrors per file, so
  // megabytes of garbage cannot flood the output.
  void report(DiagCode code, SourceLocation loc, std::string message) {
    if (errors_ == kMaxErrors)
      sink_.error(DiagCode::too_many_errors, loc, "too many errors; giving up on this file");
    if (errors_++ >= kMaxErrors) return;
    sink_.error(code, std::move(loc), std::move(message));
  }

  void advance() {
    if (src_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else if ((static_cast<unsigned char>(src_[pos_]) & 0xc0) != 0x80) {
      ++col_;  // columns count characters: UTF-8 continuation bytes add none
    }
    ++pos_;
  }

  void skip_space_and_comments() {
    while (pos_ < src_.size()) {
      char c = src_[pos_];
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
        advance();
      } else if (c == '/' && pos_ + 1 < src_.size() && src_[pos_ + 1] == '/') {
        while (pos_ < src_.size() && src_[pos_] != '\n') advance();
      } else if (c == '/' && pos_ + 1 < src_.size() && src_[pos_ + 1] == '*') {
        uint32_t line = line_, col = col_;
        advance();
        advance();
        bool closed = false;
        while (pos_ < src_.size()) {
          if (src_[pos_] == '*' && pos_ + 1 < src_.size() && src_[pos_ + 1] == '/') {
            advance();
            advance();
            closed = true;
            break;
          }
          advance();
        }
        if (!closed)
          report(DiagCode::unterminated_comment, {std::string(file_), line, col},
                      "unterminated block comment: '/*' has no matching '*/'");
      } else {
        return;
      }
    }
  }

  void lex_string(std::vector<Token>& out, uint32_t line, uint32_t col) {
    advance();  // opening quote
    std::string value;
    while (pos_ < src_.size() && src_[pos_] != '"' && src_[pos_] != '\n') {
      if (src_[pos_] == '\\' && pos_ + 1 < src_.size() &&
          (src_[pos_ + 1] == '"' || src_[pos_ + 1] == '\\')) {
        advance();
      }
      value.push_back(src_[pos_]);
      advance();
    }
    if (!valid_utf8(value)) {
      report(DiagCode::bad_string, {std::string(file_), line, col},
                  "string is not valid UTF-8; names must be UTF-8 text");
      value = "?";
    }
    if (pos_ >= src_.size() || src_[pos_] == '\n') {
      report(DiagCode::unterminated_string, {std::string(file_), line, col},
                  "unterminated string: missing closing '\"' before end of line");
    } else {
      advance();  // closing quote
    }
    out.push_back({TokenKind::string, std::move(value), line, col});
  }

  void lex_hex(std::vector<Token>& out, uint32_t line, uint32_t col) {
    advance();  // '#'
    size_t start = pos_;
    while (pos_ < src_.size() && (is_hex(src_[pos_]) || is_ident_start(src_[pos_]))) advance();
    std::string digits(src_.substr(start, pos_ - start));
    bool ok = digits.size() == 6;
    for (char d : digits) ok = ok && is_hex(d);
    if (!ok) {
      report(DiagCode::bad_hex_color, {std::string(file_), line, col},
                  fmt::format("invalid hex colour '#{}': expected exactly six hex digits, as in #rrggbb",
                              digits));
      digits = "000000";
    }
    out.push_back({TokenKind::hex_color, std::move(digits), line, col});
  }

  void lex_number(std::vector<Token>& out, uint32_t line, uint32_t col) {
    size_t start = pos_;
    if (src_[pos_] == '-' || src_[pos_] == '+') advance();
    bool digits = false;
    while (pos_ < src_.size() && is_digit(src_[pos_])) { advance(); digits = true; }
    if (pos_ < src_.size() && src_[pos_] == '.') {
      advance();
      while (pos_ < src_.size() && is_digit(src_[pos_])) { advance(); digits = true; }
    }
    if (digits && pos_ < src_.size() && (src_[pos_] == 'e' || src_[pos_] == 'E')) {
      size_t save = pos_;
      uint32_t save_line = line_, save_col = col_;
      advance();
      if (pos_ < src_.size() && (src_[pos_] == '-' || src_[pos_] == '+')) advance();
      bool exp_digits = false;
      while (pos_ < src_.size() && is_digit(src_[pos_])) { advance(); exp_digits = true; }
      if (!exp_digits) { pos_ = save; line_ = save_line; col_ = save_col; }
    }
    std::string spelling(src_.substr(start, pos_ - start));
    if (!digits) {
      report(DiagCode::bad_number, {std::string(file_), line, col},
                  fmt::format("malformed number '{}'", spelling));
      spelling = "0";
    } else if (pos_ < src_.size() && is_ident_start(src_[pos_])) {
      // "1.5abc": report once and skip the tail.
      size_t tail = pos_;
      while (pos_ < src_.size() && (is_ident_start(src_[pos_]) || is_digit(src_[pos_]))) advance();
      report(DiagCode::bad_number, {std::string(file_), line, col},
                  fmt::format("malformed number '{}{}'", spelling, src_.substr(tail, pos_ - tail)));
    }
    out.push_back({TokenKind::number, std::move(spelling), line, col});
  }

  static constexpr size_t kMaxErrors = 50;
  size_t errors_ = 0;
  std::string_view file_;
  std::string_view src_;
  DiagnosticSink& sink_;
  size_t pos_ = 0;
  uint32_t line_ = 1;
  uint32_t col_ = 1;
};

}  // namespace

std::vector<Token> lex(std::string_view file, std::string_view source, DiagnosticSink& sink) {
  return Lexer(file, source, sink).run();
}

}  // namespace glint
