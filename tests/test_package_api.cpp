// The consumer library (glint::package) against packages written by the
// compiler: open and version check, selection and its error, module reads
// checked by hash, the v2 manifest's padded values and descriptors, and the
// one std140 writer: pack_material_block gives the runtime's fill_block bytes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "glint/compiler/package.hpp"
#include "glint/package/package.hpp"
#include "glint/runtime/uniforms.hpp"
#include "glint/runtime/verify.hpp"
#include "support/test_support.hpp"

using namespace glint;
using namespace glint::test;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

struct SamplePackage {
  SampleBuild build;
  TempDir dir;
  fs::path path;
};

// The sample library compiled (SPIR-V and one text target, through the
// tests' cache) and written as a package.
const SamplePackage& sample_package() {
  static SamplePackage* p = [] {
    auto* s = new SamplePackage;
    BuildOptions options;
    options.compile.targets = {Target::spirv, Target::glsl330};
    if (const char* c = std::getenv("GLINT_CACHE_DIR")) options.cache = fs::path(c);
    s->build = build_samples({}, options);
    s->path = s->dir.path() / "pkg";
    PackageInput in;
    in.library = &s->build.library;
    in.plan = &s->build.plan;
    in.artifacts = &s->build.artifacts;
    in.options = options.compile;
    DiagnosticSink sink;
    if (!write_package(s->path, in, sink)) ADD_FAILURE() << dump(sink);
    return s;
  }();
  return *p;
}

package::Package open_sample() {
  std::string error;
  auto p = package::Package::open(sample_package().path, error);
  if (!p) ADD_FAILURE() << error;
  return p ? std::move(*p) : package::Package{};
}

const json* material_block(const json& reflection) {
  for (const auto& b : reflection["uniform_blocks"])
    if (b["block"] == "Material") return &b;
  return nullptr;
}

}  // namespace

TEST(PackageApi, OpensAndRejectsOtherVersions) {
  package::Package p = open_sample();
  EXPECT_EQ(p.manifest()["format_version"], package::kFormatVersion);
  EXPECT_GE(p.materials().size(), 8u);
  EXPECT_EQ(p.targets(), (std::vector<std::string>{"spv", "glsl330"}));
  EXPECT_TRUE(p.draws().empty()) << "a compile package has no scene";

  TempDir other;
  json m = p.manifest();
  m["format_version"] = 1;
  std::ofstream(other.path() / "manifest.json") << m.dump();
  std::string error;
  EXPECT_FALSE(package::Package::open(other.path(), error));
  EXPECT_NE(error.find("format_version 1 is not supported"), std::string::npos) << error;
  EXPECT_FALSE(package::Package::open(other.path() / "nowhere", error));
  EXPECT_NE(error.find("cannot read the manifest"), std::string::npos) << error;
}

TEST(PackageApi, VariantKeysFollowFromTheCanonicalFeatures) {
  package::Package p = open_sample();
  ASSERT_FALSE(p.variants().empty());
  for (const auto& v : p.variants()) EXPECT_EQ(package::variant_key(v.canonical), key_hex(v.key)) << v.name;
}

TEST(PackageApi, SelectsEveryVariantOfEveryMaterialAndReadsItsModules) {
  package::Package p = open_sample();
  size_t selected = 0;
  for (const auto& m : p.materials())
    for (const auto& k : m.variants) {
      const package::Variant* v = p.find_variant(k);
      ASSERT_TRUE(v) << key_hex(k);
      std::string error;
      auto s = p.select(m.name, {v->features.lights, precision_name(v->features.precision), std::nullopt}, error);
      ASSERT_TRUE(s) << error;
      EXPECT_EQ(s->variant->key, k) << m.name;
      for (const char* stage : {"vert", "frag"}) {
        auto spv = p.read_module(*v, "spv", stage, error);
        ASSERT_TRUE(spv) << error;
        EXPECT_EQ(spv->size() % 4, 0u);
        auto glsl = p.read_module(*v, "glsl330", stage, error);
        ASSERT_TRUE(glsl) << error;
        EXPECT_EQ(glsl->rfind(p.manifest()["conventions"]["glsl330"]["version_line"].get<std::string>(), 0), 0u);
      }
      EXPECT_FALSE(p.read_module(*v, "msl21", "frag", error));
      EXPECT_NE(error.find("no modules for target 'msl21'"), std::string::npos) << error;
      ++selected;
    }
  EXPECT_GT(selected, 20u);
}

TEST(PackageApi, SelectNamesTheMissingVariant) {
  package::Package p = open_sample();
  std::string error;
  EXPECT_FALSE(p.select("no_such_material", {}, error));
  EXPECT_NE(error.find("no material 'no_such_material'"), std::string::npos) << error;
  // chrome is box-corrected; the sample build plans up to 4 lights.
  const package::Material* chrome = p.find_material("chrome");
  ASSERT_TRUE(chrome);
  EXPECT_TRUE(chrome->lit);
  EXPECT_FALSE(p.select("chrome", {9, "full", std::nullopt}, error));
  EXPECT_NE(error.find("material 'chrome': the package lacks variant "), std::string::npos) << error;
  EXPECT_NE(error.find(std::string("(lights 9, precision full, correction ") + correction_name(chrome->reflection->correction) + ")"), std::string::npos)
      << error;
}

TEST(PackageApi, ModuleBytesAreCheckedAgainstTheManifest) {
  const SamplePackage& s = sample_package();
  TempDir copy;
  fs::copy(s.path, copy.path() / "pkg", fs::copy_options::recursive);
  std::string error;
  auto p = package::Package::open(copy.path() / "pkg", error);
  ASSERT_TRUE(p) << error;
  const package::Variant& v = p->variants().front();
  const fs::path file = copy.path() / "pkg" / v.targets.at("spv").at("frag").file;
  fs::permissions(file, fs::perms::owner_write, fs::perm_options::add);
  std::ofstream(file, std::ios::app) << "x";
  EXPECT_FALSE(p->read_module(v, "spv", "frag", error));
  EXPECT_NE(error.find("differs from the manifest's"), std::string::npos) << error;
}

TEST(PackageApi, ManifestValuesArePaddedToTheirMemberTypes) {
  package::Package p = open_sample();
  size_t checked = 0;
  for (const auto& m : p.materials())
    for (const auto& [name, u] : m.uniforms.items()) {
      const std::string type = u["type"];
      const json& v = u.contains("value") ? u["value"] : u["default"];
      if (type == "float") {
        EXPECT_TRUE(v.is_number()) << m.name << "." << name;
      }
      if (type == "vec3") {
        EXPECT_EQ(v.size(), 3u) << m.name << "." << name;
      }
      if (type == "vec4") {
        EXPECT_EQ(v.size(), 4u) << m.name << "." << name;
      }
      ++checked;
    }
  EXPECT_GT(checked, 30u);
  // Textures are named with their sampler state; a compile ships no file.
  size_t textures = 0;
  for (const auto& m : p.materials())
    for (const auto& t : m.textures) {
      EXPECT_EQ(t.sampler, t.term + "_texture");
      EXPECT_EQ(t.wrap, "repeat");
      EXPECT_EQ(t.filter, "linear");
      EXPECT_FALSE(t.mipmaps);
      EXPECT_TRUE(t.file.empty());
      ++textures;
    }
  EXPECT_GT(textures, 0u);
}

// The one writer: for every material and each of its variants, the block
// packed from the package equals what the renderer's fill_block writes for
// the material's defaults.
TEST(PackageApi, PackMaterialBlockMatchesTheRuntimesFillBlock) {
  const SamplePackage& s = sample_package();
  package::Package p = open_sample();
  size_t compared = 0;
  for (const auto& pm : p.materials()) {
    const Material* m = s.build.library.find(pm.name);
    ASSERT_TRUE(m) << pm.name;
    for (const auto& k : pm.variants) {
      const package::Variant* v = p.find_variant(k);
      ASSERT_TRUE(v);
      std::string error;
      auto sel = p.select(pm.name, {v->features.lights, precision_name(v->features.precision), std::nullopt}, error);
      ASSERT_TRUE(sel) << error;
      auto refl = p.read_reflection(*v, error);
      ASSERT_TRUE(refl) << error;
      package::Values values;
      values.members["environment_lod"] = {6.0, 5.0 / 6.0, 6.0, 6.0};  // the linear layout of 7 levels
      auto packed = package::pack_material_block(p, *sel, *refl, values, error);
      ASSERT_TRUE(packed) << pm.name << " " << v->name << ": " << error;
      vk::FrameValues frame;
      frame.environment_lod = GlossLod::linear(7);
      const json* block = material_block(*refl);
      ASSERT_TRUE(block);
      auto expected = vk::fill_block(*block, frame, vk::material_values(*m), error);
      ASSERT_TRUE(error.empty()) << error;
      EXPECT_EQ(*packed, expected) << pm.name << " " << v->name;
      ++compared;
    }
  }
  EXPECT_GT(compared, 40u);
}

TEST(PackageApi, PackMaterialBlockTakesParametersAndRefusesUnknownOnes) {
  package::Package p = open_sample();
  const package::Material* withp = nullptr;
  for (const auto& m : p.materials())
    if (!m.params.empty() && m.params[0].type == "float") withp = &m;
  ASSERT_TRUE(withp);
  const package::Variant* v = p.find_variant(withp->variants[0]);
  std::string error;
  auto sel = p.select(withp->name, {v->features.lights, precision_name(v->features.precision), std::nullopt}, error);
  ASSERT_TRUE(sel) << error;
  auto refl = p.read_reflection(*v, error);
  ASSERT_TRUE(refl);
  package::Values values;
  values.members["environment_lod"] = {4.0, 0.75, 4.0, 4.0};
  auto a = package::pack_material_block(p, *sel, *refl, values, error);
  ASSERT_TRUE(a) << error;
  values.params[withp->params[0].name] = {withp->params[0].min + 0.5 * (withp->params[0].max - withp->params[0].min) + 0.01};
  auto b = package::pack_material_block(p, *sel, *refl, values, error);
  ASSERT_TRUE(b) << error;
  EXPECT_NE(*a, *b) << "the parameter " << withp->params[0].name << " feeds the block";
  values.params["no_such_param"] = {1.0};
  EXPECT_FALSE(package::pack_material_block(p, *sel, *refl, values, error));
  EXPECT_NE(error.find("no parameter 'no_such_param'"), std::string::npos) << error;
}

TEST(PackageApi, BlockWriterPacksStd140) {
  const json block = json::parse(R"({"block": "Lighting", "instance": "lighting", "size": 112, "members": [
      {"name": "eye", "type": "vec4", "offset": 0, "size": 16},
      {"name": "lights", "type": "PointLight", "offset": 16, "size": 96, "array": 2, "array_stride": 48,
       "members": [{"name": "position", "type": "vec4", "offset": 0, "size": 16},
                   {"name": "diffuse", "type": "vec4", "offset": 16, "size": 16},
                   {"name": "specular", "type": "vec4", "offset": 32, "size": 16}]}]})");
  package::BlockWriter w(block);
  EXPECT_EQ(w.size(), 112u);
  std::string error;
  EXPECT_TRUE(w.set("eye", {1, 2, 3}, error)) << error;
  EXPECT_TRUE(w.set("lights[1].diffuse", {4, 5, 6, 7}, error)) << error;
  EXPECT_TRUE(w.has("lighting_eye")) << "HLSL's flattened name";
  float f[4];
  std::memcpy(f, w.bytes().data() + 16 + 48 + 16, 16);
  EXPECT_EQ(f[0], 4.0f);
  EXPECT_EQ(f[3], 7.0f);
  std::memcpy(f, w.bytes().data(), 16);
  EXPECT_EQ(f[2], 3.0f);
  EXPECT_EQ(f[3], 0.0f);
  EXPECT_FALSE(w.set("lights[2].diffuse", {1, 2, 3}, error));
  EXPECT_NE(error.find("beyond the array"), std::string::npos) << error;
  EXPECT_FALSE(w.set("eye", {1, 2}, error));
  EXPECT_NE(error.find("takes 4 values, not 2"), std::string::npos) << error;
  EXPECT_FALSE(w.set("nothing", {1}, error));
}
