// `glint render` and `glint verify` end to end on the Vulkan driver.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "glint/cubemap/ktx2.hpp"
#include "support/test_support.hpp"

using namespace glint::test;
namespace fs = std::filesystem;

namespace {
CommandResult run_glint(const std::string& args) { return run(shell_quote(glint_exe()) + " " + args); }
std::string material(const char* file, const char* name) {
  return shell_quote((source_dir() / "materials" / file).string() + ":" + name);
}
}  // namespace

TEST(RenderCli, AovWritesTheDocumentedFiles) {
  TempDir dir;
  auto out = dir.path() / "img" / "chrome.exr";
  auto aov = dir.path() / "aov";
  auto r = run_glint(fmt::format("render --material {} --mesh torus --eye 0,1,3 --light 2,3,4,1,1,1 "
                                 "--light -2,1,1,0.3,0.3,1 --size 64x48 -o {} --aov {} --debug",
                                 material("metals.glint", "chrome"), shell_quote(out.string()), shell_quote(aov.string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"position.exr", "normal.exr", "mask.exr", "uv.exr", "params.json"})
    EXPECT_GT(fs::file_size(aov / f), 0u) << f;
  EXPECT_GT(fs::file_size(out), 0u);
  EXPECT_GT(fs::file_size(dir.path() / "img" / "chrome.png"), 0u) << "sRGB preview beside the EXR";
  auto p = nlohmann::json::parse(read_text(aov / "params.json"));
  EXPECT_EQ(p["schema"], "glint.params.v1");
  EXPECT_EQ(p["material"], "chrome");
  EXPECT_EQ(p["lights"].size(), 2u);
  EXPECT_EQ(p["terms"]["emissive"]["on"], false);
  EXPECT_EQ(p["reflection"]["mode"], "mirror");
  EXPECT_EQ(p["reflection"]["correction"], "box");
  EXPECT_DOUBLE_EQ(p["reflection"]["reflectance"].get<double>(), 0.85) << "the material's value";
  EXPECT_EQ(p["specular"]["power"], 128.0);
  EXPECT_EQ(p["variant"]["key"].get<std::string>().size(), 16u);
  EXPECT_EQ(p["size"][0], 64);
  // Nothing half-written is left beside the outputs.
  for (const auto& e : fs::recursive_directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find("glint-tmp"), std::string::npos) << e.path();
}

TEST(RenderCli, ParamsOverrideDefaultsAndAreChecked) {
  TempDir dir;
  auto aov = dir.path() / "aov";
  auto ok = run_glint(fmt::format("render --material {} --param wear=0.6 --size 16x16 -o {} --aov {}",
                                  material("metals.glint", "chrome_dark"), shell_quote((dir.path() / "a.exr").string()),
                                  shell_quote(aov.string())));
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(read_text(aov / "params.json"))["reflection"]["gloss"].get<double>(), 0.6);
  auto bad = run_glint(fmt::format("render --material {} --param wear=0.1 --size 16x16 -o {}",
                                   material("metals.glint", "chrome_dark"), shell_quote((dir.path() / "b.exr").string())));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("outside the declared range [0.5, 1]"), std::string::npos) << bad.output;
  auto unknown = run_glint(fmt::format("render --material {} --param nope=1 -o {}", material("metals.glint", "chrome"),
                                       shell_quote((dir.path() / "c.exr").string())));
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.output.find("has no such parameter"), std::string::npos) << unknown.output;
}

TEST(RenderCli, BadInputsAreClearErrors) {
  TempDir dir;
  auto o = shell_quote((dir.path() / "x.exr").string());
  struct Case {
    std::string args, message;
  } cases[] = {
      {"--material " + material("metals.glint", "nosuch") + " -o " + o, "no material 'nosuch'"},
      {"--material " + material("metals.glint", "chrome") + " --mesh cube -o " + o, "expected sphere, plane, box, torus or FILE.glb"},
      {"--material " + material("metals.glint", "chrome") + " --size 0x10 -o " + o, "expected WxH"},
      {"--material " + material("metals.glint", "chrome") + " --light 1,2,3 -o " + o, "expected x,y,z,r,g,b"},
      {"--material " + material("metals.glint", "chrome") + " --env room.ktx2 -o " + o, "cannot read room.ktx2"},
      {"--material " + material("metals.glint", "chrome") + " --env room.hdr -o " + o, "expected pattern or FILE.ktx2"},
      {"--material " + material("metals.glint", "chrome") + " --mesh /nonexistent.glb -o " + o, "/nonexistent.glb: cannot read the glTF file: it does not exist"},
      {"--material " + material("metals.glint", "chrome") + " -o " + shell_quote((dir.path() / "x.tiff").string()), "unsupported image type"},
      {"--material " + material("metals.glint", "chrome") + " --probe room -o " + o,
       "--probe picks the probe a scene package ships"},
  };
  for (const auto& c : cases) {
    auto r = run_glint("render " + c.args);
    EXPECT_EQ(r.exit_code, 1) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
  for (const auto& e : fs::directory_iterator(dir.path())) ADD_FAILURE() << "left behind: " << e.path();
}

TEST(RenderCli, VerifyPrintsMetricsAndHeatMaps) {
  TempDir dir;
  auto heat = dir.path() / "heat";
  auto r = run_glint(fmt::format("verify {} --target all --heatmaps {}",
                                 shell_quote((source_dir() / "materials/lighting.glint").string()), shell_quote(heat.string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("max abs"), std::string::npos);
  EXPECT_NE(r.output.find("PSNR"), std::string::npos);
  EXPECT_NE(r.output.find("48 of 48 checks passed"), std::string::npos) << r.output;  // 8 variants x 6 targets
  EXPECT_NE(r.output.find("gl-essl300"), std::string::npos);
  EXPECT_NE(r.output.find("hlsl60"), std::string::npos);
  size_t maps = 0;
  for (const auto& e : fs::directory_iterator(heat)) maps += e.path().extension() == ".png";
  EXPECT_EQ(maps, 48u);
}

TEST(RenderCli, Ktx2Environment) {
  TempDir dir;
  auto env = dir.path() / "env.ktx2";
  std::string error;
  ASSERT_TRUE(glint::cube::write_ktx2(env, glint::cube::make_test_pattern(16, 5), {glint::cube::Ktx2Format::rgba16f, {}}, error))
      << error;
  auto aov = dir.path() / "aov";
  auto r = run_glint(fmt::format("render --material {} --env {} --size 32x32 -o {} --aov {}", material("metals.glint", "chrome_dark"),
                                 shell_quote(env.string()), shell_quote((dir.path() / "o.exr").string()), shell_quote(aov.string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto p = nlohmann::json::parse(read_text(aov / "params.json"));
  EXPECT_EQ(p["reflection"]["levels"], 5);
  EXPECT_EQ(p["reflection"]["environment"], env.string());
  std::string bad = read_text(env);
  bad[36] = 1;
  dir.write("bad.ktx2", bad);
  auto b = run_glint(fmt::format("render --material {} --env {} -o {}", material("metals.glint", "chrome"),
                                 shell_quote((dir.path() / "bad.ktx2").string()), shell_quote((dir.path() / "b.exr").string())));
  EXPECT_EQ(b.exit_code, 1);
  EXPECT_NE(b.output.find("not a cube map"), std::string::npos) << b.output;
}

TEST(RenderCli, NoDriverOrUnknownDeviceIsAClearError) {
  TempDir dir;
  auto o = shell_quote((dir.path() / "x.exr").string());
  auto none = run("VK_ICD_FILENAMES=/nonexistent.json VK_DRIVER_FILES=/nonexistent.json " + shell_quote(glint_exe()) +
                  " render --material " + material("lighting.glint", "lamp") + " -o " + o);
  EXPECT_EQ(none.exit_code, 1) << none.output;
  EXPECT_NE(none.output.find("install mesa-vulkan-drivers"), std::string::npos) << none.output;
  auto dev = run_glint("render --material " + material("lighting.glint", "lamp") + " --device nosuchgpu -o " + o);
  EXPECT_EQ(dev.exit_code, 1) << dev.output;
  EXPECT_NE(dev.output.find("no Vulkan device matches 'nosuchgpu'; available: "), std::string::npos) << dev.output;
  EXPECT_NE(dev.output.find("llvmpipe"), std::string::npos) << "lavapipe is always installed";
  EXPECT_FALSE(fs::exists(dir.path() / "x.exr"));
}
