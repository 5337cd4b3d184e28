// Semantic analysis: values, inheritance and imports resolve as documented,
// and the error behaviour beyond one message (counts, limits, roots). The
// errors' messages and places are cases in tests/diagnostics (test_diagnostics).
#include <gtest/gtest.h>

#include <map>
#include <random>

#include <fmt/format.h>

#include "glint/compiler/loader.hpp"
#include "glint/compiler/sema.hpp"
#include "support/test_support.hpp"

using namespace glint;
using glint::test::analyze_text;
using glint::test::dump;
using glint::test::has_diagnostic;
using glint::test::TempDir;

namespace {
Library analyze_files(const std::vector<std::string>& files, DiagnosticSink& sink, const std::string& root = "") {
  LoadOptions opts;
  opts.root = root;
  SourceSet set = load_sources(files, opts, sink);
  return analyze(set, sink);
}
}  // namespace

TEST(Sema, ResolvesValuesAndDefaults) {
  DiagnosticSink sink;
  auto lib = analyze_text(R"(material m {
  specular { color: #ff0000; }
  reflect { gloss: 0.25; correction: sphere; }
})", sink);
  ASSERT_FALSE(sink.has_errors()) << dump(sink);
  const Material* m = lib.find("m");
  ASSERT_NE(m, nullptr);
  EXPECT_TRUE(m->specular.present);
  EXPECT_EQ(m->specular.color.constant, glm::dvec3(1, 0, 0));
  EXPECT_EQ(m->specular.intensity.constant, 1.0);
  EXPECT_EQ(m->power.constant, kDefaultSpecularPower);
  EXPECT_EQ(m->model, SpecularModel::phong) << "phong is the documented default";
  EXPECT_FALSE(m->diffuse.present);
  EXPECT_EQ(m->reflection.reflectance.constant, 1.0);
  EXPECT_EQ(m->reflection.gloss.constant, 0.25);
  EXPECT_EQ(m->reflection.correction.kind, CorrectionKind::sphere);
  EXPECT_EQ(m->reflection.correction.depth_steps, 0);
  EXPECT_EQ(m->reflection.blur, BlurMode::gloss) << "gloss alone is the default blur";
  EXPECT_EQ(lib.build_names, std::vector<std::string>{"m"});
}

TEST(Sema, InheritanceOverridesPerProperty) {
  DiagnosticSink sink;
  auto lib = analyze_text(R"(abstract material base {
  param p: float = 0.5 in [0, 1];
  diffuse { color: #808080; intensity: p; }
  specular { power: 8; model: blinn; }
}
material child : base {
  diffuse { color: #ffffff; }
}
material grandchild : child {
  param p: float = 0.25 in [0, 1];
  specular { power: 32; }
})", sink);
  ASSERT_FALSE(sink.has_errors()) << dump(sink);
  const Material* c = lib.find("child");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->diffuse.color.constant, glm::dvec3(1.0));
  EXPECT_EQ(c->diffuse.intensity.param.value_or(""), "p") << "unchanged properties are inherited";
  EXPECT_EQ(c->model, SpecularModel::blinn);
  const Material* g = lib.find("grandchild");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->power.constant, 32.0);
  EXPECT_EQ(g->model, SpecularModel::blinn);
  ASSERT_NE(g->find_param("p"), nullptr);
  EXPECT_EQ(g->find_param("p")->default_value.x, 0.25) << "a child may override a parameter's default";
  EXPECT_EQ(lib.build_names, (std::vector<std::string>{"child", "grandchild"})) << "abstract bases are not built";
}

TEST(Sema, TextureTimesFactor) {
  DiagnosticSink sink;
  auto lib = analyze_text(R"(material m {
  param tint: color = #ffffff;
  diffuse { color: tint * texture("albedo"); }
  ambient { color: texture("ao"); }
})", sink);
  ASSERT_FALSE(sink.has_errors()) << dump(sink);
  const Material* m = lib.find("m");
  EXPECT_EQ(m->diffuse.color.texture.value_or(""), "albedo");
  EXPECT_EQ(m->diffuse.color.param.value_or(""), "tint");
  EXPECT_EQ(m->ambient.color.texture.value_or(""), "ao");
  EXPECT_EQ(m->ambient.color.constant, glm::dvec3(1.0));
}

// The scene assigns probes; a material that names one is told so, at the
// property.
TEST(Sema, AMaterialNamesNoProbe) {
  DiagnosticSink sink;
  analyze_text("material m {\n  reflect { probe: \"bathroom\"; }\n}", sink);
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::unknown_property, "the scene assigns each reflective draw its probe", 2, 13))
      << dump(sink);
}

TEST(Sema, ParametersTakeGltfValuesOfTheirType) {
  DiagnosticSink ok;
  const Library lib = analyze_text(
      "material m {\n  param base: color = #ffffff from gltf(\"base_color\");\n"
      "  param g: float = 0.5 in [0, 1] from gltf(\"gloss\");\n"
      "  diffuse { color: texture(gltf(\"base_color\")) * base; }\n  reflect { gloss: g; }\n}",
      ok);
  ASSERT_EQ(ok.error_count(), 0u) << dump(ok);
  const Material* m = lib.find("m");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->find_param("base")->gltf, "base_color");
  EXPECT_EQ(m->find_param("g")->gltf, "gloss");
  EXPECT_EQ(m->diffuse.color.texture, std::optional<std::string>("gltf:base_color"));

  DiagnosticSink wrong;
  analyze_text("material m {\n  param base: float = 1 from gltf(\"base_color\");\n  diffuse { intensity: base; }\n}",
               wrong);
  EXPECT_TRUE(has_diagnostic(wrong, DiagCode::wrong_type, "is a colour, but parameter 'base' is a float", 2, 35))
      << dump(wrong);
  DiagnosticSink unknown;
  analyze_text("material m {\n  param c: color = #ffffff from gltf(\"base_colour\");\n  diffuse { color: c; }\n}",
               unknown);
  EXPECT_TRUE(has_diagnostic(unknown, DiagCode::unknown_name, "did you mean 'base_color'?", 2, 38)) << dump(unknown);
  DiagnosticSink slot;
  analyze_text("material m {\n  diffuse { color: texture(gltf(\"normal\")); }\n}", slot);
  EXPECT_TRUE(has_diagnostic(slot, DiagCode::unknown_name, "no texture 'normal'", 2, 33)) << dump(slot);
  DiagnosticSink reserved;
  analyze_text("material m {\n  diffuse { color: texture(\"gltf:base_color\"); }\n}", reserved);
  EXPECT_TRUE(has_diagnostic(reserved, DiagCode::wrong_type, "are reserved", 2, 28)) << dump(reserved);
}

TEST(Sema, CorrectionKinds) {
  const std::pair<const char*, CorrectionKind> kinds[] = {{"none", CorrectionKind::none},
                                                          {"offset", CorrectionKind::offset},
                                                          {"sphere", CorrectionKind::sphere},
                                                          {"box", CorrectionKind::box},
                                                          {"depth", CorrectionKind::depth}};
  for (const auto& [text, kind] : kinds) {
    DiagnosticSink sink;
    auto lib = analyze_text(fmt::format("material m {{ reflect {{ correction: {}; }} }}", text), sink);
    ASSERT_FALSE(sink.has_errors()) << text << dump(sink);
    EXPECT_EQ(lib.find("m")->reflection.correction.kind, kind) << text;
    EXPECT_EQ(lib.find("m")->reflection.correction.depth_steps, kind == CorrectionKind::depth ? 4 : 0)
        << "depth means depth(4)";
  }
  for (int steps : {0, 1, 16}) {
    DiagnosticSink sink;
    auto lib = analyze_text(fmt::format("material m {{ reflect {{ correction: depth({}); }} }}", steps), sink);
    ASSERT_FALSE(sink.has_errors()) << dump(sink);
    EXPECT_EQ(lib.find("m")->reflection.correction.depth_steps, steps);
  }
}

TEST(Sema, BlurModes) {
  DiagnosticSink sink;
  auto lib = analyze_text("material m { reflect { gloss: 0.5; correction: box; blur: distance; } }\n"
                          "material n { reflect { gloss: 0.5; blur: gloss; } }", sink);
  ASSERT_FALSE(sink.has_errors()) << dump(sink);
  EXPECT_EQ(lib.find("m")->reflection.blur, BlurMode::distance);
  EXPECT_EQ(lib.find("n")->reflection.blur, BlurMode::gloss);
  DiagnosticSink bad;
  analyze_text("material m { reflect { blur: sharp; } }\n"
               "material n { reflect { gloss: 0.5; correction: offset; blur: distance; } }", bad);
  EXPECT_TRUE(has_diagnostic(bad, DiagCode::bad_enum, "'blur' must be gloss or distance, got 'sharp'")) << dump(bad);
  EXPECT_TRUE(has_diagnostic(bad, DiagCode::bad_enum, "needs a hit point: use correction sphere, box or depth (got offset)"))
      << dump(bad);
}

TEST(Sema, InheritedErrorReportedOnce) {
  DiagnosticSink sink;
  analyze_text("material a { reflect { gloss: 4; } }\nmaterial b : a { }\nmaterial c : a { }", sink);
  EXPECT_EQ(sink.error_count(), 1u) << dump(sink);
}

TEST(Imports, ResolveRelativeToImportingFile) {
  TempDir dir;
  dir.write("lib/base.glint", "abstract material base { diffuse { color: #ff0000; } }");
  auto main = dir.write("lib/sub/main.glint", "import \"../base.glint\";\nmaterial m : base { }");
  DiagnosticSink sink;
  auto lib = analyze_files({main.string()}, sink, dir.path().string());
  ASSERT_FALSE(sink.has_errors()) << dump(sink);
  ASSERT_NE(lib.find("m"), nullptr);
  EXPECT_EQ(lib.find("m")->diffuse.color.constant, glm::dvec3(1, 0, 0));
  EXPECT_EQ(lib.build_names, std::vector<std::string>{"m"}) << "imported-only files are not built";
}

TEST(Imports, DefaultRootIsTheInputsDirectory) {
  TempDir dir;
  dir.write("outside.glint", "material o { ambient {} }");
  auto m = dir.write("tree/m.glint", "import \"../outside.glint\";\nmaterial m { ambient {} }");
  DiagnosticSink sink;
  analyze_files({m.string()}, sink);
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::import_escapes_root, "'../outside.glint'")) << dump(sink);
}

TEST(Imports, MissingInputFile) {
  TempDir dir;
  DiagnosticSink sink;
  analyze_files({(dir.path() / "absent.glint").string()}, sink);
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::file_not_found, "no such file")) << dump(sink);
}

TEST(Sema, SampleLibraryIsClean) {
  DiagnosticSink sink;
  auto lib = analyze_files(glint::test::sample_files(), sink);
  ASSERT_FALSE(sink.has_errors()) << dump(sink);
  EXPECT_GE(lib.build_names.size(), 8u);
  for (const char* name : {"chrome", "brushed_steel", "mirror", "glazed_tile", "matte_ceramic", "enamel",
                           "painted_plaster", "lamp"})
    EXPECT_NE(lib.find(name), nullptr) << name;
  size_t derived = 0;
  for (const auto& m : lib.materials) derived += m.base.has_value();
  EXPECT_GE(derived, 7u) << "the samples share bases through inheritance";
}

TEST(Sema, RandomGarbageNeverCrashes) {
  // NUL-free, so every input reaches the lexer, parser and sema.
  std::mt19937 rng(7);
  for (int round = 0; round < 200; ++round) {
    std::string junk(size_t(1 + rng() % 1500), ' ');
    for (auto& c : junk) c = static_cast<char>(rng() % 2 ? 1 + rng() % 255 : "material{}:;()#*=\"abc"[rng() % 21]);
    DiagnosticSink sink;
    analyze_text(junk, sink);
    EXPECT_TRUE(sink.has_errors()) << "garbage must not analyse cleanly";
  }
}

// Resource limits (docs/language.md, Limits): generated chains at and past
// each limit, in memory, so every test here runs in milliseconds.
namespace {
struct MemoryTree {
  std::map<std::string, std::string> files;  // "/mem/NAME" -> text
  Library analyze(const std::string& input, DiagnosticSink& sink) const {
    LoadOptions opts;
    opts.root = "/mem";
    opts.read_file = [this](const std::filesystem::path& p) -> std::optional<std::string> {
      auto it = files.find(p.string());
      if (it == files.end()) return std::nullopt;
      return it->second;
    };
    SourceSet set = load_sources({"/mem/" + input}, opts, sink);
    return glint::analyze(set, sink);
  }
};

// f0 imports f1 imports ... f<levels>; the material in each extends the next.
MemoryTree import_chain(size_t levels) {
  MemoryTree t;
  for (size_t i = 0; i <= levels; ++i) {
    std::string text = i < levels ? fmt::format("import \"f{}.glint\";\n", i + 1) : "";
    text += i < levels ? fmt::format("material m{} : m{} {{ }}\n", i, i + 1)
                       : fmt::format("material m{} {{ diffuse {{ }} }}\n", i);
    t.files[fmt::format("/mem/f{}.glint", i)] = text;
  }
  return t;
}

std::string inheritance_chain(size_t bases) {
  std::string text = "material m0 { diffuse { color: #ff0000; } }\n";
  for (size_t i = 1; i <= bases; ++i) text += fmt::format("material m{} : m{} {{ }}\n", i, i - 1);
  return text;
}
}  // namespace

TEST(Limits, ImportChainAtTheDepthLimitLoads) {
  DiagnosticSink sink;
  auto lib = import_chain(kMaxImportDepth).analyze("f0.glint", sink);
  ASSERT_FALSE(sink.has_errors()) << dump(sink);
  ASSERT_NE(lib.find("m0"), nullptr);
  EXPECT_TRUE(lib.find("m0")->diffuse.present);
}

TEST(Limits, ImportChainPastTheDepthLimitIsE405) {
  DiagnosticSink sink;
  import_chain(kMaxImportDepth + 1).analyze("f0.glint", sink);
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::import_too_deep,
                             fmt::format("imports nested more than {} levels deep below '/mem/f0.glint'", kMaxImportDepth)))
      << dump(sink);
  size_t deep = 0;
  for (const auto& d : sink.all()) deep += d.code == DiagCode::import_too_deep;
  EXPECT_EQ(deep, 1u) << "reported once, at the import past the limit";
}

TEST(Limits, InheritanceAtTheDepthLimitResolves) {
  DiagnosticSink sink;
  auto lib = analyze_text(inheritance_chain(kMaxInheritanceDepth), sink);
  ASSERT_FALSE(sink.has_errors()) << dump(sink);
  const Material* leaf = lib.find(fmt::format("m{}", kMaxInheritanceDepth));
  ASSERT_NE(leaf, nullptr);
  EXPECT_EQ(leaf->diffuse.color.constant, glm::dvec3(1, 0, 0));
}

TEST(Limits, InheritancePastTheDepthLimitIsE315) {
  DiagnosticSink sink;
  analyze_text(inheritance_chain(10000), sink);  // the issue's 10,000 levels: 70 s and 2.5 GB before
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::inheritance_too_deep,
                             fmt::format("material 'm{}' has more than {} levels of base materials above it",
                                         kMaxInheritanceDepth + 1, kMaxInheritanceDepth),
                             uint32_t(kMaxInheritanceDepth + 2), 10))
      << dump(sink);
  EXPECT_EQ(sink.error_count(), 1u) << "the materials below the first one past the limit fail silently";
}

TEST(Limits, SourcePastTheSizeLimitIsE406) {
  // On disk and sparse: the size is checked before the file is read.
  TempDir dir;
  auto a = dir.write("a.glint", "import \"b.glint\";\nmaterial a { diffuse { } }\n");
  auto b = dir.write("b.glint", "material b { diffuse { } }\n");
  std::filesystem::resize_file(b, kMaxSourceBytes);
  DiagnosticSink sink;
  analyze_files({a.string()}, sink);
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::source_too_large, "b.glint' takes the loaded source past 64 MiB in total",
                             1, 8))
      << dump(sink);
}

TEST(Limits, WorkBelowTheLimitsIsLinear) {
  // 64 levels of 16 files, each importing every file of the next level and
  // extending a material there, plus a 16-deep inheritance chain per file:
  // 1,024 files and 16,000 materials. The transitive closure per file (what
  // visibility cost before) is half a million set entries and 8 million
  // graph steps; walking every base chain from its root, 8 million merges
  // (each chain through the levels is 1,024 materials deep).
  constexpr size_t kLevels = kMaxImportDepth, kWidth = 16, kPerFile = 16;
  MemoryTree t;
  std::string top;
  for (size_t w = 0; w < kWidth; ++w) top += fmt::format("import \"l0_{}.glint\";\n", w);
  top += fmt::format("material top : l0_0_m{} {{ }}\n", kPerFile - 1);
  t.files["/mem/top.glint"] = top;
  for (size_t l = 0; l < kLevels; ++l)
    for (size_t w = 0; w < kWidth; ++w) {
      std::string text;
      if (l + 1 < kLevels)
        for (size_t v = 0; v < kWidth; ++v) text += fmt::format("import \"l{}_{}.glint\";\n", l + 1, v);
      const std::string base = l + 1 < kLevels ? fmt::format("l{}_{}_m{}", l + 1, w, kPerFile - 1) : "";
      text += base.empty() ? fmt::format("material l{}_{}_m0 {{ diffuse {{ }} }}\n", l, w)
                           : fmt::format("material l{}_{}_m0 : {} {{ }}\n", l, w, base);
      for (size_t i = 1; i < kPerFile; ++i) text += fmt::format("material l{0}_{1}_m{2} : l{0}_{1}_m{3} {{ }}\n", l, w, i, i - 1);
      t.files[fmt::format("/mem/l{}_{}.glint", l, w)] = text;
    }
  // The chain through every level is 64 x 16 materials deep: past the
  // inheritance limit, so this measures the work, and the limit reports it.
  DiagnosticSink sink;
  auto lib = t.analyze("top.glint", sink);
  EXPECT_TRUE(has_diagnostic(sink, DiagCode::inheritance_too_deep, "levels of base materials")) << dump(sink);
}
