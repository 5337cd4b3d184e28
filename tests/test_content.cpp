// Real content (docs/scene.md, "Composition" to "Views"): a bathroom
// composed of separate room and product files (one in millimetres with an
// external buffer, one in centimetres with glTF colours and an embedded
// texture, one placed twice) loads with each file read once, its units and
// the narrowest binding applied and the glTF values as used; bad content is
// refused naming the file and field; probes are assigned by the documented
// rule and the environment takes the rest; both content scenes build, with
// pixels per subject, and pass glint check; no view exits 0 empty.
#include <cmath>
#include <fstream>
#include <set>
#include <tuple>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "glint/base/features.hpp"
#include "glint/probes/environment.hpp"
#include "glint/probes/scene_setup.hpp"
#include "glint/scene/scene.hpp"
#include "support/test_support.hpp"

namespace {

using glint::test::TempDir;
using nlohmann::json;
namespace fs = std::filesystem;
using namespace glint;

fs::path scenes_dir() { return test::source_dir() / "scenes"; }
const fs::path kComposed = scenes_dir() / "composed_bathroom.scene.json";

std::string read_bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::string absolute(const std::string& rel) { return (scenes_dir() / rel).lexically_normal().string(); }

// A binding value ("FILE:NAME" or {"material": ...}) with its file absolute.
void absolutize_binding(json& v) {
  json& m = v.is_object() ? v["material"] : v;
  m = absolute(m.get<std::string>());
}

// The composed bathroom with every path absolute, `edit` applied, written
// into `dir`.
fs::path composed_copy(const TempDir& dir, const std::function<void(json&)>& edit = {},
                       const std::string& name = "composed.scene.json") {
  json j = json::parse(read_bytes(kComposed));
  for (auto& [key, f] : j["files"].items()) {
    if (f.is_string()) {
      f = absolute(f.get<std::string>());
      continue;
    }
    f["file"] = absolute(f["file"].get<std::string>());
    if (f.contains("materials"))
      for (auto& [k, b] : f["materials"].items()) absolutize_binding(b);
  }
  for (auto& p : j["placements"])
    if (p.contains("materials"))
      for (auto& [k, b] : p["materials"].items()) absolutize_binding(b);
  for (auto& [k, b] : j["materials"].items()) absolutize_binding(b);
  for (auto& [k, t] : j["textures"].items()) t["file"] = absolute(t["file"].get<std::string>());
  j["asset_root"] = scenes_dir().string();  // the .gltf's buffer lies beside it
  if (edit) edit(j);
  return dir.write(name, j.dump(2));
}

std::string build_command(const fs::path& scene, const fs::path& out) {
  return fmt::format("{} build {} -o {} --max-probe-size 64 --view-scale 0.5 --quiet 2>&1",
                     test::shell_quote(test::glint_exe()), test::shell_quote(scene.string()),
                     test::shell_quote(out.string()));
}

struct Loaded {
  std::optional<scene::Scene> scene;
  std::vector<std::string> errors;
  std::string all() const {
    std::string s;
    for (const auto& e : errors) s += e + "\n";
    return s;
  }
  bool has(const std::string& field, const std::string& text) const {
    for (const auto& e : errors)
      if (e.find(": " + field + ": ") != std::string::npos && e.find(text) != std::string::npos) return true;
    return false;
  }
};

Loaded load(const fs::path& file) {
  Loaded l;
  l.scene = scene::load_scene(file, l.errors);
  return l;
}

const scene::Instance* find(const scene::Scene& s, const std::string& name) {
  for (const auto& i : s.instances)
    if (i.name == name) return &i;
  return nullptr;
}

// The world-space extent of an instance along each axis.
glm::dvec3 world_extent(const scene::Instance& i) {
  const probes::Bounds b = probes::world_bounds(i);
  return b.max - b.min;
}

TEST(Content, ComposedBathroomLoadsEachFileOnceInItsUnits) {
  Loaded l = load(kComposed);
  ASSERT_TRUE(l.scene) << l.all();
  const scene::Scene& s = *l.scene;
  // Four files, each once, though the basin and the tap are placed twice.
  ASSERT_EQ(s.geometry.size(), 4u);
  EXPECT_EQ(std::set<fs::path>(s.geometry.begin(), s.geometry.end()).size(), 4u);
  // The .gltf's external buffer is one of the files the build reads.
  EXPECT_EQ(std::count(s.geometry_files.begin(), s.geometry_files.end(),
                       (scenes_dir() / "composed/tap.bin").lexically_normal()),
            1);

  const scene::Instance* tl = find(s, "tap_left/spout");
  const scene::Instance* tr = find(s, "tap_right/spout");
  ASSERT_TRUE(tl && tr) << "instances named PLACEMENT/NODE";
  EXPECT_EQ(tl->mesh.get(), tr->mesh.get()) << "a file placed twice shares its meshes";
  EXPECT_EQ(tl->placement, "tap_left");
  // The tap is modelled in millimetres: a spout some 10-30 cm long, not metres.
  const glm::dvec3 e = world_extent(*tl);
  const double longest = std::max({e.x, e.y, e.z});
  EXPECT_GT(longest, 0.02);
  EXPECT_LT(longest, 0.5) << "mm units applied";
  // Translations place the two copies 0.84 m apart.
  const glm::dvec3 d = glm::dvec3(tr->world[3]) - glm::dvec3(tl->world[3]);
  EXPECT_NEAR(d.x, 0.84, 1e-9);
  // The cabinet is in centimetres: well under 2 m across.
  const scene::Instance* body = find(s, "cabinet/body");
  ASSERT_TRUE(body);
  const glm::dvec3 be = world_extent(*body);
  EXPECT_LT(std::max({be.x, be.y, be.z}), 2.0);
  EXPECT_GT(std::max({be.x, be.y, be.z}), 0.2);
}

TEST(Content, GltfColoursAndTexturesReachTheDraws) {
  Loaded l = load(kComposed);
  ASSERT_TRUE(l.scene) << l.all();
  const scene::Scene& s = *l.scene;
  // The lacquer body takes its glTF baseColorFactor as its `base`.
  const scene::Instance* body = find(s, "cabinet/body");
  ASSERT_TRUE(body && body->gltf);
  EXPECT_EQ(body->material.name, "lacquer");
  EXPECT_EQ(body->gltf_material, "lacquer");
  ASSERT_TRUE(body->params.count("base"));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(body->params.at("base")[c], body->gltf->data.base_color[c], 1e-6);
  EXPECT_NEAR(body->params.at("base").z, 0.60, 1.0 / 255.0) << "the factor the generator wrote";
  // Both doors sample the embedded oak image, decoded once.
  const scene::Instance* left = find(s, "cabinet/door_left");
  const scene::Instance* right = find(s, "cabinet/door_right");
  ASSERT_TRUE(left && right && left->gltf && right->gltf);
  EXPECT_EQ(left->material.name, "oiled_wood");
  ASSERT_TRUE(left->gltf->base_color_texture) << "the oak texture is decoded";
  EXPECT_EQ(left->gltf->base_color_texture.get(), right->gltf->base_color_texture.get());
  const ImageRGBA& oak = left->gltf->base_color_texture->image;
  EXPECT_GT(oak.width, 1);
  EXPECT_GT(oak.height, 1);
  EXPECT_EQ(left->gltf->base_color_texture->extension, ".png");
  // What the bound materials do not take is a warning, never silence.
  bool lacquer_warned = false;
  for (const auto& w : s.warnings) lacquer_warned = lacquer_warned || (w.find("\"lacquer\"") != std::string::npos &&
                                                                        w.find("does not take") != std::string::npos);
  EXPECT_TRUE(lacquer_warned) << fmt::format("{}", fmt::join(s.warnings, "\n"));
}

TEST(Content, TheNarrowestBindingWins) {
  TempDir dir;
  // A top-level binding for the cabinet's "lacquer" loses to the file's.
  const fs::path file = composed_copy(dir, [](json& j) {
    j["materials"]["lacquer"] = absolute("../materials/ceramics.glint:matte_ceramic");
  });
  Loaded l = load(file);
  ASSERT_TRUE(l.scene) << l.all();
  const scene::Scene& s = *l.scene;
  EXPECT_EQ(find(s, "cabinet/body")->material.name, "lacquer") << "file over top level";
  // The right basin's placement binding (with a parameter) beats the top level.
  const scene::Instance* bl = find(s, "basin_left/bowl");
  const scene::Instance* br = find(s, "basin_right/bowl");
  ASSERT_TRUE(bl && br);
  EXPECT_EQ(bl->material.name, "matte_ceramic");
  EXPECT_EQ(br->material.name, "enamel");
  ASSERT_TRUE(br->params.count("tint"));
  EXPECT_NEAR(br->params.at("tint").y, 0.88, 1e-12);
  EXPECT_EQ(bl->mesh.get(), br->mesh.get()) << "different bindings, one mesh";
}

TEST(Content, BadContentIsRefusedNamingFileAndField) {
  struct Case {
    const char* what;
    std::function<void(json&)> edit;
    std::string field, text;
  };
  const std::vector<Case> cases = {
      {"a unit typo", [](json& j) { j["files"]["tap"]["units"] = "inch"; }, "files.tap.units",
       "did you mean \"in\""},
      {"an unknown unit", [](json& j) { j["files"]["tap"]["units"] = "mn"; }, "files.tap.units", "is not a unit"},
      {"a non-positive factor", [](json& j) { j["files"]["tap"]["units"] = -1; }, "files.tap.units",
       "not a positive factor"},
      {"a placement of a file not listed", [](json& j) { j["placements"][1]["file"] = "basn"; },
       "placements[1].file", "did you mean \"basin\""},
      {"a file missing on disk", [](json& j) { j["files"]["basin"] = "/nonexistent/basin.glb"; }, "files.basin.file",
       "/nonexistent/basin.glb does not exist"},
      {"a params entry the material does not declare",
       [](json& j) { j["placements"][2]["materials"]["ceramic"]["params"] = {{"tnit", {1, 1, 1}}}; },
       "placements[2].materials.ceramic.params.tnit", "did you mean \"tint\""},
      {"a params value of the wrong type",
       [](json& j) { j["placements"][2]["materials"]["ceramic"]["params"] = {{"tint", "blue"}}; },
       "placements[2].materials.ceramic.params.tint", "parameter 'tint' is a color"},
      {"a glTF value a parameter cannot take",
       [](json& j) { j["placements"][2]["materials"]["ceramic"]["params"] = {{"tint", {{"gltf", "roughness"}}}}; },
       "placements[2].materials.ceramic.params.tint", "takes a glTF value of"},
      {"a placement's probe that does not exist", [](json& j) { j["placements"][3]["probe"] = "kitchen"; },
       "placements[3].probe", "kitchen"},
      {"a probe assignment to an unknown probe",
       [](json& j) { j["probe_assignments"] = {{"tap_left/spout", "kitchen"}}; }, "probe_assignments[\"tap_left/spout\"]",
       "no probe is named \"kitchen\""},
      {"two placements of one name", [](json& j) { j["placements"][2]["name"] = "basin_left"; },
       "placements[2].name", "basin_left"},
      {"a placement name that is a path", [](json& j) { j["placements"][1]["name"] = "../x"; },
       "placements[1].name", ""},
      {"a binding of a glTF material the file lacks",
       [](json& j) { j["files"]["cabinet"]["materials"]["lacquerr"] = absolute("../materials/metals.glint:chrome"); },
       "files.cabinet.materials.lacquerr", "is not a material of"},
      {"a rotation that is not a unit quaternion", [](json& j) { j["placements"][1]["rotation"] = {0, 0, 0, 0}; },
       "placements[1].rotation", ""},
  };
  for (const Case& c : cases) {
    TempDir dir;
    Loaded l = load(composed_copy(dir, c.edit));
    EXPECT_FALSE(l.scene) << c.what;
    EXPECT_TRUE(l.has(c.field, c.text)) << c.what << ": expected " << c.field << ": ..." << c.text << "\ngot:\n"
                                        << l.all();
  }
}

TEST(Content, ATextureThatFailsToDecodeInsideAGlbNamesItsImageAndMaterial) {
  TempDir dir;
  std::string glb = read_bytes(scenes_dir() / "composed/cabinet.glb");
  const size_t png = glb.find("\x89PNG");
  ASSERT_NE(png, std::string::npos) << "cabinet.glb embeds a PNG";
  // Keep the signature, overwrite the IHDR chunk: the GLB stays well formed.
  for (size_t i = png + 8; i < png + 40 && i < glb.size(); ++i) glb[i] = char(0x5a);
  const fs::path broken = dir.write("cabinet_broken.glb", glb);
  Loaded l = load(composed_copy(dir, [&](json& j) { j["files"]["cabinet"]["file"] = broken.string(); }));
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has("images[0]", "glTF material \"oak\" does not decode")) << l.all();
  EXPECT_EQ(std::count_if(l.errors.begin(), l.errors.end(),
                          [](const std::string& e) { return e.find("does not decode") != std::string::npos; }),
            1)
      << "once, though both doors sample it\n"
      << l.all();
}

// --- Probe assignment --------------------------------------------------------

scene::Probe probe_at(const std::string& name, glm::dvec3 c, glm::dvec3 lo, glm::dvec3 hi) {
  scene::Probe p;
  p.name = name;
  p.center = c;
  p.box_min = p.influence_min = lo;
  p.box_max = p.influence_max = hi;
  return p;
}

TEST(Content, TheInfluenceRuleTakesTheVolumeThenTheNearestCentre) {
  scene::Scene s;
  s.probes.push_back(probe_at("hall", {0, 1, 0}, {-5, 0, -5}, {5, 3, 5}));
  s.probes.push_back(probe_at("alcove", {3, 1, 0}, {2, 0, -1}, {4, 3, 1}));
  s.probes.push_back(probe_at("far", {20, 1, 0}, {19, 0, -1}, {21, 3, 1}));
  auto box_at = [](glm::dvec3 c) { return probes::Bounds{c - 0.1, c + 0.1}; };
  // Inside only the hall.
  EXPECT_EQ(probes::assigned_probe(s, box_at({-2, 1, 0}))->name, "hall");
  // Inside both: the capture centre nearest the draw's centre wins.
  EXPECT_EQ(probes::assigned_probe(s, box_at({2.9, 1, 0}))->name, "alcove");
  EXPECT_EQ(probes::assigned_probe(s, box_at({2.1, 1, 0.9}))->name, "alcove");
  // Nearest capture centre, but only among the volumes that hold it.
  EXPECT_EQ(probes::assigned_probe(s, box_at({19.5, 1, 0}))->name, "far");
  // Outside every volume: none.
  EXPECT_EQ(probes::assigned_probe(s, box_at({10, 1, 0})), nullptr);
  // Equal distances: the first in scene order.
  s.probes.push_back(probe_at("twin", {-3, 1, 0}, {-5, 0, -5}, {5, 3, 5}));
  s.probes[0].center = {3, 1, 0};
  s.probes[1].influence_min = s.probes[1].influence_max = glm::dvec3(100.0);
  EXPECT_EQ(probes::assigned_probe(s, box_at({0, 1, 0}))->name, "hall");
}

std::optional<probes::ResolvedScene> resolve(const fs::path& file, std::vector<std::string>& errors) {
  auto s = scene::load_scene(file, errors);
  if (!s) return std::nullopt;
  return probes::resolve_scene(std::move(*s), errors);
}

const probes::SceneDraw* draw_of(const probes::ResolvedScene& rs, const std::string& name) {
  for (const auto& d : rs.draws)
    if (d.instance->name == name) return &d;
  return nullptr;
}

// The fuzz harness of the whole scene path (fuzz/fuzz_scene_path.cpp) is
// only as deep as its fixed parts: its seeds must load and resolve, or every
// mutation stops at the first error and resolve_scene and the planner are
// never fuzzed (as happened while its material file did not compile).
TEST(Content, TheScenePathFuzzSeedsReachTheResolver) {
  const fs::path parts = test::source_dir() / "fuzz/scene_parts";
  const fs::path seeds = test::source_dir() / "fuzz/corpus/fuzz_scene_path";
  for (const fs::path seed : {seeds / "full-fixed", seeds / "composed-fixed",
                              test::source_dir() / "fuzz/corpus/fuzz_scene/full.scene.json"}) {
    TempDir dir;
    for (const auto& e : fs::directory_iterator(parts)) fs::copy_file(e.path(), dir.path() / e.path().filename());
    const fs::path file = dir.write("in.scene.json", read_bytes(seed));
    std::vector<std::string> errors;
    auto rs = resolve(file, errors);
    EXPECT_TRUE(rs) << seed << ":\n" << fmt::format("{}", fmt::join(errors, "\n"));
  }
}


// A small lat-long EXR whose colour is a smooth function of direction
// (lat-long convention: phi = 2 pi (u - 0.5), theta = pi v, top row +Y,
// centre -Z, u = 0.75 is +X).
glm::dvec3 sky(const glm::dvec3& d) { return 0.5 + 0.4 * d; }

fs::path write_sky(const TempDir& dir) {
  const int w = 128, h = 64;
  std::vector<float> px(size_t(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double u = (x + 0.5) / w, v = (y + 0.5) / h;
      const double phi = 2 * M_PI * (u - 0.5), theta = M_PI * v;
      const glm::dvec3 d(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
      const glm::dvec3 c = sky(d);
      for (int k = 0; k < 3; ++k) px[(size_t(y) * w + x) * 3 + k] = float(c[k]);
    }
  const fs::path p = dir.path() / "sky.exr";
  auto out = OIIO::ImageOutput::create(p.string());
  EXPECT_TRUE(out);
  OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::FLOAT);
  EXPECT_TRUE(out->open(p.string(), spec));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
  out->close();
  return p;
}

TEST(Content, ReflectiveDrawsTakeTheirProbeThenTheEnvironmentThenAreAnError) {
  TempDir dir;
  std::vector<std::string> errors;
  // As shipped: each tap has its own probe; every other reflective draw
  // lies in the room probe's volume.
  auto rs = resolve(kComposed, errors);
  ASSERT_TRUE(rs) << fmt::format("{}", fmt::join(errors, "\n"));
  size_t reflective = 0;
  for (const auto& d : rs->draws)
    if (d.reflective()) {
      ++reflective;
      ASSERT_TRUE(d.probe) << d.instance->name;
      EXPECT_EQ(d.probe->name, d.instance->placement.rfind("tap_", 0) == 0 ? d.instance->placement : "room");
      EXPECT_FALSE(d.reflects_environment);
    }
  EXPECT_GT(reflective, 4u);

  // An explicit assignment beats the influence rule.
  const fs::path sky_file = write_sky(dir);
  const fs::path two = composed_copy(dir, [&](json& j) {
    j["probes"] = json::array({j["probes"][0]});  // the room probe only
    j["probes"].push_back({{"name", "tap"}, {"center", {-0.42, 0.95, -1.9}},
                           {"box", {{"min", {-0.6, 0.85, -2.0}}, {"max", {-0.2, 1.1, -1.7}}}}, {"face_size", 32}});
    j["placements"][4]["probe"] = "tap";  // tap_right, outside the tap probe's volume
  });
  rs = resolve(two, errors);
  ASSERT_TRUE(rs) << fmt::format("{}", fmt::join(errors, "\n"));
  EXPECT_EQ(draw_of(*rs, "tap_left/spout")->probe->name, "tap") << "its volume holds it; its centre is nearer";
  EXPECT_EQ(draw_of(*rs, "tap_right/spout")->probe->name, "tap") << "the placement's probe";
  EXPECT_EQ(draw_of(*rs, "basin_left/bowl")->probe ? draw_of(*rs, "basin_left/bowl")->probe->name : "", "");

  // No probe, an environment: the draw reflects it, uncorrected.
  const fs::path open = composed_copy(dir, [&](json& j) {
    j.erase("probes");
    j["environment"] = {{"file", sky_file.string()}, {"face_size", 16}};
  });
  errors.clear();
  rs = resolve(open, errors);
  ASSERT_TRUE(rs) << fmt::format("{}", fmt::join(errors, "\n"));
  const probes::SceneDraw* body = draw_of(*rs, "cabinet/body");
  ASSERT_TRUE(body && body->reflective());
  EXPECT_EQ(body->probe, nullptr);
  EXPECT_TRUE(body->reflects_environment);
  EXPECT_EQ(body->features.correction, CorrectionKind::none);
  EXPECT_NE(body->features.reflection, ReflectionMode::off);

  // Neither: an error naming the draw.
  const fs::path none = composed_copy(dir, [](json& j) { j.erase("probes"); });
  errors.clear();
  rs = resolve(none, errors);
  EXPECT_FALSE(rs);
  const std::string all = fmt::format("{}", fmt::join(errors, "\n"));
  EXPECT_NE(all.find("cabinet/body"), std::string::npos) << all;
}

TEST(Content, UncorrectedFeaturesAreTheCorrectedOnesWithoutCorrection) {
  for (Features f : test::feature_sweep()) {
    const Features u = f.uncorrected();
    if (f.reflection == ReflectionMode::off) {
      EXPECT_EQ(u.canonical(), f.canonical());
      continue;
    }
    EXPECT_EQ(u.correction, CorrectionKind::none) << f.canonical();
    EXPECT_EQ(u.reflection, f.reflection);
    EXPECT_EQ(u.lights, f.lights);
    EXPECT_EQ(u.precision, f.precision);
    EXPECT_TRUE(u.consistent(8)) << u.canonical();
    EXPECT_FALSE(u.distance_blur);
    EXPECT_EQ(u.uncorrected(), u) << "idempotent";
  }
}

TEST(Content, TheEnvironmentBakesInTheLatLongConvention) {
  TempDir dir;
  scene::Environment env;
  env.file = write_sky(dir);
  env.label = "sky.exr";
  env.face_size = 32;
  std::string error;
  auto baked = probes::bake_environment(env, 32, 1, {}, error);
  ASSERT_TRUE(baked) << error;
  double worst = 0;
  for (const glm::dvec3 d : {glm::dvec3(1, 0, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0),
                             glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), glm::normalize(glm::dvec3(1, 1, -1)),
                             glm::normalize(glm::dvec3(-0.3, 0.2, 0.9))}) {
    const glm::dvec3 got = probes::environment_radiance(&baked->chain, d);
    worst = std::max(worst, glm::length(got - sky(d)));
  }
  std::cout << "environment: worst |got - expected| over 8 directions " << worst << "\n";
  EXPECT_LT(worst, 0.03);
  EXPECT_EQ(probes::environment_radiance(nullptr, {0, 0, -1}), glm::dvec3(0.0)) << "no environment: black";
}

TEST(Content, TheTruthAndTheCapturesSeeTheEnvironment) {
  // A mirror ball at the probe's centre under a sky, the only geometry far
  // to its side: probe and truth must both see the sky where rays escape,
  // so the uncorrected lookup matches the truth closely (a truth on black
  // would be off by the whole sky).
  TempDir dir;
  const fs::path sky_file = write_sky(dir);
  const json scene = {
      {"glint_scene", 1},
      {"asset_root", scenes_dir().string()},
      {"files", {{"basin", absolute("composed/basin.glb")}}},
      {"placements", json::array({{{"name", "basin"}, {"file", "basin"}, {"translation", {3, 0, 0}}}})},
      {"materials", {{"ceramic", absolute("../materials/ceramics.glint:matte_ceramic")}}},
      {"lights", json::array({{{"name", "l"}, {"position", {0, 3, 0}}}})},
      {"environment", {{"file", sky_file.string()}, {"face_size", 32}}},
      {"probes", json::array({{{"name", "p"}, {"center", {0, 1, 0}},
                               {"box", {{"min", {-20, -20, -20}}, {"max", {20, 20, 20}}}}, {"face_size", 32}}})},
      {"views", json::array({{{"name", "ball"}, {"eye", {0, 1.3, 1.2}}, {"target", {0, 1, 0}}, {"fov", 40},
                              {"size", {64, 48}}, {"subjects", {"ball"}},
                              {"objects", json::array({{{"name", "ball"}, {"mesh", "sphere"}, {"radius", 0.3},
                                                        {"position", {0, 1, 0}}, {"probe", "p"},
                                                        {"material", absolute("../materials/metals.glint:mirror")}}})}}})}};
  const fs::path file = dir.write("sky.scene.json", scene.dump(1));
  const test::CommandResult r = test::run(fmt::format(
      "{} probes {} --report {} --samples 16 --repeats 1 -q 2>&1", test::shell_quote(test::glint_exe()),
      test::shell_quote(file.string()), test::shell_quote((dir.path() / "report").string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json report = json::parse(read_bytes(dir.path() / "report/probes.json"));
  const json& kinds = report["views"][0]["kinds"];
  ASSERT_FALSE(kinds.empty());
  const double rmse = kinds[0]["error"]["rmse"];
  std::cout << "mirror ball under the sky, kind " << kinds[0]["kind"] << ": RMSE " << rmse << " against the truth\n";
  EXPECT_EQ(kinds[0]["kind"], "none");
  EXPECT_LT(rmse, 0.03);
  // The truth (the report picture's first panel) shows the sky in the ball,
  // not black: at the ball's centre the reflection looks back past the eye.
  auto in = OIIO::ImageInput::open((dir.path() / "report/ball.png").string());
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> px(size_t(spec.width) * spec.height * spec.nchannels);
  ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
  const float* centre = &px[(size_t(24) * spec.width + 32) * spec.nchannels];
  std::cout << "truth at the ball's centre: " << centre[0] << " " << centre[1] << " " << centre[2] << "\n";
  EXPECT_GT(centre[0] + centre[1] + centre[2], 0.6f) << "the truth sees the environment";
}

TEST(Content, TheEnvironmentTakesWhatGlintBakeReads) {
  TempDir dir;
  // A synthetic map: no file at all.
  const fs::path synthetic = composed_copy(dir, [](json& j) {
    j.erase("probes");
    j["environment"] = {{"file", "synthetic:sun-centre"}, {"face_size", 16}};
  }, "synthetic.scene.json");
  const test::CommandResult r = test::run(build_command(synthetic, dir.path() / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json report = json::parse(read_bytes(dir.path() / "out/report.json"));
  EXPECT_EQ(report["environment"]["file"], "synthetic:sun-centre");
  EXPECT_TRUE(fs::exists(dir.path() / "out/package/environment/map.ktx2"));
  // A six-face pattern: every face file must be there, and the first
  // missing one is named.
  const std::string pattern = (dir.path() / "sky_{face}.exr").string();
  Loaded l = load(composed_copy(dir, [&](json& j) { j["environment"] = {{"file", pattern}}; }, "faces.scene.json"));
  EXPECT_FALSE(l.scene);
  EXPECT_TRUE(l.has("environment.file", (dir.path() / "sky_px.exr").string() + " does not exist")) << l.all();
}

TEST(Content, ClipPlanesHoldTheSceneWhateverItsSize) {
  // A model 745 m across seen from 1 km: nothing is clipped.
  const probes::Bounds big{{-372.5, 0, -372.5}, {372.5, 200, 372.5}};
  const glm::dvec3 eye(0, 100, 1000);
  const probes::ClipPlanes c = probes::clip_planes(big, eye);
  double far_corner = 0;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 p((i & 1) ? big.max.x : big.min.x, (i & 2) ? big.max.y : big.min.y,
                       (i & 4) ? big.max.z : big.min.z);
    far_corner = std::max(far_corner, glm::length(p - eye));
  }
  EXPECT_GT(c.far, far_corner);
  EXPECT_LT(c.near, probes::distance_to_bounds(eye, big));
  EXPECT_GT(c.near, 0.0);
  // From inside a room: near small, far past the walls.
  const probes::Bounds room{{-1.5, 0, -2}, {1.5, 2.6, 2}};
  const probes::ClipPlanes r = probes::clip_planes(room, {0, 1.6, 1});
  EXPECT_GT(r.far, glm::length(glm::dvec3(-1.5, 0, -2) - glm::dvec3(0, 1.6, 1)));
  EXPECT_LE(r.near, r.far * 1e-3);
}


// --- Object probes -------------------------------------------------------------

TEST(Content, AnObjectProbeIsCapturedAtItsObjectAndTakesItsDraws) {
  std::vector<std::string> errors;
  auto rs = resolve(kComposed, errors);
  ASSERT_TRUE(rs) << fmt::format("{}", fmt::join(errors, "\n"));
  const scene::Probe* room = rs->scene.find_probe("room");
  const scene::Probe* tap = rs->scene.find_probe("tap_left");
  ASSERT_TRUE(room && tap) << "the composed bathroom gives each tap its own probe";
  // C at the centre of the tap's world bounds; the room's box as its proxy.
  const probes::SceneDraw* spout = draw_of(*rs, "tap_left/spout");
  ASSERT_TRUE(spout);
  const probes::Bounds b = probes::world_bounds(*spout->instance);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(tap->center[k], 0.5 * (b.min[k] + b.max[k]), 1e-12);
  EXPECT_EQ(tap->box_min, room->box_min);
  EXPECT_EQ(tap->box_max, room->box_max);
  EXPECT_EQ(tap->offset_distance, room->offset_distance);
  // Its own draws take it; no other draw does (its influence is empty).
  EXPECT_EQ(spout->probe, tap);
  EXPECT_EQ(draw_of(*rs, "tap_right/spout")->probe->name, "tap_right");
  EXPECT_EQ(draw_of(*rs, "basin_left/bowl")->probe, nullptr) << "enamel is not reflective";
  EXPECT_EQ(draw_of(*rs, "cabinet/body")->probe, room);
  EXPECT_EQ(draw_of(*rs, "room/mirror")->probe, room);
  EXPECT_TRUE(tap->leaves_out(*spout->instance));
  EXPECT_FALSE(tap->leaves_out(*draw_of(*rs, "tap_right/spout")->instance));
}

TEST(Content, AnObjectProbeOutsideItsProxyGrowsTheBoxAndSaysSo) {
  TempDir dir;
  // The cabinet moved half through the back wall (z = -2): its centre lies
  // outside the room's box, its probe's proxy, which then grows to hold it.
  const fs::path file = composed_copy(dir, [](json& j) {
    j["placements"][5]["translation"] = {1.05, 0, -2.3};
    j["probes"].push_back({{"name", "cabinet"}, {"at", "cabinet"}, {"box", j["probes"][0]["box"]}});
  });
  std::vector<std::string> errors;
  auto rs = resolve(file, errors);
  ASSERT_TRUE(rs) << fmt::format("{}", fmt::join(errors, "\n"));
  const scene::Probe* p = rs->scene.find_probe("cabinet");
  ASSERT_TRUE(p);
  EXPECT_LT(p->center.z, -2.0);
  EXPECT_LE(p->box_min.z, p->center.z) << "the box holds C";
  bool warned = false;
  for (const auto& w : rs->scene.warnings) warned = warned || w.find("probe 'cabinet': warning") != std::string::npos;
  EXPECT_TRUE(warned);
  EXPECT_EQ(draw_of(*rs, "cabinet/body")->probe, p);
}

TEST(Content, ObjectProbesAreCheckedByName) {
  for (const auto& [edit, field, text] : std::vector<std::tuple<std::function<void(json&)>, std::string, std::string>>{
           {[](json& j) { j["probes"].push_back({{"name", "t"}, {"at", "tap_lefft"}}); }, "probes[3].at",
            "did you mean \"tap_left\""},
           {[](json& j) { j["probes"].push_back({{"name", "t"}, {"at", "tap_left"}, {"center", {0, 1, 0}}}); },
            "probes[3].center", "not both"}}) {
    TempDir dir;
    Loaded l = load(composed_copy(dir, edit));
    EXPECT_FALSE(l.scene);
    EXPECT_TRUE(l.has(field, text)) << l.all();
  }
}

TEST(Content, AutoObjectProbesGiveEveryReflectiveProductItsOwn) {
  auto resolve_with = [](const TempDir& dir, int view_width, const std::string& name) {
    const fs::path file = composed_copy(dir, [&](json& j) {
      j["probes"] = json::array({j["probes"][0]});  // the room probe only
      j["object_probes"] = "auto";
      j["views"] = json::array({{{"name", "basins"}, {"eye", {0.1, 1.45, -0.4}}, {"target", {0.1, 0.85, -1.8}},
                                 {"fov", 55}, {"size", {view_width, view_width * 3 / 4}}}});
    }, name);
    std::vector<std::string> errors;
    auto rs = resolve(file, errors);
    EXPECT_TRUE(rs) << fmt::format("{}", fmt::join(errors, "\n"));
    return rs;
  };
  TempDir dir;
  auto rs = resolve_with(dir, 200, "small.scene.json");
  ASSERT_TRUE(rs);
  std::set<std::string> names;
  for (const auto& p : rs->scene.probes) names.insert(p.name);
  // The reflective products (taps, the enamel basin, the lacquered cabinet);
  // not the matte basin, and not the room's shell, which spans the scene.
  EXPECT_EQ(names, (std::set<std::string>{"room", "tap_left", "tap_right", "basin_right", "cabinet"}));
  for (const auto& p : rs->scene.probes) {
    if (p.name == "room") continue;
    EXPECT_EQ(p.at, p.name);
    EXPECT_GE(p.face_size, 16);
    EXPECT_LE(p.face_size, 1024);
    EXPECT_EQ(p.face_size & (p.face_size - 1), 0) << p.name;
  }
  EXPECT_EQ(draw_of(*rs, "cabinet/body")->probe->name, "cabinet");
  EXPECT_EQ(draw_of(*rs, "room/mirror")->probe->name, "room");
  // A larger picture of the same view asks a larger face of what it shows.
  auto big = resolve_with(dir, 1600, "big.scene.json");
  ASSERT_TRUE(big);
  const int small_face = rs->scene.find_probe("basin_right")->face_size;
  const int big_face = big->scene.find_probe("basin_right")->face_size;
  std::cout << "basin_right's auto face size: " << small_face << " at 200 px wide, " << big_face << " at 1600\n";
  EXPECT_GT(big_face, small_face);
  // The mode is checked.
  Loaded l = load(composed_copy(dir, [](json& j) { j["object_probes"] = "yes"; }));
  EXPECT_TRUE(l.has("object_probes", "give \"auto\" or \"none\"")) << l.all();
}

TEST(Content, AnObjectIsLeftOutOfItsOwnCapture) {
  TempDir dir;
  // A chrome basin alone under a sky, with a probe at it: the bowl's inside
  // faces C, so only leaving the basin out lets every face see the sky
  // alone. A room probe at the same point, beside it, sees the bowl.
  const fs::path sky_file = write_sky(dir);
  const fs::path file = composed_copy(dir, [&](json& j) {
    j["placements"] = json::array(
        {{{"name", "basin"}, {"file", "basin"}, {"materials", {{"ceramic", absolute("../materials/metals.glint:chrome")}}}}});
    j["environment"] = {{"file", sky_file.string()}, {"face_size", 16}};
    j["probes"] = json::array({{{"name", "basin"}, {"at", "basin"}, {"face_size", 16}}});
    j["views"] = json::array({{{"name", "v"}, {"eye", {0, 1.4, 1.0}}, {"target", {0, 0.7, 0}}, {"size", {32, 24}},
                               {"subjects", {"basin"}}}});
  });
  std::vector<std::string> errors;
  auto rs = resolve(file, errors);
  ASSERT_TRUE(rs) << fmt::format("{}", fmt::join(errors, "\n"));
  const glm::dvec3 c = rs->scene.find_probe("basin")->center;
  const fs::path both = composed_copy(dir, [&](json& j) {
    j = json::parse(read_bytes(file));
    j["probes"].push_back({{"name", "room"}, {"center", {c.x, c.y, c.z}},
                           {"box", {{"min", {-3, -1, -3}}, {"max", {3, 3, 3}}}}, {"face_size", 16}});
    j["probe_assignments"] = {{"basin/bowl", "room"}};
  }, "both.scene.json");
  test::CommandResult r = test::run(build_command(file, dir.path() / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* face : {"+X", "-X", "+Y", "-Y", "+Z", "-Z"})
    EXPECT_NE(r.output.find(fmt::format("probe 'basin': warning: its {} face sees no surface", face)), std::string::npos)
        << face << "\n" << r.output;
  r = test::run(build_command(both, dir.path() / "out2"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("probe 'room': warning: its -Y face"), std::string::npos) << "the room probe sees the bowl\n"
                                                                                    << r.output;
}

// --- Whole builds --------------------------------------------------------------


TEST(Content, TheComposedBathroomBuildsWithItsColoursAndPassesCheck) {
  TempDir dir;
  const test::CommandResult r = test::run(build_command(kComposed, dir.path() / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: bound to lacquer"), std::string::npos) << "warnings even under --quiet\n"
                                                                              << r.output;
  const json report = json::parse(read_bytes(dir.path() / "out/report.json"));
  // Every view reports its pixels per subject; every named subject covers some.
  const json scene_file = json::parse(read_bytes(kComposed));
  ASSERT_EQ(report["views"].size(), scene_file["views"].size());
  for (size_t i = 0; i < scene_file["views"].size(); ++i) {
    const json& v = report["views"][i];
    ASSERT_TRUE(v.contains("pixels")) << v.dump();
    for (const auto& [subject, n] : v["pixels"].items())
      std::cout << "view " << v["name"].get<std::string>() << ": " << subject << " " << n << " pixels\n";
    for (const auto& subject : scene_file["views"][i].value("subjects", json::array()))
      EXPECT_GT(v["pixels"].value(subject.get<std::string>(), 0), 0) << subject;
  }
  // The lacquer's base as used equals the glTF factor to 1/255; the oak
  // doors ship their texture.
  bool body = false, door = false;
  for (const auto& d : report["draws"]) {
    const std::string name = d["name"];
    if (name == "cabinet/body") {
      body = true;
      const std::vector<double> base = d["params"]["base"];
      const double expected[3] = {0.10, 0.25, 0.60};
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(base[c], expected[c], 1.0 / 255.0);
      EXPECT_EQ(d["probe"], "room");
    }
    if (name == "cabinet/door_left") {
      door = true;
      EXPECT_FALSE(d["gltf_textures"].empty()) << d.dump();
    }
  }
  EXPECT_TRUE(body && door);
  EXPECT_FALSE(report["warnings"].empty());
  const test::CommandResult c = test::run(fmt::format(
      "{} check {} --package {} 2>&1", test::shell_quote(test::glint_exe()), test::shell_quote(kComposed.string()),
      test::shell_quote((dir.path() / "out/package").string())));
  EXPECT_EQ(c.exit_code, 0) << c.output;
}

TEST(Content, ADrawSamplingAGltfImageItsMaterialLacksSamplesWhiteAndPassesCheck) {
  TempDir dir;
  // The cabinet's lacquer has a colour but no image: bound to oiled_wood,
  // which samples texture(gltf("base_color")), it samples white.
  const fs::path file = composed_copy(dir, [](json& j) {
    j["placements"] = json::array({{{"name", "cabinet"}, {"file", "cabinet"}, {"translation", {1.05, 0, -2.0}}}});
    j["probes"] = json::array({j["probes"][0]});  // the room probe: the taps are not placed
    j["files"]["cabinet"]["materials"]["lacquer"] = absolute("../materials/furniture.glint:oiled_wood");
    j["views"] = json::array({{{"name", "v"}, {"eye", {1.05, 0.9, 0}}, {"target", {1.05, 0.4, -1.8}},
                               {"size", {32, 24}}, {"subjects", {"cabinet"}}}});
  });
  const test::CommandResult r = test::run(build_command(file, dir.path() / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const test::CommandResult c =
      test::run(fmt::format("{} check {} --package {} 2>&1", test::shell_quote(test::glint_exe()),
                            test::shell_quote(file.string()), test::shell_quote((dir.path() / "out/package").string())));
  EXPECT_EQ(c.exit_code, 0) << c.output;
}

TEST(Content, TheProductShotBuildsAroundAThirdPartyModel) {
  const fs::path scene = scenes_dir() / "product_shot.scene.json";
  const fs::path decoded = test::source_dir() / ".cache/assets/decoded";
  for (const char* f : {"bunny.glb", "suzi.glb", "pmndrs.glb", "studio.exr"})
    if (!fs::exists(decoded / f)) GTEST_SKIP() << decoded / f << " is missing: run tools/bootstrap.sh (npm @pmndrs/assets)";
  TempDir dir;
  const test::CommandResult r = test::run(build_command(scene, dir.path() / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json report = json::parse(read_bytes(dir.path() / "out/report.json"));
  ASSERT_TRUE(report.contains("environment"));
  for (const auto& v : report["views"])
    for (const auto& [subject, n] : v["pixels"].items()) EXPECT_GT(n.get<int>(), 0) << subject;
  for (const auto& d : report["draws"])
    if (d["material"] == "chrome") EXPECT_TRUE(d["environment"].get<bool>()) << "no probe: the environment";
  EXPECT_TRUE(fs::exists(dir.path() / "out/package/environment/map.ktx2"));
}

TEST(Content, NoViewExitsZeroEmpty) {
  TempDir dir;
  // A subject behind the camera.
  const fs::path away = composed_copy(dir, [](json& j) {
    j["views"] = json::array({{{"name", "away"}, {"eye", {0, 1.4, -1.0}}, {"target", {0, 1.4, 1.5}},
                               {"size", {64, 48}}, {"subjects", {"cabinet"}}}});
  });
  test::CommandResult r = test::run(build_command(away, dir.path() / "out1"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("view 'away': its subject 'cabinet' covers no pixel"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "out1/report.json"));
  // A view of nothing: one basin, no room, no environment, looking away.
  const fs::path empty = composed_copy(dir, [](json& j) {
    j["placements"] = json::array({{{"name", "basin"}, {"file", "basin"}}});
    j.erase("probes");
    j["views"] = json::array({{{"name", "void"}, {"eye", {0, 1, 3}}, {"target", {0, 1, 10}}, {"size", {32, 24}}}});
  });
  r = test::run(build_command(empty, dir.path() / "out2"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("view 'void': draws nothing"), std::string::npos) << r.output;
}

}  // namespace
