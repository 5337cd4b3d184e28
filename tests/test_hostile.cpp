// A scene is untrusted input (docs/reliability.md, "Hostile input"): names
// never become paths, every byte a build reads is in its key, the package is
// a trust boundary, and documented maximums fit in memory. Each test here
// failed on the glint before these rules (062fec8), as reliability.md
// records.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "glint/base/names.hpp"
#include "glint/scene/scene.hpp"
#include "support/test_support.hpp"

namespace fs = std::filesystem;
using namespace glint;
using json = nlohmann::json;

namespace {

const std::string kSmall = " --max-probe-size 16 --view-scale 0.25 --quiet";

test::CommandResult glint_build(const fs::path& scene, const fs::path& out, const std::string& extra = "") {
  return test::run(test::glint_exe() + " build " + test::shell_quote(scene.string()) + " -o " +
                   test::shell_quote(out.string()) + kSmall + extra);
}

std::vector<std::string> bad_names() {
  return {"../../../victim/keep", "a/b", std::string("a\0b", 3), "", std::string(10 << 20, 'x'), ".hidden",
          "back\\slash", "tab\there", "caf\xc3\xa9"};
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& e : v) s += e + "\n";
  return s;
}

// ---- names -------------------------------------------------------------------

TEST(Names, TheRuleAcceptsPortableNamesOnly) {
  for (const char* good : {"tap", "sphere_90", "Wall-Mirror.2", "a"}) EXPECT_EQ(name_problem(good), "") << good;
  for (const std::string& bad : bad_names()) EXPECT_NE(name_problem(bad), "") << bad.substr(0, 40);
  EXPECT_NE(name_problem(std::string(kMaxNameBytes + 1, 'a')), "");
  EXPECT_EQ(name_problem(std::string(kMaxNameBytes, 'a')), "");
  EXPECT_NE(name_problem(std::string("a\0b", 3)).find("NUL"), std::string::npos);
}

TEST(Names, DerivedNamesEscapeIntoDistinctFileNames) {
  const std::vector<std::string> names = {"basin_left/tap", "basin_left%2Ftap", "", "..", ".", "a b", "a%20b",
                                          std::string("a\0b", 3), std::string(300, 'z'), std::string(301, 'z'),
                                          "tap", "caf\xc3\xa9"};
  std::set<std::string> seen;
  for (const std::string& n : names) {
    const std::string f = file_name_of(n);
    EXPECT_TRUE(is_file_component(f)) << f;
    EXPECT_LE(f.size(), kMaxNameBytes) << f;
    EXPECT_TRUE(seen.insert(f).second) << "two names share " << f;
  }
  EXPECT_EQ(file_name_of("tap"), "tap") << "a name that is a file name already stays as it is";
}

TEST(Names, OutputPathsAreMadeOfCheckedComponentsOnly) {
  EXPECT_EQ(output_path({"views", "tap.png"}), "views/tap.png");
  EXPECT_THROW(output_path({"views", "../x.png"}), std::logic_error);
  EXPECT_THROW(output_path({"views", ""}), std::logic_error);
  EXPECT_THROW(output_path({"a/b"}), std::logic_error);
  EXPECT_THROW(under("/out", "../x"), std::logic_error);
  EXPECT_THROW(under("/out", "/etc/passwd"), std::logic_error);
  EXPECT_EQ(under("/out", "views/a.png"), fs::path("/out/views/a.png"));
}

// Every name that becomes part of a file name is refused at its field.
TEST(HostileNames, EveryFileNameFieldIsCheckedWhereTheSceneGivesIt) {
  test::TempDir dir;
  for (const char* section : {"views", "probes"})
    for (const std::string& bad : bad_names()) {
      const fs::path scene = test::bathroom_copy(dir.path(), [&](json& j) { j[section][0]["name"] = bad; });
      std::vector<std::string> errors;
      EXPECT_FALSE(scene::load_scene(scene, errors)) << section << " " << bad.substr(0, 40);
      const std::string field = std::string(section) + "[0].name: ";
      EXPECT_NE(joined(errors).find(field), std::string::npos) << bad.substr(0, 40) << "\n" << joined(errors).substr(0, 2000);
    }
}

// A traversing view name writes nothing anywhere: not outside OUT, not in it.
TEST(HostileNames, ATraversingNameWritesNothingOutsideTheOutput) {
  test::TempDir dir;
  dir.write("victim/keep.png", "precious");
  const fs::path scene =
      test::bathroom_copy(dir.path() / "a" / "b" / "c", [](json& j) { j["views"][0]["name"] = "../../../victim/keep"; });
  const test::CommandResult r = glint_build(scene, dir.path() / "a" / "b" / "c" / "out");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("views[0].name"), std::string::npos) << r.output;
  EXPECT_EQ(test::read_text(dir.path() / "victim/keep.png"), "precious");
  EXPECT_FALSE(fs::exists(dir.path() / "victim/keep.exr"));
  EXPECT_FALSE(fs::exists(dir.path() / "a" / "b" / "c" / "out"));
}

}  // namespace
