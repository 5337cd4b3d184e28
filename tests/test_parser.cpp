// Parser: tree shape, error recovery and the error caps. Each error's
// message and place is a case in tests/diagnostics (test_diagnostics).
#include <gtest/gtest.h>

#include <random>

#include "glint/compiler/parser.hpp"
#include "support/test_support.hpp"

using namespace glint;
using glint::test::dump;
using glint::test::has_diagnostic;

TEST(Parser, MaterialWithBaseParamsAndBlocks) {
  DiagnosticSink sink;
  auto f = parse_file("t.glint", R"(
import "base.glint";
abstract material a : b {
  param wear: float = 0.5 in [0, 1];
  diffuse { color: texture("albedo") * rgb(1, 0.5, 0.25); intensity: wear; }
  reflect { correction: box(vec3(-1, 0, -1), vec3(1, 2, 1)); }
}
material c { emissive { color: #ffffff; } }
)", sink);
  ASSERT_FALSE(sink.has_errors()) << dump(sink);
  ASSERT_EQ(f.imports.size(), 1u);
  EXPECT_EQ(f.imports[0].path, "base.glint");
  ASSERT_EQ(f.materials.size(), 2u);
  const auto& a = f.materials[0];
  EXPECT_TRUE(a.is_abstract);
  EXPECT_EQ(a.base.value_or(""), "b");
  ASSERT_EQ(a.params.size(), 1u);
  EXPECT_EQ(a.params[0].type, "float");
  ASSERT_TRUE(a.params[0].range_max.has_value());
  EXPECT_DOUBLE_EQ(a.params[0].range_max->number, 1.0);
  ASSERT_EQ(a.blocks.size(), 2u);
  const auto& color = a.blocks[0].properties[0].value;
  EXPECT_EQ(color.kind, ast::ExprKind::product);
  EXPECT_EQ(color.args[0].text, "texture");
  EXPECT_EQ(color.args[1].args.size(), 3u);
  EXPECT_EQ(a.blocks[1].properties[0].value.args.size(), 2u);
  EXPECT_FALSE(f.materials[1].is_abstract);
  EXPECT_NEAR(f.materials[1].blocks[0].properties[0].value.args[0].number, 1.0, 1e-12);
}

TEST(Parser, RecoversAndReportsSeveralErrors) {
  DiagnosticSink sink;
  auto f = parse_file("t.glint", R"(material a {
  diffuse { color: ; intensity: 1; }
  specular { power 3; }
}
material b { ambient { color: #000000; } }
)", sink);
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::syntax, "expected a value", 2, 20)) << dump(sink);
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::syntax, "expected ':' after the property name", 3, 20)) << dump(sink);
  ASSERT_EQ(f.materials.size(), 2u) << "material b must survive the errors in a";
  EXPECT_EQ(f.materials[1].name, "b");
  EXPECT_EQ(f.materials[0].blocks[0].properties.size(), 1u) << "intensity after the bad colour is kept";
}

TEST(Parser, NulBytesMeanBinary) {
  DiagnosticSink sink;
  std::string bin("\x7f" "ELF\x02\x01\x01\0\0\0", 10);
  parse_file("a.out", bin, sink);
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::binary_input, "looks binary"));
  EXPECT_EQ(sink.error_count(), 1u);
}

TEST(Parser, DeepNestingIsAnErrorNotAStackOverflow) {
  std::string src = "material m { diffuse { color: ";
  for (int i = 0; i < 20000; ++i) src += "f(";
  src += "1";
  for (int i = 0; i < 20000; ++i) src += ")";
  src += "; } }";
  DiagnosticSink sink;
  parse_file("deep.glint", src, sink);
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::syntax, "values nested deeper than 32 levels")) << dump(sink);
}

TEST(Parser, LexerErrorsAreCappedToo) {
  std::string src;
  for (int i = 0; i < 5000; ++i) src += "#12 ";
  DiagnosticSink sink;
  parse_file("hex.glint", src, sink);
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::too_many_errors, "too many errors"));
  EXPECT_LE(sink.error_count(), 110u);
}

TEST(Parser, ErrorCountIsCapped) {
  std::string src = "material a {\n";
  for (int i = 0; i < 500; ++i) src += "  diffuse { color ; }\n";
  src += "}\n";
  DiagnosticSink sink;
  parse_file("t.glint", src, sink);
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::too_many_errors, "too many errors"));
  EXPECT_LE(sink.error_count(), 52u);
}

TEST(Parser, RandomTokenSoupNeverCrashes) {
  const char* pieces[] = {"material", "abstract", "import", "param", "{", "}", "(", ")", "[", "]", ":", ";", ",",
                          "*", "=", "rgb", "texture", "\"s\"", "#ffffff", "1.5", "-2", "diffuse", "in", "box", "\n"};
  std::mt19937 rng(99);
  for (int round = 0; round < 300; ++round) {
    std::string src;
    int n = int(rng() % 120);
    for (int i = 0; i < n; ++i) src += std::string(pieces[rng() % std::size(pieces)]) + " ";
    DiagnosticSink sink;
    auto f = parse_file("soup.glint", src, sink);
    (void)f;
    SUCCEED();
  }
}
