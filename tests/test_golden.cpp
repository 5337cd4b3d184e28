// Golden outputs per backend for a few reviewed variants, in the manner of
// SPIRV-Cross's test suite. Every golden file is also re-validated by the
// real tools, so a reviewed golden can never be an invalid shader.
//
//   test_golden            compare against tests/golden/
//   test_golden --update   regenerate tests/golden/ (review the diff!)
#include <gtest/gtest.h>

#include <fstream>

#include <fmt/format.h>
#include <spirv-tools/libspirv.hpp>

#include "glint/compiler/emit_glsl.hpp"
#include "glint/compiler/variant_compiler.hpp"
#include "support/test_support.hpp"

using namespace glint;
namespace fs = std::filesystem;

namespace {

bool g_update = false;

std::vector<Features> golden_variants() {
  std::vector<Features> out;
  Features chrome;  // lit, mirror reflection with box correction
  chrome.term = {true, true, true, false};
  chrome.reflection = ReflectionMode::mirror;
  chrome.correction = CorrectionKind::box;
  chrome.lights = 1;
  out.push_back(chrome);
  Features tile;  // textured diffuse, blinn, blurred reflection, relaxed
  tile.term = {true, true, true, false};
  tile.textured = {false, true, false, false};
  tile.model = SpecularModel::blinn;
  tile.reflection = ReflectionMode::blurred;
  tile.correction = CorrectionKind::box;
  tile.lights = 2;
  tile.precision = Precision::relaxed;
  out.push_back(tile);
  Features lamp;  // emissive with diffuse: component-wise max
  lamp.term = {false, true, false, true};
  lamp.lights = 1;
  out.push_back(lamp);
  Features mirror;  // environment only, sphere proxy
  mirror.reflection = ReflectionMode::mirror;
  mirror.correction = CorrectionKind::sphere;
  out.push_back(mirror);
  Features tap;  // depth(4) with the distance blur: the Probe block and probe_distance
  tap.term = {true, true, true, false};
  tap.reflection = ReflectionMode::blurred;
  tap.correction = CorrectionKind::depth;
  tap.depth_steps = 4;
  tap.distance_blur = true;
  tap.lights = 1;
  out.push_back(tap);
  Features offset;  // the original's offset(d)
  offset.reflection = ReflectionMode::mirror;
  offset.correction = CorrectionKind::offset;
  out.push_back(offset);
  return out;
}

fs::path golden_dir() { return glint::test::source_dir() / "tests" / "golden"; }

struct GoldenFile {
  fs::path rel;
  std::string text;
};

// All golden files of one variant: GLSL 450 source, SPIR-V disassembly and
// every cross-compiled target.
std::vector<GoldenFile> render(const Features& f) {
  std::vector<GoldenFile> out;
  GlslSource src = emit_glsl(f);
  const std::string n = f.name();
  out.push_back({fs::path("glsl450") / (n + ".vert.glsl"), src.vertex});
  out.push_back({fs::path("glsl450") / (n + ".frag.glsl"), src.fragment});
  BuildStats stats;
  std::string log;
  Variant v{f.key(), n, f};
  VariantArtifacts a = compile_variant(v, CompileOptions{}, stats, log);
  EXPECT_TRUE(a.ok) << log;
  for (Target t : all_targets())
    for (Stage s : {Stage::vertex, Stage::fragment}) {
      std::string blob = a.blobs[fmt::format("{}.{}", target_id(t), stage_name(s))];
      if (t == Target::spirv)
        out.push_back({fs::path("spv") / fmt::format("{}.{}.spvasm", n, stage_name(s)), disassemble_spirv(bytes_to_words(blob))});
      else
        out.push_back({fs::path(target_id(t)) / fmt::format("{}.{}.{}", n, stage_name(s), target_extension(t)), blob});
    }
  out.push_back({fs::path("reflection") / (n + ".json"), a.blobs["reflection.json"]});
  return out;
}

std::string first_difference(const std::string& a, const std::string& b) {
  size_t line = 1, i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) line += a[i++] == '\n';
  return fmt::format("first difference at line {}", line);
}

// Re-validation of a golden file by the tool that consumes it.
void revalidate(const fs::path& rel, const std::string& text, const std::string* partner) {
  const std::string dir = rel.parent_path().string();
  const std::string name = rel.filename().string();
  const Stage stage = name.find(".vert.") != std::string::npos ? Stage::vertex : Stage::fragment;
  if (dir == "spv") {
    spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_0);
    std::vector<uint32_t> words;
    ASSERT_TRUE(tools.Assemble(text, &words, SPV_TEXT_TO_BINARY_OPTION_PRESERVE_NUMERIC_IDS)) << rel;
    auto r = validate_spirv(words);
    EXPECT_TRUE(r.ok) << rel << ": " << r.log;
  } else if (dir == "glsl450") {
    auto r = compile_glsl_to_spirv(text, stage);
    EXPECT_TRUE(r.ok) << rel << ": " << r.log;
  } else if (dir == "hlsl50" || dir == "hlsl60") {
    auto r = compile_hlsl_to_spirv(text, stage);
    EXPECT_TRUE(r.ok) << rel << ": " << r.log;
    if (r.ok) {
      EXPECT_TRUE(validate_spirv(r.words).ok) << rel;
    }
  } else if ((dir == "glsl330" || dir == "essl300") && stage == Stage::vertex && partner) {
    auto r = check_gl_program(text, *partner, dir == "essl300");
    EXPECT_TRUE(r.ok) << rel << ": " << r.log;
  }
  // msl21: no Metal compiler on Linux; compared only.
}

}  // namespace

TEST(Golden, BackendOutputsMatchReviewedFiles) {
  size_t compared = 0;
  for (const Features& f : golden_variants()) {
    SCOPED_TRACE(f.name());
    auto files = render(f);
    for (const auto& g : files) {
      fs::path path = golden_dir() / g.rel;
      if (g_update) {
        fs::create_directories(path.parent_path());
        std::ofstream(path, std::ios::binary) << g.text;
        continue;
      }
      ASSERT_TRUE(fs::exists(path)) << path << " missing: run test_golden --update and review";
      std::string want = glint::test::read_text(path);
      EXPECT_EQ(g.text, want) << g.rel << ": " << first_difference(g.text, want)
                              << " (run test_golden --update if the change is intended)";
      ++compared;
    }
  }
  if (!g_update) {
    EXPECT_EQ(compared, golden_variants().size() * 15);
  }
}

TEST(Golden, GoldenFilesPassTheRealTools) {
  size_t checked = 0;
  for (const auto& e : fs::recursive_directory_iterator(golden_dir())) {
    if (!e.is_regular_file()) continue;
    fs::path rel = fs::relative(e.path(), golden_dir());
    std::string text = glint::test::read_text(e.path());
    std::string partner_text;
    const std::string* partner = nullptr;
    std::string fname = rel.filename().string();
    if (auto pos = fname.find(".vert."); pos != std::string::npos) {
      fs::path frag = e.path().parent_path() / (fname.substr(0, pos) + ".frag." + fname.substr(pos + 6));
      if (fs::exists(frag)) {
        partner_text = glint::test::read_text(frag);
        partner = &partner_text;
      }
    }
    revalidate(rel, text, partner);
    ++checked;
  }
  EXPECT_GE(checked, golden_variants().size() * 15);
  fmt::print("re-validated {} golden files with glslang / spirv-val\n", checked);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--update") g_update = true;
  return RUN_ALL_TESTS();
}
