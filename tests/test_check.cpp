// `glint check SCENE --package DIR` and the scene section of a package: a
// package written for the bathroom scene (write_package with a PackageScene:
// exactly the variants its draws need, its textures, its probe files) is
// complete; with one variant a draw needs deleted, check and the consumer
// API's select both name the draw's material and the missing variant key.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "glint/base/hash.hpp"
#include "glint/cubemap/ktx2.hpp"
#include "glint/compiler/package.hpp"
#include "glint/package/package.hpp"
#include "glint/probes/scene_setup.hpp"
#include "support/test_support.hpp"

using namespace glint;
using namespace glint::test;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

const std::string kScene = (source_dir() / "scenes/bathroom.scene.json").string();

struct ScenePackage {
  TempDir dir;
  fs::path out, package;
  std::optional<probes::ResolvedScene> rs;
  Plan plan;
  std::vector<VariantArtifacts> artifacts;
  PackageScene scene;
  PackageInput input;
};

// What `glint build` will write, assembled from the library calls: the
// draws' variants compiled for every target, the scene's textures, and a
// small test-pattern cube per probe (check verifies presence and hash, not
// the cube's content).
std::unique_ptr<ScenePackage> make_scene_package() {
  auto s = std::make_unique<ScenePackage>();
  std::vector<std::string> errors;
  auto sc = scene::load_scene(kScene, errors);
  if (sc) s->rs = probes::resolve_scene(std::move(*sc), errors);
  if (!s->rs) {
    ADD_FAILURE() << fmt::format("{}", fmt::join(errors, "\n"));
    return s;
  }
  std::vector<probes::SceneDraw> draws = s->rs->draws;
  for (const auto& v : s->rs->scene.views)
    for (auto& d : probes::view_draws(*s->rs, v))
      if (d.is_view_object) draws.push_back(d);
  SceneFilter filter;
  filter.materials.emplace();
  filter.keys.emplace();
  std::set<std::string> seen;
  for (const auto& d : draws) {
    filter.materials->insert(d.material->name);
    filter.keys->insert(d.features.key());
    if (!seen.insert(d.instance->name).second) continue;
    manifest::DrawRecord r;
    r.name = d.instance->name;
    r.material = d.material->name;
    r.key = d.features.key();
    r.lights = d.features.lights;
    r.precision = d.features.precision;
    r.probe = d.probe ? d.probe->name : "";
    s->scene.draws.push_back(r);
  }
  s->plan = plan_variants(s->rs->library.buildable(), filter);
  BuildOptions options;
  if (const char* c = std::getenv("GLINT_CACHE_DIR")) options.cache = fs::path(c);
  BuildStats stats;
  DiagnosticSink sink;
  s->artifacts = build_variants(s->plan, options, stats, sink);
  if (sink.has_errors()) ADD_FAILURE() << dump(sink);
  s->out = s->dir.path() / "out";
  s->package = s->out / "package";
  s->scene.scene = "bathroom.scene.json";
  for (const auto& [name, t] : s->rs->scene.textures)
    s->scene.textures.push_back({name, t.file, t.srgb ? "srgb" : "linear", t.image.width, t.image.height});
  std::set<std::string> probes_used;
  for (const auto& d : draws)
    if (d.reflective() && d.probe) probes_used.insert(d.probe->name);
  for (const auto& name : probes_used) {
    const scene::Probe* p = s->rs->scene.find_probe(name);
    // A small real cube (the test pattern), so render --env package can
    // read it; shipped inside the package, which is self-contained.
    const std::string bytes = cube::encode_ktx2(cube::make_test_pattern(16, 5), cube::Ktx2Options{});
    s->scene.files["probes/" + name + ".ktx2"] = bytes;
    manifest::ProbeRecord pp;
    pp.name = name;
    pp.file = "probes/" + name + ".ktx2";
    pp.file_hash = content_hash(bytes);
    pp.format = "rgba32f";
    pp.face_size = p->face_size;
    pp.levels = 5;
    pp.levels_baked = {0, 3, 4};
    pp.block.center = p->center;
    pp.block.box_min = p->box_min;
    pp.block.box_max = p->box_max;
    pp.block.radius = p->radius;
    pp.block.offset_distance = p->offset_distance;
    s->scene.probes.push_back(pp);
  }
  s->input.library = &s->rs->library;
  s->input.plan = &s->plan;
  s->input.artifacts = &s->artifacts;
  s->input.options = options.compile;
  s->input.scene = &s->scene;
  DiagnosticSink wsink;
  if (!write_package(s->package, s->input, wsink)) ADD_FAILURE() << dump(wsink);
  return s;
}

CommandResult check(const fs::path& package) {
  return run(fmt::format("{} check {} --package {} 2>&1", shell_quote(glint_exe()), shell_quote(kScene),
                         shell_quote(package.string())));
}

}  // namespace

TEST(Check, ACompleteScenePackagePasses) {
  auto s = make_scene_package();
  ASSERT_TRUE(s->rs);
  auto r = check(s->package);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("glint: check: bathroom.scene.json: package complete:"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one summary line:\n" << r.output;
  std::cout << r.output;

  // The scene section: every draw with its variant, the probes with their
  // block values padded to vec4, the textures shipped under their hash.
  std::string error;
  auto pkg = package::Package::open(s->package, error);
  ASSERT_TRUE(pkg) << error;
  EXPECT_EQ(pkg->draws().size(), s->scene.draws.size());
  for (const auto& d : pkg->draws()) {
    // A draw asks for the probe its record names (a reflective one), and
    // gets its own variant and that probe's record.
    package::Query q{d.lights, precision_name(d.precision), std::nullopt};
    if (!d.probe.empty() || d.environment) q.probe = d.probe;
    auto sel = pkg->select(d.material, q, error);
    ASSERT_TRUE(sel) << d.name << ": " << error;
    EXPECT_EQ(sel->variant->key, d.key) << d.name;
    EXPECT_EQ(sel->environment.has_value(), q.probe.has_value()) << d.name;
    if (sel->environment && !d.probe.empty()) {
      EXPECT_EQ(sel->environment->name, d.probe) << d.name;
    }
  }
  const json& probe = pkg->manifest()["probes"][0];
  EXPECT_EQ(probe["block"]["center"].size(), 4u);
  EXPECT_EQ(probe["sampler"]["wrap"], "clamp_to_edge");
  const package::Material* tile = pkg->find_material("glazed_tile");
  ASSERT_TRUE(tile);
  ASSERT_EQ(tile->textures.size(), 1u);
  const package::TextureDescriptor& t = tile->textures[0];
  EXPECT_EQ(t.name, "tile_albedo");
  EXPECT_EQ(t.color_space, "srgb");
  EXPECT_GT(t.width, 0);
  EXPECT_EQ(fs::path(t.file).parent_path(), "textures");
  EXPECT_EQ(read_text(s->package / t.file), read_text(source_dir() / "scenes/tile_albedo.png"));

  // Unchanged, the package is not rewritten (textures/ included in the match).
  const auto before = fs::last_write_time(s->package / "manifest.json");
  DiagnosticSink sink;
  ASSERT_TRUE(write_package(s->package, s->input, sink)) << dump(sink);
  EXPECT_EQ(fs::last_write_time(s->package / "manifest.json"), before);
  // A damaged texture is: the match compares texture bytes too.
  fs::permissions(s->package / t.file, fs::perms::owner_write, fs::perm_options::add);
  std::ofstream(s->package / t.file, std::ios::app) << "x";
  ASSERT_TRUE(write_package(s->package, s->input, sink)) << dump(sink);
  EXPECT_EQ(read_text(s->package / t.file), read_text(source_dir() / "scenes/tile_albedo.png"));

  // render --package draws a scene package's material with its shipped
  // texture and its probe's cube (--env package).
  auto r2 = run(fmt::format("{} render --package {} --material glazed_tile --lights 3 --env package --size 32x32 -o {} 2>&1",
                            shell_quote(glint_exe()), shell_quote(s->package.string()),
                            shell_quote((s->dir.path() / "tile.exr").string())));
  EXPECT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_TRUE(fs::exists(s->dir.path() / "tile.exr"));
}

TEST(Check, AMissingVariantNamesTheDrawMaterialAndKey) {
  auto s = make_scene_package();
  ASSERT_TRUE(s->rs);
  // Delete chrome's variant (drawn by the tap, the towel rail and the ball).
  const std::string key = test::delete_variant(s->package, "chrome");
  ASSERT_FALSE(key.empty());

  auto r = check(s->package);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string line = fmt::format(
      "glint: error: draw 'tap': material 'chrome': the package lacks variant {} (lights 3, precision full, "
      "correction box) (it has: none)\n",
      key);
  EXPECT_NE(r.output.find(line), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("draw 'towel_rail': material 'chrome'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("lacks 5 things the scene needs"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("draw 'sphere_90/ball': material 'chrome'"), std::string::npos) << "a view object, named as in the scene section: " << r.output;
  std::cout << "glint check with chrome's variant deleted:\n" << r.output;

  // The consumer API fails the same way.
  std::string error;
  auto pkg = package::Package::open(s->package, error);
  ASSERT_TRUE(pkg) << error;
  EXPECT_FALSE(pkg->select("chrome", {3, "full", std::nullopt}, error));
  EXPECT_EQ("glint: error: draw 'tap': " + error + "\n", line);
}
