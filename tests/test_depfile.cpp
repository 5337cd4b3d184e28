// Depfiles (glint/base/depfile.hpp, `glint compile --depfile`): the Make
// rule a build system reads to rebuild a package when a file it was made
// from changes, imports included.
#include <gtest/gtest.h>

#include <fstream>

#include "glint/base/depfile.hpp"
#include "support/test_support.hpp"

using namespace glint;
using glint::test::run;
using glint::test::shell_quote;

TEST(Depfile, OneRuleWithEscapedPathsAndNoDuplicates) {
  const std::string d = make_depfile("/b/out dir/a.stamp", {"/s/a.glint", "/s/my base#1.glint", "/s/a.glint", "/s/$x"});
  EXPECT_EQ(d, "/b/out\\ dir/a.stamp: \\\n  /s/a.glint \\\n  /s/my\\ base\\#1.glint \\\n  /s/$$x\n");
}

TEST(Depfile, EmptyListIsATargetWithNoDependencies) {
  EXPECT_EQ(make_depfile("/b/x", {}), "/b/x:\n");
}

namespace {
void write(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
}
}  // namespace

TEST(Depfile, CompileListsInputsAndTransitiveImports) {
  glint::test::TempDir dir;
  const auto root = dir.path();
  write(root / "lib/base.glint", "abstract material b { diffuse { color: #808080; } }\n");
  write(root / "lib/mid.glint", "import \"base.glint\";\nabstract material m : b { diffuse { intensity: 0.5; } }\n");
  write(root / "leaf.glint", "import \"lib/mid.glint\";\nmaterial leaf : m {}\n");
  write(root / "unrelated.glint", "material u { diffuse { color: #101010; } }\n");
  const auto dep = root / "leaf.d";
  auto r = run(glint::test::glint_exe() + " compile " + shell_quote((root / "leaf.glint").string()) + " -o " +
               shell_quote((root / "out").string()) + " --targets spv -q --no-cache --depfile " +
               shell_quote(dep.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string text = glint::test::read_text(dep);
  const auto canon = [](const std::filesystem::path& p) { return std::filesystem::canonical(p).string(); };
  EXPECT_EQ(text.rfind(canon(root / "out") + "/manifest.json:", 0), 0u) << text;
  for (const char* f : {"leaf.glint", "lib/mid.glint", "lib/base.glint"})
    EXPECT_NE(text.find(canon(root / f)), std::string::npos) << f << " missing from\n" << text;
  EXPECT_EQ(text.find("unrelated"), std::string::npos) << text;

  // --depfile-target names the rule as the build system names the output.
  r = run(glint::test::glint_exe() + " compile " + shell_quote((root / "leaf.glint").string()) + " -o " +
          shell_quote((root / "out").string()) + " --targets spv -q --no-cache --depfile " + shell_quote(dep.string()) +
          " --depfile-target pkg/leaf.stamp");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(glint::test::read_text(dep).rfind("pkg/leaf.stamp:", 0), 0u);
}

TEST(Depfile, NeedsAnOutput) {
  glint::test::TempDir dir;
  auto r = run(glint::test::glint_exe() + " compile " + shell_quote((glint::test::source_dir() / "materials/walls.glint").string()) +
               " --list --depfile " + shell_quote((dir.path() / "x.d").string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--depfile needs -o OUT"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.d"));
}

TEST(Depfile, NotWrittenWhenTheCompileFails) {
  glint::test::TempDir dir;
  write(dir.path() / "bad.glint", "import \"missing.glint\";\nmaterial x : y {}\n");
  auto r = run(glint::test::glint_exe() + " compile " + shell_quote((dir.path() / "bad.glint").string()) + " -o " +
               shell_quote((dir.path() / "out").string()) + " --depfile " + shell_quote((dir.path() / "x.d").string()));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.d"));
}
