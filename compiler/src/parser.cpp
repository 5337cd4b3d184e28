#include "glint/compiler/parser.hpp"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace glint {
namespace {

// Thrown inside the parser only, caught at the nearest recovery point.
struct SyntaxError {};

class Parser {
 public:
  Parser(std::string_view file, std::vector<Token> tokens, DiagnosticSink& sink)
      : file_(file), toks_(std::move(tokens)), sink_(sink), errors_at_start_(sink.error_count()) {}

  ast::File run() {
    ast::File out;
    out.name = std::string(file_);
    while (!at(TokenKind::end_of_file)) {
      if (too_many_errors()) break;
      try {
        if (at_word("import")) {
          out.imports.push_back(parse_import());
        } else if (at_word("material") || at_word("abstract")) {
          out.materials.push_back(parse_material());
        } else {
          error_here("expected 'material' or 'import' at top level");
        }
      } catch (const SyntaxError&) {
        recover_top_level();
      }
    }
    return out;
  }

 private:
  const Token& peek(size_t ahead = 0) const {
    size_t i = std::min(pos_ + ahead, toks_.size() - 1);
    return toks_[i];
  }
  bool at(TokenKind k) const { return peek().kind == k; }
  bool at_word(std::string_view w) const { return at(TokenKind::identifier) && peek().text == w; }
  SourceLocation loc_of(const Token& t) const { return {std::string(file_), t.line, t.column}; }
  const Token& take() {
    const Token& t = toks_[pos_];
    if (pos_ + 1 < toks_.size()) ++pos_;
    return t;
  }

  bool too_many_errors() {
    if (sink_.error_count() - errors_at_start_ < kMaxErrors) return false;
    if (!gave_up_) {
      gave_up_ = true;
      sink_.error(DiagCode::too_many_errors, loc_of(peek()), "too many errors; giving up on this file");
    }
    return true;
  }

  [[noreturn]] void error_here(const std::string& what) {
    const Token& t = peek();
    std::string got = t.kind == TokenKind::identifier ? fmt::format("'{}'", t.text)
                      : t.kind == TokenKind::number   ? fmt::format("number {}", t.text)
                                                      : token_kind_name(t.kind);
    if (!gave_up_) sink_.error(DiagCode::syntax, loc_of(t), fmt::format("{}, got {}", what, got));
    throw SyntaxError{};
  }

  const Token& expect(TokenKind k, std::string_view context) {
    if (!at(k)) error_here(fmt::format("expected {} {}", token_kind_name(k), context));
    return take();
  }
  const Token& expect_identifier(std::string_view context) {
    if (!at(TokenKind::identifier)) error_here(fmt::format("expected a name {}", context));
    return take();
  }

  ast::Import parse_import() {
    const Token& kw = take();
    ast::Import imp;
    imp.loc = loc_of(kw);
    const Token& path = expect(TokenKind::string, "after 'import'");
    imp.path = path.text;
    imp.loc = loc_of(path);
    expect(TokenKind::semicolon, "after the import path");
    return imp;
  }

  ast::Material parse_material() {
    ast::Material m;
    if (at_word("abstract")) {
      take();
      m.is_abstract = true;
      if (!at_word("material")) error_here("expected 'material' after 'abstract'");
    }
    take();  // 'material'
    const Token& name = expect_identifier("after 'material'");
    m.name = name.text;
    m.loc = loc_of(name);
    if (at(TokenKind::colon)) {
      take();
      const Token& base = expect_identifier("of the base material after ':'");
      m.base = base.text;
      m.base_loc = loc_of(base);
    }
    expect(TokenKind::lbrace, "to open the material body");
    while (!at(TokenKind::rbrace)) {
      if (at(TokenKind::end_of_file)) error_here("expected '}' to close material '" + m.name + "'");
      if (too_many_errors()) throw SyntaxError{};
      try {
        if (at_word("param"))
          m.params.push_back(parse_param());
        else
          m.blocks.push_back(parse_block());
      } catch (const SyntaxError&) {
        recover_in_body();
      }
    }
    take();  // '}'
    return m;
  }

  ast::Param parse_param() {
    take();  // 'param'
    ast::Param p;
    const Token& name = expect_identifier("for the parameter");
    p.name = name.text;
    p.loc = loc_of(name);
    expect(TokenKind::colon, "after the parameter name");
    const Token& type = expect_identifier("for the parameter type ('float' or 'color')");
    p.type = type.text;
    p.type_loc = loc_of(type);
    expect(TokenKind::equals, "before the parameter's default value");
    p.default_value = parse_expr();
    if (at_word("in")) {
      take();
      expect(TokenKind::lbracket, "to open the parameter range");
      p.range_min = parse_expr();
      expect(TokenKind::comma, "between the range bounds");
      p.range_max = parse_expr();
      expect(TokenKind::rbracket, "to close the parameter range");
    }
    if (at_word("from")) {
      take();
      p.source = parse_expr();
    }
    expect(TokenKind::semicolon, "after the parameter declaration");
    return p;
  }

  ast::Block parse_block() {
    ast::Block b;
    const Token& name = expect_identifier("for a term block (ambient, diffuse, specular, emissive, reflect) or 'param'");
    b.name = name.text;
    b.loc = loc_of(name);
    expect(TokenKind::lbrace, "after the block name");
    while (!at(TokenKind::rbrace)) {
      if (at(TokenKind::end_of_file)) error_here("expected '}' to close block '" + b.name + "'");
      if (too_many_errors()) throw SyntaxError{};
      try {
        ast::Property p;
        const Token& pn = expect_identifier("for a property");
        p.name = pn.text;
        p.loc = loc_of(pn);
        expect(TokenKind::colon, "after the property name");
        p.value = parse_expr();
        expect(TokenKind::semicolon, "after the property value");
        b.properties.push_back(std::move(p));
      } catch (const SyntaxError&) {
        recover_statement();
      }
    }
    take();  // '}'
    return b;
  }

  ast::Expr parse_expr() {
    // Values nest only a few levels (box(vec3(...), ...)); a deep nest is
    // garbage, and unbounded recursion would overflow the stack.
    struct DepthGuard {
      int& d;
      explicit DepthGuard(int& depth) : d(++depth) {}
      ~DepthGuard() { --d; }
    } guard(depth_);
    if (depth_ > kMaxDepth) error_here(fmt::format("values nested deeper than {} levels", kMaxDepth));
    ast::Expr lhs = parse_primary();
    if (at(TokenKind::star)) {
      const Token& star = take();
      ast::Expr prod;
      prod.kind = ast::ExprKind::product;
      prod.loc = loc_of(star);
      prod.args.push_back(std::move(lhs));
      prod.args.push_back(parse_primary());
      prod.loc = prod.args[0].loc;
      return prod;
    }
    return lhs;
  }

  ast::Expr parse_primary() {
    ast::Expr e;
    const Token& t = peek();
    e.loc = loc_of(t);
    switch (t.kind) {
      case TokenKind::number: {
        e.kind = ast::ExprKind::number;
        e.number = std::strtod(t.text.c_str(), nullptr);
        e.text = t.text;
        take();
        return e;
      }
      case TokenKind::string:
        e.kind = ast::ExprKind::string;
        e.text = t.text;
        take();
        return e;
      case TokenKind::hex_color: {
        e.kind = ast::ExprKind::hex_color;
        e.text = t.text;
        for (int i = 0; i < 3; ++i) {
          ast::Expr c;
          c.kind = ast::ExprKind::number;
          c.loc = e.loc;
          c.number = static_cast<double>(std::strtol(t.text.substr(size_t(i) * 2, 2).c_str(), nullptr, 16)) / 255.0;
          e.args.push_back(c);
        }
        take();
        return e;
      }
      case TokenKind::identifier: {
        e.kind = ast::ExprKind::identifier;
        e.text = t.text;
        take();
        if (at(TokenKind::lparen)) {
          e.kind = ast::ExprKind::call;
          take();
          if (!at(TokenKind::rparen)) {
            e.args.push_back(parse_expr());
            while (at(TokenKind::comma)) {
              take();
              e.args.push_back(parse_expr());
            }
          }
          expect(TokenKind::rparen, fmt::format("to close the arguments of '{}'", e.text));
        }
        return e;
      }
      default:
        error_here("expected a value (number, \"string\", #rrggbb, name or call)");
    }
  }

  // Skip to the end of the current statement: past ';', or up to '}'.
  void recover_statement() {
    int depth = 0;
    while (!at(TokenKind::end_of_file)) {
      if (at(TokenKind::lparen) || at(TokenKind::lbracket)) ++depth;
      if ((at(TokenKind::rparen) || at(TokenKind::rbracket)) && depth > 0) --depth;
      if (depth == 0 && at(TokenKind::semicolon)) { take(); return; }
      if (at(TokenKind::rbrace)) return;
      take();
    }
  }

  // Inside a material body: skip a statement or a whole nested block.
  void recover_in_body() {
    while (!at(TokenKind::end_of_file)) {
      if (at(TokenKind::semicolon)) { take(); return; }
      if (at(TokenKind::rbrace)) return;
      if (at(TokenKind::lbrace)) { skip_braces(); return; }
      take();
    }
  }

  void skip_braces() {
    int depth = 0;
    while (!at(TokenKind::end_of_file)) {
      if (at(TokenKind::lbrace)) ++depth;
      if (at(TokenKind::rbrace) && --depth == 0) { take(); return; }
      take();
    }
  }

  void recover_top_level() {
    int depth = 0;
    while (!at(TokenKind::end_of_file)) {
      if (depth == 0 && (at_word("material") || at_word("abstract") || at_word("import"))) return;
      if (at(TokenKind::lbrace)) ++depth;
      if (at(TokenKind::rbrace) && depth > 0) --depth;
      take();
    }
  }

  static constexpr size_t kMaxErrors = 50;
  static constexpr int kMaxDepth = 32;
  int depth_ = 0;
  std::string_view file_;
  std::vector<Token> toks_;
  DiagnosticSink& sink_;
  size_t errors_at_start_;  // the cap is per file, not per run
  size_t pos_ = 0;
  bool gave_up_ = false;
};

}  // namespace

ast::File parse_file(std::string_view file, std::string_view source, DiagnosticSink& sink) {
  // NUL bytes never occur in text: call it binary once instead of reporting
  // every byte.
  if (source.find('\0') != std::string_view::npos) {
    sink.error(DiagCode::binary_input, {std::string(file), 0, 0},
               "file looks binary (contains NUL bytes); expected .glint material source");
    ast::File f;
    f.name = std::string(file);
    return f;
  }
  size_t before = sink.error_count();
  auto tokens = lex(file, source, sink);
  ast::File result = Parser(file, std::move(tokens), sink).run();
  if (result.materials.empty() && result.imports.empty() && sink.error_count() == before)
    sink.error(DiagCode::empty_file, {std::string(file), 1, 1},
               "empty file: no material or import is defined");
  return result;
}

}  // namespace glint
