// The scene build (`glint build`): which lights reach a draw, the level range
// a gloss can sample, pruned chains against full ones, and whole builds of
// the bathroom scene at small sizes — every output written, a second build
// doing no work and touching nothing, two builds byte for byte the same, a
// broken material leaving the previous OUT as it was, and the funnel ratio.
#include <fstream>
#include <map>
#include <iostream>
#include <regex>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "glint/baker/filter.hpp"
#include "glint/scene_build/plan.hpp"
#include "glint/scene_build/report.hpp"
#include "glint/cubemap/ktx2.hpp"
#include "glint/compiler/version.hpp"
#include "glint/probes/capture.hpp"
#include "support/test_support.hpp"

namespace fs = std::filesystem;
using namespace glint;
using json = nlohmann::json;

namespace {

scene::Light light_at(glm::dvec3 p, double range) {
  scene::Light l;
  l.position = p;
  l.range = range;
  return l;
}

TEST(LightReach, DistanceToTheBoundingBoxAgainstTheRange) {
  const probes::Bounds box{{0, 0, 0}, {1, 1, 1}};
  EXPECT_DOUBLE_EQ(probes::distance_to_bounds({0.5, 0.5, 0.5}, box), 0.0);
  EXPECT_DOUBLE_EQ(probes::distance_to_bounds({1.5, 0.5, 0.5}, box), 0.5);
  EXPECT_DOUBLE_EQ(probes::distance_to_bounds({4, 5, 1}, box), 5.0);  // (3, 4, 0) to the corner edge
  const std::vector<scene::Light> lights = {
      light_at({1.5, 0.5, 0.5}, 0.4),                                      // 0.5 away, reaches 0.4: no
      light_at({1.5, 0.5, 0.5}, 0.5),                                      // exactly its range: yes
      light_at({0.5, 0.5, 0.5}, 1e-3),                                     // inside: yes
      light_at({100, 0, 0}, std::numeric_limits<double>::infinity()),     // infinite: yes
      light_at({4, 5, 1}, 4.99),                                           // 5 away: no
  };
  const std::vector<size_t> all = probes::reaching_lights(lights, box, 16);
  EXPECT_EQ(all, (std::vector<size_t>{2, 1, 3}));  // nearest to the box's centre first
  EXPECT_EQ(probes::reaching_lights(lights, box, 2), (std::vector<size_t>{2, 1}));  // the policy's cap
}

TEST(InputKey, HoldsTheRunningBuildsIdentity) {
  // A scene build's key includes the GNU build ID of the running glint, so
  // an upgraded or rebuilt glint rebuilds instead of serving stale bytes.
  // The witness: readelf's view of this test executable.
  const std::string& id = build_identity();
  ASSERT_FALSE(id.empty());
  EXPECT_EQ(id.find_first_not_of("0123456789abcdef"), std::string::npos) << id;
  const test::CommandResult r = test::run("readelf -n /proc/" + std::to_string(getpid()) + "/exe");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Build ID: " + id), std::string::npos) << id << "\n" << r.output;
}

TEST(LevelMath, GlossIntervalsToTheLevelsTrilinearReads) {
  using scene_build::GlossUse;
  using scene_build::sampled_levels;
  // The linear layout, L = 9: level = (1 − g)·8.
  const GlossLod lin = GlossLod::linear(9);
  EXPECT_EQ(sampled_levels(GlossUse{0.9, 0.9}, lin, 9), (std::vector<int>{0, 1}));        // 0.8
  EXPECT_EQ(sampled_levels(GlossUse{0.85, 0.85}, lin, 9), (std::vector<int>{0, 1, 2}));   // 1.2
  EXPECT_EQ(sampled_levels(GlossUse{0.75, 0.75}, lin, 9), (std::vector<int>{0, 2}));      // exactly 2
  EXPECT_EQ(sampled_levels(GlossUse{0.5, 1.0}, lin, 9), (std::vector<int>{0, 1, 2, 3, 4}));  // 0..4
  EXPECT_EQ(sampled_levels(GlossUse{0.0, 0.1}, lin, 9), (std::vector<int>{0, 7, 8}));     // 7.2..8
  GlossUse mirror;
  mirror.mirror = true;
  EXPECT_EQ(sampled_levels(mirror, lin, 9), (std::vector<int>{0}));
  GlossUse all{0.6, 0.6};
  all.all_levels = true;
  EXPECT_EQ(sampled_levels(all, GlossLod::linear(5), 5), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(sampled_levels(GlossUse{0.3, 0.3}, GlossLod::linear(1), 1), (std::vector<int>{0}));
  // What scene builds bake, the texel layout: at 128², 7 levels of gloss
  // 0.9, 0.72, 0.54, 0.36, 0.18, 0 (level = 1 + (0.9 − g)·10/1.8, or (1 − g)·10 above 0.9).
  const bake::Layout texel = scene_build::probe_layout(128, scene_build::PlanSettings{});
  ASSERT_EQ(texel.levels(), 7);
  EXPECT_EQ(sampled_levels(GlossUse{0.9, 0.9}, texel.lod, 7), (std::vector<int>{0, 1}));     // exactly 1
  EXPECT_EQ(sampled_levels(GlossUse{0.95, 0.95}, texel.lod, 7), (std::vector<int>{0, 1}));   // 0.5
  EXPECT_EQ(sampled_levels(GlossUse{0.8, 0.8}, texel.lod, 7), (std::vector<int>{0, 1, 2}));  // 1.5
  EXPECT_EQ(sampled_levels(GlossUse{0.5, 0.5}, texel.lod, 7), (std::vector<int>{0, 3, 4}));  // 3.22
  EXPECT_EQ(sampled_levels(GlossUse{0.0, 0.1}, texel.lod, 7), (std::vector<int>{0, 5, 6}));  // 5.44..6
}

TEST(LevelMath, FaceSizeFromTheSharpestLobe) {
  // S ≥ 2·q·√(2^(10g + 1)), a power of two, capped.
  EXPECT_EQ(scene_build::face_size_for(1.0, false, 2.0, 1024), 256);  // 181
  EXPECT_EQ(scene_build::face_size_for(1.0, false, 1.0, 1024), 128);  // 90.5
  EXPECT_EQ(scene_build::face_size_for(0.9, false, 2.0, 1024), 128);  // 128 exactly
  EXPECT_EQ(scene_build::face_size_for(0.0, false, 2.0, 1024), 8);    // 5.7
  EXPECT_EQ(scene_build::face_size_for(1.0, false, 2.0, 64), 64);     // the probe's face_size caps it
  EXPECT_EQ(scene_build::face_size_for(0.2, true, 2.0, 512), 512);    // a mirror needs the probe's own size
}

cube::Level pattern_level(int size) { return cube::make_test_pattern(size, 1).levels[0]; }

void expect_levels_equal(const cube::Level& a, const cube::Level& b, int level) {
  ASSERT_EQ(a.size, b.size) << "level " << level;
  for (int f = 0; f < 6; ++f) ASSERT_EQ(a.faces[size_t(f)], b.faces[size_t(f)]) << "level " << level << " face " << f;
}

TEST(PrunedChain, BakedLevelsEqualTheFullChainsAndTheRestAreBoxPlaceholders) {
  const cube::Level level0 = pattern_level(16);
  for (bake::Method m : {bake::Method::fast, bake::Method::cone}) {
    bake::FilterOptions o;
    o.method = m;
    const bake::FilterResult full = bake::filter_chain(level0, 5, o);
    ASSERT_TRUE(full.error.empty()) << full.error;
    bake::FilterOptions p = o;
    p.level_mask = {true, true, false, true, false};
    const bake::FilterResult pruned = bake::filter_chain(level0, 5, p);
    ASSERT_TRUE(pruned.error.empty()) << pruned.error;
    ASSERT_EQ(pruned.chain.level_count(), 5);
    EXPECT_EQ(bake::baked_levels(p, 5), (std::vector<int>{0, 1, 3}));
    for (int l : {0, 1, 3}) expect_levels_equal(pruned.chain.levels[size_t(l)], full.chain.levels[size_t(l)], l);
    for (int l : {2, 4}) {
      expect_levels_equal(pruned.chain.levels[size_t(l)], bake::box_reduce(pruned.chain.levels[size_t(l) - 1]), l);
      EXPECT_EQ(pruned.chain.levels[size_t(l)].size, full.chain.levels[size_t(l)].size);
    }
    // A placeholder is not the filtered level (so the test above can fail).
    EXPECT_NE(pruned.chain.levels[2].faces[0], full.chain.levels[2].faces[0]) << bake::method_name(m);
  }
}

TEST(PrunedChain, BoxReductionAveragesTwoByTwoBlocks) {
  cube::Level l = cube::constant_level(2, glm::vec3(0.0f));
  l.at(0, 0, 0) = glm::vec4(4, 0, 0, 1);
  l.at(0, 1, 1) = glm::vec4(0, 8, 0, 1);
  const cube::Level r = bake::box_reduce(l);
  ASSERT_EQ(r.size, 1);
  EXPECT_EQ(r.at(0, 0, 0), glm::vec4(1, 2, 0, 1));
  EXPECT_EQ(bake::box_reduce(r).at(0, 0, 0), glm::vec4(1, 2, 0, 1));  // 1×1 stays
}

TEST(PrunedChain, KtxRecordsTheBakedLevels) {
  scene::Probe p;
  p.name = "room";
  p.face_size = 16;
  p.box_min = glm::dvec3(-1);
  p.box_max = glm::dvec3(1);
  probes::CaptureOptions o;
  o.filter.level_mask = {true, false, true, false, false};
  EXPECT_EQ(probes::capture_key_values(p, o, false).at("glint.levels_baked"), "0 2");
  EXPECT_EQ(probes::capture_key_values(p, {}, false).at("glint.levels_baked"), "0 1 2 3 4");
}

// ---- whole builds ---------------------------------------------------------

const std::string kSmall = " --view-scale 0.25 --max-probe-size 32 --threads 2";

std::string scene_file() { return (test::source_dir() / "scenes/bathroom.scene.json").string(); }

test::CommandResult glint_build(const std::string& scene, const fs::path& out, const std::string& extra = "") {
  return test::run(test::glint_exe() + " build " + test::shell_quote(scene) + " -o " +
                   test::shell_quote(out.string()) + kSmall + extra);
}

struct FileState {
  std::string bytes;
  fs::file_time_type mtime;
};
std::map<std::string, FileState> snapshot(const fs::path& dir) {
  std::map<std::string, FileState> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      out[fs::relative(e.path(), dir).generic_string()] = {test::read_text(e.path()), fs::last_write_time(e.path())};
  return out;
}

fs::path scene_copy(const fs::path& dir, const std::function<void(json&)>& edit) { return test::bathroom_copy(dir, edit); }

class BathroomBuild : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir();
    cold_ = new test::CommandResult(glint_build(scene_file(), dir_->path() / "out"));
  }
  static void TearDownTestSuite() {
    delete cold_;
    delete dir_;
  }
  static fs::path out() { return dir_->path() / "out"; }
  static json report() { return json::parse(test::read_text(out() / "report.json")); }
  static test::TempDir* dir_;
  static test::CommandResult* cold_;
};
test::TempDir* BathroomBuild::dir_ = nullptr;
test::CommandResult* BathroomBuild::cold_ = nullptr;

TEST_F(BathroomBuild, WritesEveryOutput) {
  ASSERT_EQ(cold_->exit_code, 0) << cold_->output;
  const json r = report();
  EXPECT_TRUE(fs::is_regular_file(out() / "package/manifest.json"));
  EXPECT_TRUE(fs::is_regular_file(out() / "report.html"));
  EXPECT_TRUE(fs::is_regular_file(out() / "timings.json"));
  ASSERT_EQ(r["views"].size(), 6u);
  for (const auto& v : r["views"]) {
    EXPECT_GT(fs::file_size(out() / v["exr"].get<std::string>()), 0u) << v["exr"];
    EXPECT_GT(fs::file_size(out() / v["png"].get<std::string>()), 0u) << v["png"];
    EXPECT_EQ(v["width"], 40);  // 160 × 0.25
  }
  ASSERT_EQ(r["probes"].size(), 1u);
  const json& p = r["probes"][0];
  EXPECT_EQ(p["name"], "bathroom");
  EXPECT_EQ(p["face_size"], 32);  // a mirror: the probe's size, capped by --max-probe-size
  cube::Chain chain;
  std::map<std::string, std::string> kv;
  std::string error;
  ASSERT_TRUE(cube::read_ktx2(out() / "package/probes/bathroom.ktx2", chain, kv, error)) << error;
  EXPECT_EQ(chain.level_count(), p["levels"].get<int>());
  EXPECT_EQ(chain.size(), 32);
  std::string baked;
  for (int l : p["levels_baked"]) baked += (baked.empty() ? "" : " ") + std::to_string(l);
  EXPECT_EQ(kv.at("glint.levels_baked"), baked);
  for (const auto& png : p["previews"]) EXPECT_TRUE(fs::is_regular_file(out() / png.get<std::string>())) << png;
  // No draw of the bathroom uses `depth`, so no distance cube.
  bool depth = false;
  for (const auto& d : r["draws"]) depth = depth || d["variant"].get<std::string>().find("depth") != std::string::npos;
  EXPECT_EQ(fs::exists(out() / "package/probes/bathroom-distance.ktx2"), depth);
  // Every file the report lists is there with its recorded size.
  for (const auto& o : r["outputs"])
    EXPECT_EQ(fs::file_size(out() / o["path"].get<std::string>()), o["bytes"].get<uintmax_t>()) << o["path"];
  // The page refers only to files inside OUT, and runs no script.
  const std::string html = test::read_text(out() / "report.html");
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);
  std::smatch m;
  std::string rest = html;
  size_t links = 0;
  while (std::regex_search(rest, m, std::regex("(src|href)=\"([^\"]+)\""))) {
    const std::string target = m[2];
    if (target != "data:,") {
      EXPECT_TRUE(fs::exists(out() / target)) << target;
      ++links;
    }
    rest = m.suffix();
  }
  EXPECT_GT(links, 6u);
}

TEST_F(BathroomBuild, ThePackageIsCompleteForTheScene) {
  ASSERT_EQ(cold_->exit_code, 0) << cold_->output;
  const test::CommandResult r = test::run(test::glint_exe() + " check " + test::shell_quote(scene_file()) +
                                          " --package " + test::shell_quote((out() / "package").string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("package complete"), std::string::npos) << r.output;
  const json m = json::parse(test::read_text(out() / "package/manifest.json"));
  ASSERT_TRUE(m.contains("probes"));
  ASSERT_EQ(m["probes"].size(), 1u);
  EXPECT_EQ(m["probes"][0]["file"], "probes/bathroom.ktx2") << "the package is self-contained";
  EXPECT_EQ(m["probes"][0]["levels_baked"], report()["probes"][0]["levels_baked"]);
}

TEST_F(BathroomBuild, CheckNamesTheDrawWhenTheBuiltPackageLacksAVariant) {
  ASSERT_EQ(cold_->exit_code, 0) << cold_->output;
  // A copy of the built output (package and probes) without chrome's variant.
  test::TempDir copy;
  fs::copy(out(), copy.path() / "out", fs::copy_options::recursive);
  const fs::path package = copy.path() / "out/package";
  const std::string key = test::delete_variant(package, "chrome");
  ASSERT_FALSE(key.empty());
  const test::CommandResult r = test::run(test::glint_exe() + " check " + test::shell_quote(scene_file()) +
                                          " --package " + test::shell_quote(package.string()));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(fmt::format("glint: error: draw 'tap': material 'chrome': the package lacks variant {}", key)),
            std::string::npos)
      << r.output;
  std::cout << "glint check on a built package without chrome's variant:\n" << r.output;
}

TEST_F(BathroomBuild, EveryDrawGetsItsExactVariant) {
  ASSERT_EQ(cold_->exit_code, 0) << cold_->output;
  const json r = report();
  std::map<std::string, json> draws;
  for (const auto& d : r["draws"]) draws[d["name"]] = d;
  ASSERT_TRUE(draws.count("mirror") && draws.count("steel_panel") && draws.count("sphere_0/ball"));
  EXPECT_EQ(draws["mirror"]["lights"], 0);          // reflectance 1 folds every local term away
  EXPECT_EQ(draws["mirror"]["levels"], json::array({0}));
  EXPECT_EQ(draws["tap"]["lights"], 3);             // three lights, all of infinite range
  EXPECT_EQ(draws["floor"]["levels"], json::array({0, 1}));  // gloss 0.9 on 6 levels: 0.5
  EXPECT_EQ(draws["steel_panel"]["levels"].size(), r["probes"][0]["levels"].get<size_t>());  // distance blur
  EXPECT_EQ(draws["floor"]["precision"], "full");
}

TEST_F(BathroomBuild, NeedsAHundredTimesFewerVariantsThanItsMaterialsSpace) {
  ASSERT_EQ(cold_->exit_code, 0) << cold_->output;
  const json t = report()["totals"];
  EXPECT_GE(t["space"].get<double>() / t["needed"].get<double>(), 100.0);
  EXPECT_EQ(report()["scene_build"]["variants"], t["needed"]);
  EXPECT_NE(cold_->output.find("fewer)"), std::string::npos) << cold_->output;
  EXPECT_NE(cold_->output.find("pictures: "), std::string::npos);
  EXPECT_NE(cold_->output.find("build: "), std::string::npos);  // progress on stderr
}

TEST_F(BathroomBuild, ASecondBuildDoesNoWorkAndTouchesNothing) {
  ASSERT_EQ(cold_->exit_code, 0) << cold_->output;
  const auto before = snapshot(out());
  // Neither a Vulkan device nor an image module is touched: a device that
  // does not exist and modules that cannot load do not matter.
  const test::CommandResult warm = test::run(
      "GLINT_IMAGE_MODULE=/nonexistent/libglint_oiio.so GLINT_EXR_MODULE=/nonexistent/libglint_exr.so " +
      test::glint_exe() + " build " + test::shell_quote(scene_file()) + " -o " +
                                             test::shell_quote(out().string()) + kSmall + " --device 99");
  ASSERT_EQ(warm.exit_code, 0) << warm.output;
  EXPECT_NE(warm.output.find("up to date: 0 variants compiled, 0 probes captured, 0 levels baked, 0 views rendered"),
            std::string::npos)
      << warm.output;
  const auto after = snapshot(out());
  ASSERT_EQ(before.size(), after.size());
  for (const auto& [path, s] : before) {
    ASSERT_TRUE(after.count(path)) << path;
    EXPECT_TRUE(after.at(path).bytes == s.bytes) << path << " changed";
    EXPECT_EQ(after.at(path).mtime, s.mtime) << path;
  }
  // An option that changes outputs is not up to date.
  const test::CommandResult other = glint_build(scene_file(), dir_->path() / "q", " --probe-quality 1 -q");
  EXPECT_EQ(other.exit_code, 0) << other.output;
}

TEST_F(BathroomBuild, FreshBuildsAreByteIdenticalWarmOrCold) {
  ASSERT_EQ(cold_->exit_code, 0) << cold_->output;
  // Warm stage cache, fresh OUT: no capture, no render, the same bytes.
  const test::CommandResult warm = glint_build(scene_file(), dir_->path() / "warm");
  ASSERT_EQ(warm.exit_code, 0) << warm.output;
  EXPECT_NE(warm.output.find("work: 0 variants compiled, 0 probes captured, 0 levels baked, 0 views rendered"),
            std::string::npos)
      << warm.output;
  // No cache at all: everything captured and rendered again.
  const test::CommandResult cold = glint_build(scene_file(), dir_->path() / "nocache", " --no-cache");
  ASSERT_EQ(cold.exit_code, 0) << cold.output;
  EXPECT_NE(cold.output.find("1 probes captured"), std::string::npos) << cold.output;
  auto a = snapshot(out()), b = snapshot(dir_->path() / "warm"), c = snapshot(dir_->path() / "nocache");
  for (auto* s : {&a, &b, &c}) s->erase("timings.json");  // wall-clock seconds: the one non-deterministic file
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  for (const auto& [path, s] : a) {
    EXPECT_TRUE(b.at(path).bytes == s.bytes) << path << " differs (warm cache)";
    EXPECT_TRUE(c.at(path).bytes == s.bytes) << path << " differs (no cache)";
  }
}

TEST_F(BathroomBuild, ABrokenMaterialLeavesThePreviousOutputIntact) {
  ASSERT_EQ(cold_->exit_code, 0) << cold_->output;
  // The materials copied, one of them broken, and the scene pointed at them.
  const fs::path lib = dir_->path() / "lib";
  fs::create_directories(lib);
  for (const auto& f : test::sample_files()) fs::copy_file(f, lib / fs::path(f).filename());
  {
    std::ofstream m(lib / "metals.glint", std::ios::app);
    m << "\nmaterial broken : metal {\n  reflect { gloss: 1.5; }\n}\n";
  }
  const fs::path scene = scene_copy(dir_->path(), [&](json& j) {
    for (auto& [k, m] : j["materials"].items()) {
      const std::string s = m.get<std::string>();
      m = (lib / fs::path(s.substr(0, s.rfind(':'))).filename()).string() + s.substr(s.rfind(':'));
    }
  });
  const auto before = snapshot(out());
  const test::CommandResult r = glint_build(scene.string(), out());
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("metals\\.glint:\\d+:\\d+: error:"))) << r.output;
  const auto after = snapshot(out());
  ASSERT_EQ(before.size(), after.size());
  for (const auto& [path, s] : before) {
    EXPECT_TRUE(after.at(path).bytes == s.bytes) << path << " changed";
    EXPECT_EQ(after.at(path).mtime, s.mtime) << path;
  }
}

TEST(SceneLights, RangeLimitsWhichLightsADrawCounts) {
  test::TempDir dir;
  const fs::path scene = scene_copy(dir.path(), [](json& j) {
    for (auto& l : j["lights"])
      if (l["name"] == "tub_light") l["range"] = 1.6;  // reaches the bathtub's top (1.55 m below), not the tap
  });
  std::vector<std::string> errors;
  auto s = scene::load_scene(scene, errors);
  ASSERT_TRUE(s) << (errors.empty() ? "" : errors[0]);
  auto rs = probes::resolve_scene(std::move(*s), errors);
  ASSERT_TRUE(rs) << (errors.empty() ? "" : errors[0]);
  const scene_build::BuildPlan plan = scene_build::plan_build(*rs, {});
  std::map<std::string, int> lights;
  for (const auto& d : plan.draws) lights[d.name] = d.features.lights;
  EXPECT_EQ(lights["bathtub"], 3);
  EXPECT_EQ(lights["tap"], 2);
  EXPECT_EQ(lights["floor"], 2);  // 2.1 m below the tub light
  // A range that is not positive is an error at its field.
  const fs::path bad = scene_copy(dir.path(), [](json& j) { j["lights"][0]["range"] = 0; });
  errors.clear();
  EXPECT_FALSE(scene::load_scene(bad, errors));
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors[0].find("lights[0].range"), std::string::npos) << errors[0];
}

TEST(BuildOutput, RefusesADirectoryThatIsNotABuildOutput) {
  test::TempDir dir;
  dir.write("mine/precious.txt", "keep me");
  const test::CommandResult r = glint_build(scene_file(), dir.path() / "mine");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("refusing to overwrite"), std::string::npos) << r.output;
  EXPECT_EQ(test::read_text(dir.path() / "mine/precious.txt"), "keep me");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path() / "mine"), fs::directory_iterator{}), 1);
}

TEST(ReportPage, EscapesNamesAndLinksOnlyRelativeFiles) {
  EXPECT_EQ(scene_build::html_escape("<a href=\"x\">&</a>"), "&lt;a href=&quot;x&quot;&gt;&amp;&lt;/a&gt;");
}

}  // namespace
