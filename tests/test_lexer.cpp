// Lexer: token kinds and positions, and its error counts. Each error's
// message and place is a case in tests/diagnostics (test_diagnostics).
#include <gtest/gtest.h>

#include <random>

#include "glint/compiler/lexer.hpp"
#include "support/test_support.hpp"

using namespace glint;
using glint::test::has_diagnostic;

namespace {
std::vector<Token> lex_ok(const std::string& src) {
  DiagnosticSink sink;
  auto toks = lex("t.glint", src, sink);
  EXPECT_FALSE(sink.has_errors()) << glint::test::dump(sink);
  return toks;
}
}  // namespace

TEST(Lexer, TokenKindsAndPositions) {
  auto t = lex_ok("material a : b {\n  diffuse { color: #ff8000; intensity: -1.5e2; }\n}");
  ASSERT_GE(t.size(), 16u);
  EXPECT_EQ(t[0].kind, TokenKind::identifier);
  EXPECT_EQ(t[0].text, "material");
  EXPECT_EQ(t[2].kind, TokenKind::colon);
  EXPECT_EQ(t[5].text, "diffuse");
  EXPECT_EQ(t[5].line, 2u);
  EXPECT_EQ(t[5].column, 3u);
  EXPECT_EQ(t[9].kind, TokenKind::hex_color);
  EXPECT_EQ(t[9].text, "ff8000");
  EXPECT_EQ(t[13].kind, TokenKind::number);
  EXPECT_EQ(t[13].text, "-1.5e2");
  EXPECT_EQ(t.back().kind, TokenKind::end_of_file);
}

TEST(Lexer, CommentsAreSkipped) {
  auto t = lex_ok("// line comment\n/* block\n comment */ material");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].text, "material");
  EXPECT_EQ(t[0].line, 3u);
  EXPECT_EQ(t[0].column, 13u);
}

TEST(Lexer, StringEscapes) {
  auto t = lex_ok(R"(import "a\"b.glint";)");
  EXPECT_EQ(t[1].kind, TokenKind::string);
  EXPECT_EQ(t[1].text, "a\"b.glint");
}

TEST(Lexer, NonAsciiByteIsReportedAsByte) {
  DiagnosticSink sink;
  lex("t.glint", "a \xff\xfe b", sink);
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::stray_character, "byte 0xff", 1, 3));
  EXPECT_EQ(sink.error_count(), 1u) << "a run of stray bytes is one error";
}

TEST(Lexer, ByteOrderMarkAtTheStartIsSkipped) {
  auto toks = lex_ok("\xEF\xBB\xBFmaterial a { }");
  ASSERT_GE(toks.size(), 2u);
  EXPECT_EQ(toks[0].kind, TokenKind::identifier);
  EXPECT_EQ(toks[0].text, "material");
  EXPECT_EQ(toks[0].line, 1u);
  EXPECT_EQ(toks[0].column, 1u) << "the mark takes no column";
}

TEST(Lexer, NonAsciiLetterIsNamedAsACharacter) {
  DiagnosticSink sink;
  lex("t.glint", "material \xE6\x9D\x90\xE6\x96\x99 { }", sink);  // 材料
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::stray_character,
                             "stray character U+6750 '\xE6\x9D\x90' in material source; names are ASCII", 1, 10))
      << glint::test::dump(sink);
  EXPECT_EQ(sink.error_count(), 1u) << "one run, one error";
}

TEST(Lexer, InvalidUtf8InString) {
  DiagnosticSink sink;
  auto t = lex("t.glint", "texture(\"alb\xe9" "do\")", sink);
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::bad_string, "not valid UTF-8", 1, 9)) << glint::test::dump(sink);
  lex("t.glint", "texture(\"alb\xc3\xa9" "do\")", sink);
  EXPECT_EQ(sink.error_count(), 1u) << "valid UTF-8 is fine";
}

TEST(Lexer, RandomBytesNeverCrashAndStayBounded) {
  std::mt19937 rng(1234);
  for (int round = 0; round < 200; ++round) {
    std::string junk(size_t(rng() % 2000), '\0');
    for (auto& c : junk) c = static_cast<char>(rng() & 0xff);
    DiagnosticSink sink;
    auto toks = lex("junk.glint", junk, sink);
    ASSERT_FALSE(toks.empty());
    EXPECT_EQ(toks.back().kind, TokenKind::end_of_file);
  }
}
