// A scene is untrusted input (docs/reliability.md, "Hostile input"): names
// never become paths, every byte a build reads is in its key, the package is
// a trust boundary, and documented maximums fit in memory. Each test here
// failed on the glint before these rules (062fec8), as reliability.md
// records.
#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "glint/base/budget.hpp"
#include "glint/base/manifest.hpp"
#include "glint/base/names.hpp"
#include "glint/package/package.hpp"
#include "glint/scene/scene.hpp"
#include "support/test_support.hpp"

namespace fs = std::filesystem;
using namespace glint;
using json = nlohmann::json;

namespace {

const std::string kSmall = " --max-probe-size 16 --view-scale 0.25 --quiet";
const std::string kSmaller = " --max-probe-size 16 --view-scale 0.5 --quiet";

test::CommandResult glint_build(const fs::path& scene, const fs::path& out, const std::string& options = kSmall) {
  return test::run(test::glint_exe() + " build " + test::shell_quote(scene.string()) + " -o " +
                   test::shell_quote(out.string()) + options);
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

// ---- a small scene of one's own: a triangle in a .glb -----------------------

// A glTF binary: the JSON chunk (padded with spaces) and, when given, the BIN
// chunk (padded with zeros), as the glTF 2.0 specification lays them out.
std::string make_glb(std::string json_text, std::string bin = {}) {
  while (json_text.size() % 4) json_text += ' ';
  while (bin.size() % 4) bin += '\0';
  auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  std::string chunks = u32(uint32_t(json_text.size())) + "JSON" + json_text;
  if (!bin.empty()) chunks += u32(uint32_t(bin.size())) + std::string("BIN\0", 4) + bin;
  return "glTF" + u32(2) + u32(uint32_t(12 + chunks.size())) + chunks;
}

// Three vertices and three 16-bit indices: a triangle facing +Z.
std::string triangle_bin(float x0 = -1.0f) {
  const float p[9] = {x0, -1, 0, 1, -1, 0, 0, 1, 0};
  const uint16_t idx[3] = {0, 1, 2};
  return std::string(reinterpret_cast<const char*>(p), sizeof p) + std::string(reinterpret_cast<const char*>(idx), 6);
}

// The glTF JSON of that triangle, its buffer `buffer` (an object).
std::string triangle_json(const json& buffer, const json& extras = nullptr) {
  json j = {{"asset", {{"version", "2.0"}}},
            {"scene", 0},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes", {{{"name", "tri"}, {"mesh", 0}}}},
            {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}, {"material", 0}}}}}}},
            {"materials", {{{"name", "m"}}}},
            {"buffers", {buffer}},
            {"bufferViews",
             {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}}, {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}}}},
            {"accessors",
             {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}, {"min", {-1, -1, 0}},
               {"max", {1, 1, 0}}},
              {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}}}};
  if (!extras.is_null()) j["extras"] = extras;
  return j.dump();
}

// A scene around `glb` in `dir`: an emissive material, one view.
fs::path triangle_scene(const test::TempDir& dir, const std::string& glb_bytes, const std::function<void(json&)>& edit = {}) {
  dir.write("flat.glint", "material flat { emissive { color: #ff8000; } }\n");
  dir.write("tri.glb", glb_bytes);
  json j = {{"glint_scene", 1},
            {"geometry", "tri.glb"},
            {"materials", {{"m", "flat.glint:flat"}}},
            {"views", {{{"name", "front"}, {"eye", {0, 0, 3}}, {"target", {0, 0, 0}}}}}};
  if (edit) edit(j);
  return dir.write("tri.scene.json", j.dump(2));
}

json report_of(const fs::path& out) { return json::parse(test::read_text(out / "report.json")); }

// ---- bounded parsing -----------------------------------------------------------

TEST(HostileGltf, DeepNestingIsRefusedBeforeAnyParserSeesIt) {
  test::TempDir dir;
  // 20,000 nested arrays in `extras`: tinygltf's JSON reader recursed once
  // per level and overflowed the stack (exit 139 in five commands).
  std::string deep(20000, '[');
  deep += std::string(20000, ']');
  std::string text = triangle_json({{"byteLength", 42}});
  text.insert(text.size() - 1, ",\"extras\":" + deep);
  const fs::path scene = triangle_scene(dir, make_glb(text, triangle_bin()));
  std::vector<std::string> errors;
  EXPECT_FALSE(scene::load_scene(scene, errors));
  EXPECT_NE(joined(errors).find("nests deeper than 64 levels"), std::string::npos) << joined(errors);
  const test::CommandResult r = glint_build(scene, dir.path() / "out");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string quoted = test::shell_quote(scene.string());
  for (const std::string& args : {"check " + quoted + " --package " + test::shell_quote((dir.path() / "none").string()),
                                  "capture " + quoted + " --probe x -o " + test::shell_quote((dir.path() / "c.ktx2").string()),
                                  "probes " + quoted + " --report " + test::shell_quote((dir.path() / "r").string())}) {
    const test::CommandResult c = test::run(test::glint_exe() + " " + args);
    EXPECT_EQ(c.exit_code, 1) << args << ": " << c.output;
  }
  const test::CommandResult render = test::run(test::glint_exe() + " render --material " +
                                               test::shell_quote((dir.path() / "flat.glint").string() + ":flat") +
                                               " --mesh " + test::shell_quote((dir.path() / "tri.glb").string()) +
                                               " -o " + test::shell_quote((dir.path() / "x.exr").string()));
  EXPECT_EQ(render.exit_code, 1) << render.output;
  EXPECT_NE(render.output.find("nests deeper"), std::string::npos) << render.output;
}

// ---- every byte read is keyed ---------------------------------------------------

TEST(HostileGltf, ExternalBuffersAreInputsOfTheBuild) {
  test::TempDir dir;
  dir.write("tri.bin", triangle_bin());
  const fs::path scene = triangle_scene(dir, make_glb(triangle_json({{"uri", "tri.bin"}, {"byteLength", 42}})));
  const fs::path out = dir.path() / "out";
  const test::CommandResult first = glint_build(scene, out);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string key = report_of(out)["inputs"]["key"];
  const json files = report_of(out)["inputs"]["files"];
  EXPECT_NE(std::find(files.begin(), files.end(), json("tri.bin")), files.end()) << files.dump();
  const std::string view = test::read_text(out / "views/front.exr");
  // The buffer changes (the triangle moves), nothing else does: a rebuild,
  // and a fresh view, not "up to date" from the stage cache.
  dir.write("tri.bin", triangle_bin(-0.5f));
  const test::CommandResult second = glint_build(scene, out);
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_NE(report_of(out)["inputs"]["key"].get<std::string>(), key);
  EXPECT_NE(test::read_text(out / "views/front.exr"), view) << "the view still shows the old geometry";
}

TEST(HostileGltf, AnExternalReferenceOutsideTheAssetRootIsRefused) {
  test::TempDir dir;
  for (const char* uri : {"../../../../../../../../etc/passwd", "sub/../../outside.bin", "%2E%2E/outside.bin"}) {
    const fs::path scene = triangle_scene(dir, make_glb(triangle_json({{"uri", uri}, {"byteLength", 42}})));
    std::vector<std::string> errors;
    EXPECT_FALSE(scene::load_scene(scene, errors)) << uri;
    EXPECT_NE(joined(errors).find("outside the asset root"), std::string::npos) << uri << ": " << joined(errors);
  }
  for (const char* uri : {"/etc/passwd", "file:///etc/passwd", "http://example.invalid/x.bin"}) {
    const fs::path scene = triangle_scene(dir, make_glb(triangle_json({{"uri", uri}, {"byteLength", 42}})));
    std::vector<std::string> errors;
    EXPECT_FALSE(scene::load_scene(scene, errors)) << uri;
    EXPECT_NE(joined(errors).find("is absolute"), std::string::npos) << uri << ": " << joined(errors);
  }
  // A declared asset root widens it, and only to itself.
  dir.write("assets/tri.bin", triangle_bin());
  const fs::path scene = triangle_scene(dir, make_glb(triangle_json({{"uri", "assets/tri.bin"}, {"byteLength", 42}})));
  std::vector<std::string> errors;
  EXPECT_TRUE(scene::load_scene(scene, errors)) << joined(errors);
}

// ---- outputs through one door -----------------------------------------------------

TEST(HostileOutputs, BuildIntoASymlinkUpdatesWhatItPointsTo) {
  test::TempDir dir;
  const fs::path scene = triangle_scene(dir, make_glb(triangle_json({{"byteLength", 42}}), triangle_bin()));
  ASSERT_EQ(glint_build(scene, dir.path() / "real").exit_code, 0);
  fs::create_directory_symlink("real", dir.path() / "link");
  const test::CommandResult r = glint_build(scene, dir.path() / "link", kSmaller);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir.path() / "link")) << "the link was replaced by a directory";
  EXPECT_EQ(report_of(dir.path() / "real")["options"]["view_scale"], 0.5) << "the build the link points to is stale";
}

TEST(HostileOutputs, AnOutputThatIsNotADirectoryIsNamedAndKept) {
  test::TempDir dir;
  const fs::path scene = triangle_scene(dir, make_glb(triangle_json({{"byteLength", 42}}), triangle_bin()));
  dir.write("plain", "keep me");
  test::CommandResult r = glint_build(scene, dir.path() / "plain");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("refusing to overwrite: it is a file, not a directory"), std::string::npos) << r.output;
  EXPECT_EQ(test::read_text(dir.path() / "plain"), "keep me");
  ASSERT_EQ(::mkfifo((dir.path() / "fifo").c_str(), 0600), 0);
  r = test::run("timeout 60 " + test::glint_exe() + " build " + test::shell_quote(scene.string()) + " -o " +
                test::shell_quote((dir.path() / "fifo").string()) + kSmall);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("is a FIFO"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_fifo(dir.path() / "fifo"));
}

TEST(HostileOutputs, ADeviceOrFifoIsNamedForWhatItIs) {
  test::TempDir dir;
  // /dev/zero as a map: OpenImageIO's IFF reader used to seek through it forever.
  const test::CommandResult zero =
      test::run("timeout 60 " + test::glint_exe() + " bake /dev/zero -o " + test::shell_quote((dir.path() / "z.ktx2").string()));
  EXPECT_EQ(zero.exit_code, 1) << zero.output;
  EXPECT_NE(zero.output.find("is a character device"), std::string::npos) << zero.output;
  // A FIFO as a texture, a directory as the geometry: said, not "does not exist".
  ASSERT_EQ(::mkfifo((dir.path() / "pipe.png").c_str(), 0600), 0);
  fs::create_directory(dir.path() / "folder.glb");
  const fs::path scene = triangle_scene(dir, make_glb(triangle_json({{"byteLength", 42}}), triangle_bin()), [](json& j) {
    j["textures"] = {{"t", {{"file", "pipe.png"}}}};
  });
  std::vector<std::string> errors;
  EXPECT_FALSE(scene::load_scene(scene, errors));
  EXPECT_NE(joined(errors).find("textures.t.file: file"), std::string::npos) << joined(errors);
  EXPECT_NE(joined(errors).find("is a FIFO"), std::string::npos) << joined(errors);
  const fs::path folder = triangle_scene(dir, make_glb(triangle_json({{"byteLength", 42}}), triangle_bin()),
                                         [](json& j) { j["geometry"] = "folder.glb"; });
  errors.clear();
  EXPECT_FALSE(scene::load_scene(folder, errors));
  EXPECT_NE(joined(errors).find("is a directory"), std::string::npos) << joined(errors);
}

// ---- the package as a trust boundary ----------------------------------------------

// A package of the sample metals, and its manifest to edit.
struct MetalPackage {
  test::TempDir dir;
  fs::path path = dir.path() / "pkg";
  MetalPackage() {
    const test::CommandResult r = test::run(test::glint_exe() + " compile " +
                                            test::shell_quote((test::source_dir() / "materials/metals.glint").string()) +
                                            " -o " + test::shell_quote(path.string()) + " --targets spv,essl300 --no-cache -q");
    EXPECT_EQ(r.exit_code, 0) << r.output;
  }
  nlohmann::ordered_json manifest() const {
    return nlohmann::ordered_json::parse(test::read_text(path / "manifest.json"));
  }
  // Writes an edited manifest; `reseal`: with its hash made right again, as
  // a tool that rewrites manifests would, so only the other checks are left.
  void write(nlohmann::ordered_json m, bool reseal) const {
    if (reseal) manifest::seal(m);
    std::ofstream(path / "manifest.json") << m.dump(2) << "\n";
  }
};

TEST(HostilePackage, AnEditedManifestIsRefused) {
  MetalPackage p;
  auto m = p.manifest();
  // A uniform value edited by hand (or flipped by a bad copy).
  for (auto& mat : m["materials"])
    for (auto& [name, u] : mat["uniforms"].items())
      if (u.contains("value") && u["value"].is_number()) u["value"] = u["value"].get<double>() + 0.5;
  p.write(m, false);
  std::string error;
  EXPECT_FALSE(package::Package::open(p.path, error));
  EXPECT_NE(error.find("was changed after glint wrote it"), std::string::npos) << error;
}

TEST(HostilePackage, AMaterialRepointedAtAnotherVariantsModuleIsRefused) {
  MetalPackage p;
  auto m = p.manifest();
  ASSERT_GE(m["variants"].size(), 2u);
  // The first variant's fragment module swapped for the second's, hash and
  // size consistent: a manifest that still checks out file by file.
  m["variants"][0]["targets"]["spv"]["frag"] = m["variants"][1]["targets"]["spv"]["frag"];
  p.write(m, true);
  std::string error;
  auto pkg = package::Package::open(p.path, error);
  ASSERT_TRUE(pkg) << error;
  const package::Variant& v = pkg->variants()[0];
  EXPECT_FALSE(pkg->read_module(v, "spv", "frag", error));
  EXPECT_NE(error.find("at another variant's module"), std::string::npos) << error;
  EXPECT_TRUE(pkg->read_module(v, "spv", "vert", error)) << error;
  // The same for a text module.
  m["variants"][0]["targets"]["essl300"]["vert"] = m["variants"][1]["targets"]["essl300"]["vert"];
  p.write(m, true);
  pkg = package::Package::open(p.path, error);
  ASSERT_TRUE(pkg) << error;
  EXPECT_FALSE(pkg->read_module(pkg->variants()[0], "essl300", "vert", error));
  EXPECT_NE(error.find("at another variant's module"), std::string::npos) << error;
  // And a variant record whose features were edited to another's.
  m = p.manifest();
  m["variants"][0]["canonical"] = m["variants"][1]["canonical"];
  p.write(m, true);
  EXPECT_FALSE(package::Package::open(p.path, error));
  EXPECT_NE(error.find("hash to"), std::string::npos) << error;
}

TEST(HostilePackage, AModulePathOutsideThePackageIsRefused) {
  MetalPackage p;
  p.dir.write("outside/moved.spv", test::read_text(p.path / p.manifest()["variants"][0]["targets"]["spv"]["frag"]["file"].get<std::string>()));
  for (const std::string& path : std::vector<std::string>{"../outside/moved.spv", (p.dir.path() / "outside/moved.spv").string(),
                                                          "modules/../../outside/moved.spv"}) {
    auto m = p.manifest();
    m["variants"][0]["targets"]["spv"]["frag"]["file"] = path;
    p.write(m, true);
    std::string error;
    auto pkg = package::Package::open(p.path, error);
    ASSERT_TRUE(pkg) << error;
    EXPECT_FALSE(pkg->read_module(pkg->variants()[0], "spv", "frag", error)) << path;
    EXPECT_NE(error.find("is not a file inside the package"), std::string::npos) << error;
  }
  // A symlink inside the package that leads out of it, likewise.
  fs::create_symlink(p.dir.path() / "outside/moved.spv", p.path / "modules/link.spv");
  auto m = p.manifest();
  m["variants"][0]["targets"]["spv"]["frag"]["file"] = "modules/link.spv";
  p.write(m, true);
  std::string error;
  auto pkg = package::Package::open(p.path, error);
  ASSERT_TRUE(pkg) << error;
  EXPECT_FALSE(pkg->read_module(pkg->variants()[0], "spv", "frag", error));
  EXPECT_NE(error.find("is not a file inside the package"), std::string::npos) << error;
}

// ---- maximums that fit ------------------------------------------------------------------

TEST(Budget, SizesParseAndEstimatesCompare) {
  EXPECT_EQ(parse_bytes("16G"), uint64_t(16) << 30);
  EXPECT_EQ(parse_bytes("512MiB"), uint64_t(512) << 20);
  EXPECT_EQ(parse_bytes("1000"), 1000u);
  EXPECT_EQ(parse_bytes("1.5K"), 1536u);
  for (const char* bad : {"", "G", "12X", "-1G", "1e30T", "nan"}) EXPECT_FALSE(parse_bytes(bad)) << bad;
  EXPECT_EQ(over_budget("x", 10, 10), "");
  EXPECT_NE(over_budget("probe 'p'", 11, 10).find("probe 'p' needs about 11 B, over the memory budget of 10 B"),
            std::string::npos);
}

// A documented maximum that does not fit is refused before any work, naming
// what asked for it and what it would need (it used to run 81 s to 7.3 GB and
// end in std::bad_alloc, or in a failed vkAllocateMemory, naming nothing).
TEST(Budget, MaximumsThatDoNotFitAreRefusedBeforeAnyWork) {
  test::TempDir dir;
  const fs::path probe = test::bathroom_copy(dir.path() / "p", [](json& j) { j["probes"][0]["face_size"] = 4096; });
  test::CommandResult r = glint_build(probe, dir.path() / "out1", " --probe-quality 64 --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("probe 'bathroom' (4096² faces, captured and baked) needs about 18.1 GiB, over the memory "
                          "budget of 8.0 GiB"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "out1"));
  const fs::path view = test::bathroom_copy(dir.path() / "v", [](json& j) { j["views"][0]["size"] = {8192, 8192}; });
  r = glint_build(view, dir.path() / "out2", " --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("view 'wall_mirror' (8192×8192) needs about 11.0 GiB"), std::string::npos) << r.output;
  r = test::run(test::glint_exe() + " bake " + test::shell_quote((test::source_dir() / "scenes/tile_albedo.png").string()) +
                " -o " + test::shell_quote((dir.path() / "b.ktx2").string()) + " --size 8192");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("baking 8192² faces needs about 24.0 GiB"), std::string::npos) << r.output;
  r = test::run(test::glint_exe() + " render --material " +
                test::shell_quote((test::source_dir() / "materials/metals.glint").string() + ":chrome") + " -o " +
                test::shell_quote((dir.path() / "r.exr").string()) + " --size 8192x8192");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("the render (8192×8192) needs about 11.0 GiB"), std::string::npos) << r.output;
}

TEST(Budget, TheBudgetIsTheUsersToSet) {
  test::TempDir dir;
  const fs::path scene = triangle_scene(dir, make_glb(triangle_json({{"byteLength", 42}}), triangle_bin()));
  // The environment lowers it below a 40×30 view; the option raises it again.
  test::CommandResult r = test::run("GLINT_MEMORY_BUDGET=100K " + test::glint_exe() + " build " +
                                    test::shell_quote(scene.string()) + " -o " +
                                    test::shell_quote((dir.path() / "out").string()) + kSmall);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("view 'front' (40×30) needs about"), std::string::npos) << r.output;
  r = test::run("GLINT_MEMORY_BUDGET=100K " + test::glint_exe() + " build " + test::shell_quote(scene.string()) +
                " -o " + test::shell_quote((dir.path() / "out").string()) + kSmall + " --memory-budget 1G");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  r = test::run(test::glint_exe() + " build " + test::shell_quote(scene.string()) + " -o " +
                test::shell_quote((dir.path() / "out").string()) + " --memory-budget lots");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("'lots' is not a size"), std::string::npos) << r.output;
}

// ---- messages ----------------------------------------------------------------------

TEST(HostileMessages, AnUnreadableGlbStopsItsFollowOnErrors) {
  test::TempDir dir;
  const fs::path scene = triangle_scene(dir, std::string("glTF\x02\0\0\0garbage", 15));
  std::vector<std::string> errors;
  EXPECT_FALSE(scene::load_scene(scene, errors));
  EXPECT_EQ(joined(errors).find("is not a material of the .glb"), std::string::npos) << joined(errors);
  EXPECT_LE(errors.size(), 2u) << joined(errors);
}

TEST(HostileMessages, AStrayReportJsonIsNamed) {
  test::TempDir dir;
  dir.write("out/report.json", "{\"mine\": true}");
  const fs::path scene = triangle_scene(dir, make_glb(triangle_json({{"byteLength", 42}}), triangle_bin()));
  const test::CommandResult r = glint_build(scene, dir.path() / "out");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("its report.json is not a glint build report"), std::string::npos) << r.output;
  EXPECT_EQ(test::read_text(dir.path() / "out/report.json"), "{\"mine\": true}");
}

TEST(HostileMessages, AMaterialPathToANonGlintFileIsNamedAtItsField) {
  test::TempDir dir;
  const fs::path scene = triangle_scene(dir, make_glb(triangle_json({{"byteLength", 42}}), triangle_bin()),
                                        [](json& j) { j["materials"]["m"] = "tri.glb:flat"; });
  std::vector<std::string> errors;
  EXPECT_FALSE(scene::load_scene(scene, errors));
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors[0].find("materials.m: "), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("does not compile"), std::string::npos) << errors[0];
  EXPECT_LE(errors.size(), 12u) << "a binary file explained once, its first errors only";
}

}  // namespace
