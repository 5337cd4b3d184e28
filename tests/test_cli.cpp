// The CLI end to end: diagnostics format, exit codes, and nothing written on
// failure.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

using namespace glint::test;
namespace fs = std::filesystem;

namespace {
CommandResult run_glint(const std::string& args) { return run(shell_quote(glint_exe()) + " " + args); }
}  // namespace

TEST(Cli, DiagnosticFormatWithSourceLineAndCaret) {
  TempDir dir;
  auto f = dir.write("bad.glint", "material m {\n  reflect { gloss: 1.5; }\n}\n");
  auto out = dir.path() / "out";
  auto r = run_glint(fmt::format("compile {} -o {} --no-cache", shell_quote(f.string()), shell_quote(out.string())));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(f.string() + ":2:20: error: 'gloss' 1.5 is out of range [0, 1] [E306]"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("  reflect { gloss: 1.5; }\n                     ^"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nothing was written"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, SeveralErrorsAcrossFiles) {
  TempDir dir;
  auto a = dir.write("a.glint", "material a { diffuse { colr: #ffffff; } }");
  auto b = dir.write("b.glint", "material b { specular { power: -1; } }");
  auto r = run_glint(fmt::format("compile {} {} -o {}", shell_quote(a.string()), shell_quote(b.string()),
                             shell_quote((dir.path() / "o").string())));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("a.glint:1:24: error: unknown property 'colr'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("b.glint:1:32: error: 'power' -1 is out of range"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 errors"), std::string::npos) << r.output;
}

TEST(Cli, BinaryGarbageIsAnErrorNotACrash) {
  TempDir dir;
  std::string junk;
  for (int i = 0; i < 4096; ++i) junk.push_back(static_cast<char>((i * 7919) & 0xff));
  auto f = dir.write("junk.glint", junk);
  auto r = run_glint(fmt::format("compile {} -o {}", shell_quote(f.string()), shell_quote((dir.path() / "o").string())));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("looks binary"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "o"));
}

TEST(Cli, HighBytesWithoutNulAreStrayCharacters) {
  TempDir dir;
  std::string junk;
  for (int i = 1; i < 3000; ++i) junk.push_back(static_cast<char>(0x80 | (i * 31 & 0x7f)));
  auto f = dir.write("junk.glint", junk);
  auto r = run_glint(fmt::format("compile {} --list", shell_quote(f.string())));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("stray character byte 0x"), std::string::npos) << r.output;
}

TEST(Cli, InvalidUtf8NameIsAnErrorAndWritesNothing) {
  TempDir dir;
  auto f = dir.write("u.glint", "material m { diffuse { color: texture(\"alb\xe9" "do\"); } }");
  auto out = dir.path() / "o";
  auto r = run_glint(fmt::format("compile {} -o {} --no-cache", shell_quote(f.string()), shell_quote(out.string())));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("u.glint:1:39: error: string is not valid UTF-8"), std::string::npos) << r.output;
  for (const auto& e : fs::directory_iterator(dir.path())) EXPECT_EQ(e.path().filename(), "u.glint") << e.path();
}

TEST(Cli, DeeplyNestedValueIsAnError) {
  TempDir dir;
  std::string src = "material m { diffuse { color: ";
  for (int i = 0; i < 20000; ++i) src += "f(";
  src += "; } }";
  auto f = dir.write("deep.glint", src);
  auto r = run_glint(fmt::format("compile {} -o {}", shell_quote(f.string()), shell_quote((dir.path() / "o").string())));
  EXPECT_EQ(r.exit_code, 1) << r.output.substr(0, 500);
  EXPECT_NE(r.output.find("nested deeper than"), std::string::npos) << r.output.substr(0, 500);
}

TEST(Cli, CaretUnderTheRightCharacterAfterUtf8) {
  TempDir dir;
  auto f = dir.write("c.glint", "material m { /* \xc3\xa9\xc3\xa9 */ reflect { gloss: 2; } }");
  auto r = run_glint(fmt::format("compile {} --list", shell_quote(f.string())));
  EXPECT_NE(r.output.find("c.glint:1:40: error: 'gloss' 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\n  " + std::string(39, ' ') + "^"), std::string::npos) << r.output;
}

TEST(Cli, OutputMustBeADirectory) {
  TempDir dir;
  auto file = dir.write("afile", "x");
  auto r = run_glint(fmt::format("compile {} -o {}", shell_quote((source_dir() / "materials/lighting.glint").string()),
                                 shell_quote(file.string())));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("exists and is not a directory"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(file), "x");
}

// -o a symlink to a package: the package it points to is updated, the link
// stays a link (replacing it by a directory would leave that package stale).
TEST(Cli, SymlinkedOutputUpdatesThePackageItPointsTo) {
  TempDir dir;
  const fs::path real = dir.path() / "real", link = dir.path() / "link";
  auto first = run_glint(fmt::format("compile {} -o {} --no-cache",
                                     shell_quote((source_dir() / "materials/lighting.glint").string()),
                                     shell_quote(real.string())));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  fs::create_directory_symlink("real", link);
  const std::string before = read_text(real / "manifest.json");
  auto second = run_glint(fmt::format("compile {} -o {} --no-cache",
                                      shell_quote((source_dir() / "materials/metals.glint").string()),
                                      shell_quote(link.string())));
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_TRUE(fs::is_symlink(link)) << "the link was replaced";
  EXPECT_NE(read_text(real / "manifest.json"), before) << "the package the link points to is stale";
  EXPECT_NE(read_text(real / "manifest.json").find("metals.glint"), std::string::npos);
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find("glint-tmp"), std::string::npos) << e.path();
}

TEST(Cli, LightFilterOutsideTheAxisIsAUsageError) {
  auto lamp = shell_quote((source_dir() / "materials/lighting.glint").string());
  EXPECT_EQ(run_glint("compile " + lamp + " --list --lights 9").exit_code, 2);
  EXPECT_EQ(run_glint("compile " + lamp + " --list --lights 0").exit_code, 2);
  EXPECT_EQ(run_glint("compile " + lamp + " --list --lights 6 --max-lights 6").exit_code, 0);
}

TEST(Cli, MissingFile) {
  auto r = run_glint("compile /nonexistent/x.glint -o /tmp/never-written-glint");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("/nonexistent/x.glint: error: cannot read material file: no such file [E401]"), std::string::npos)
      << r.output;
}

TEST(Cli, EmptyFile) {
  TempDir dir;
  auto f = dir.write("empty.glint", "");
  auto r = run_glint(fmt::format("compile {} --list", shell_quote(f.string())));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("empty.glint:1:1: error: empty file"), std::string::npos) << r.output;
}

TEST(Cli, UnknownMaterialFilter) {
  auto r = run_glint(fmt::format("compile {} --list --material nosuch", shell_quote((source_dir() / "materials/lighting.glint").string())));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--material 'nosuch' is not defined"), std::string::npos) << r.output;
}

TEST(Cli, UsageErrors) {
  EXPECT_EQ(run_glint("compile").exit_code, 2);
  EXPECT_EQ(run_glint("frobnicate").exit_code, 2);
  auto r = run_glint(fmt::format("compile {} -o /tmp/x --targets vulkan", shell_quote((source_dir() / "materials/lighting.glint").string())));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown target 'vulkan'"), std::string::npos);
}

TEST(Cli, ListPrintsTheFunnel) {
  std::string files;
  for (const auto& f : sample_files()) files += shell_quote(f) + " ";
  auto r = run_glint("compile " + files + "--list");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("material"), std::string::npos);
  EXPECT_NE(r.output.find("space"), std::string::npos);
  EXPECT_NE(r.output.find("selected"), std::string::npos);
  EXPECT_NE(r.output.find("chrome "), std::string::npos);
  EXPECT_NE(r.output.find("unique variants"), std::string::npos);
  auto filtered = run_glint("compile " + files + "--list --lights 1 --precision full");
  EXPECT_NE(filtered.output.find("chrome                     645120       8         1"), std::string::npos) << filtered.output;
}

// Each bad value names the option and what is wrong with the value itself.
TEST(Cli, JobsThatIsNotANumberSaysSo) {
  auto lamp = shell_quote((source_dir() / "materials/lighting.glint").string());
  auto r = run_glint("compile " + lamp + " --list -j abc");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("'abc' is not a whole number of worker threads"), std::string::npos) << r.output;
  r = run_glint("compile " + lamp + " --list -j 999");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("999 worker threads is outside 0..256"), std::string::npos) << r.output;
}

// Every command that runs threads takes -j/--jobs (and --threads, its older
// spelling) with the same check.
TEST(Cli, EveryThreadedCommandTakesJobs) {
  for (const char* command : {"compile", "bake", "capture", "probes", "build"}) {
    const auto help = run_glint(std::string(command) + " --help");
    EXPECT_NE(help.output.find("-j,--jobs,--threads"), std::string::npos) << command << ": " << help.output;
    const auto bad = run_glint(std::string(command) + " -j abc");
    EXPECT_EQ(bad.exit_code, 2) << command;
    EXPECT_NE(bad.output.find("'abc' is not a whole number of worker threads"), std::string::npos)
        << command << ": " << bad.output;
  }
}

TEST(Cli, EmptyOrNonNumericLightsSaySo) {
  auto lamp = shell_quote((source_dir() / "materials/lighting.glint").string());
  for (const std::string v : {"''", "x", "1,,2", "1.5"}) {
    auto r = run_glint("compile " + lamp + " --list --lights " + v);
    EXPECT_EQ(r.exit_code, 2) << v;
    EXPECT_NE(r.output.find("expected a light count, a whole number in 1..4"), std::string::npos) << v << ": " << r.output;
    EXPECT_EQ(r.output.find("--lights 0 is outside"), std::string::npos) << r.output;
  }
}

TEST(Cli, MissingRootIsNamed) {
  auto lamp = shell_quote((source_dir() / "materials/lighting.glint").string());
  auto r = run_glint("compile " + lamp + " --list --root /nonexistent");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--root /nonexistent: no such directory"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("leaves the source tree"), std::string::npos) << r.output;
  r = run_glint("compile " + lamp + " --list --root " + lamp);
  EXPECT_NE(r.output.find("is not a directory"), std::string::npos) << r.output;
}

TEST(Cli, TargetNamedTwiceIsRecordedOnce) {
  TempDir dir;
  auto out = dir.path() / "pkg";
  auto r = run_glint(fmt::format("compile {} -o {} -q --targets spv,glsl330,spv --no-cache",
                                 shell_quote((source_dir() / "materials/lighting.glint").string()),
                                 shell_quote(out.string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto manifest = nlohmann::json::parse(read_text(out / "manifest.json"));
  EXPECT_EQ(manifest["options"]["targets"], nlohmann::json::array({"spv", "glsl330"})) << manifest["options"].dump();
}

TEST(Cli, RenderVectorsAndParamsSayWhatIsWrong) {
  TempDir dir;
  const std::string mat = shell_quote((source_dir() / "materials/metals.glint").string() + ":chrome_dark");
  const std::string out = shell_quote((dir.path() / "x.png").string());
  auto r = run_glint("render --material " + mat + " -o " + out + " --eye 1e300,0,0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--eye: '1e300' is out of the fp32 range"), std::string::npos) << r.output;
  r = run_glint("render --material " + mat + " -o " + out + " --eye 1e300");
  EXPECT_NE(r.output.find("--eye: '1e300' is out of the fp32 range"), std::string::npos) << r.output;
  r = run_glint("render --material " + mat + " -o " + out + " --target 1,2");
  EXPECT_NE(r.output.find("--target: expected x,y,z, got 2 values"), std::string::npos) << r.output;
  r = run_glint("render --material " + mat + " -o " + out + " --param wear=nan");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--param wear: 'nan' is not a finite number"), std::string::npos) << r.output;
  r = run_glint("render --material " + mat + " -o " + out + " --param wear=abc");
  EXPECT_NE(r.output.find("--param wear: 'abc' is not a number"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "x.png"));
}

TEST(Cli, ByteOrderMarkIsAccepted) {
  TempDir dir;
  auto f = dir.write("bom.glint", "\xEF\xBB\xBFmaterial m { diffuse { } }\n");
  auto r = run_glint(fmt::format("compile {} --list", shell_quote(f.string())));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("0xef"), std::string::npos) << r.output;
}
