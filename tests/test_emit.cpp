// The emitter's "only live features" promise, proven on the compiled SPIR-V
// through reflection, over a structured sweep of the feature space.
#include <gtest/gtest.h>

#include <set>

#include <fmt/format.h>

#include "glint/base/block_members.hpp"
#include "glint/compiler/emit_glsl.hpp"
#include "glint/compiler/reflection.hpp"
#include "glint/compiler/shader_tools.hpp"
#include "support/test_support.hpp"

using namespace glint;
using json = nlohmann::ordered_json;

namespace {

struct Compiled {
  SpirvWords vs, fs;
  json reflection;
};

Compiled compile(const Features& f) {
  GlslSource src = emit_glsl(f);
  Compiled c;
  auto v = compile_glsl_to_spirv(src.vertex, Stage::vertex);
  auto p = compile_glsl_to_spirv(src.fragment, Stage::fragment);
  EXPECT_TRUE(v.ok) << v.log << src.vertex;
  EXPECT_TRUE(p.ok) << p.log << src.fragment;
  EXPECT_TRUE(validate_spirv(v.words).ok);
  EXPECT_TRUE(validate_spirv(p.words).ok);
  c.vs = v.words;
  c.fs = p.words;
  if (v.ok && p.ok) c.reflection = reflect_variant(c.vs, c.fs);
  return c;
}

const json* block(const json& r, const std::string& name) {
  for (const auto& b : r["uniform_blocks"])
    if (b["block"] == name) return &b;
  return nullptr;
}

bool has_member(const json* b, const std::string& name) {
  if (!b) return false;
  for (const auto& m : (*b)["members"])
    if (m["name"] == name) return true;
  return false;
}

bool has_sampler(const json& r, const std::string& name, int binding) {
  for (const auto& s : r["samplers"])
    if (s["name"] == name && s["binding"] == binding) return true;
  return false;
}

}  // namespace

TEST(Emit, ReflectionShowsOnlyLiveFeatures) {
  auto variants = glint::test::feature_sweep();
  ASSERT_GT(variants.size(), 100u);
  for (const Features& f : variants) {
    SCOPED_TRACE(f.name());
    Compiled c = compile(f);
    const json& r = c.reflection;
    ASSERT_FALSE(r.is_null());
    const json* mat = block(r, "Material");
    ASSERT_NE(mat, nullptr);
    for (Term t : kAllTerms) {
      std::string n = term_name(t);
      EXPECT_EQ(has_member(mat, n + "_color"), f.has(t)) << n;
      if (t != Term::emissive) {
        EXPECT_EQ(has_member(mat, n + "_intensity"), f.has(t)) << n;
      }
      EXPECT_EQ(has_sampler(r, n + "_texture", binding::kTextureBindingBase + int(t)), f.is_textured(t)) << n;
    }
    EXPECT_EQ(has_member(mat, "specular_power"), f.has(Term::specular));
    bool refl = f.reflection != ReflectionMode::off;
    EXPECT_EQ(has_sampler(r, "environment", binding::kEnvironmentBinding), refl) << "sampler only with reflection";
    EXPECT_EQ(has_member(mat, "gloss"), f.reflection == ReflectionMode::blurred);
    // Material and Probe hold exactly the table's live members, in order.
    for (Block b : {Block::material, Block::probe}) {
      const json* blk = block(r, block_name(b));
      std::vector<std::string> want, got;
      for (const BlockMember* m : live_members(b, f)) want.push_back(m->name);
      if (blk)
        for (const auto& m : (*blk)["members"]) got.push_back(m["name"]);
      EXPECT_EQ(got, want) << block_name(b);
      if (blk) {
        EXPECT_EQ((*blk)["instance"], block_instance(b));
        EXPECT_EQ((*blk)["set"], b == Block::material ? binding::kMaterialSet : binding::kFrameSet);
        EXPECT_EQ((*blk)["binding"], b == Block::material ? binding::kMaterialBinding : binding::kProbeBinding);
      }
    }
    const json* probe = block(r, "Probe");
    EXPECT_EQ(probe != nullptr, f.correction != CorrectionKind::none) << "a Probe block exactly for corrected variants";
    EXPECT_EQ(has_member(probe, "radius"), f.correction == CorrectionKind::sphere);
    EXPECT_EQ(has_member(probe, "box_min"), f.correction == CorrectionKind::box || f.correction == CorrectionKind::depth);
    EXPECT_EQ(has_member(probe, "offset_distance"), f.correction == CorrectionKind::offset);
    EXPECT_EQ(has_sampler(r, "probe_distance", binding::kProbeDistanceBinding), f.correction == CorrectionKind::depth);
    for (const auto& s : r["samplers"])
      if (s["name"] == "probe_distance") {
        EXPECT_EQ(s["set"], binding::kMaterialSet);
        EXPECT_EQ(s["dim"], "cube");
      }
    const json* lighting = block(r, "Lighting");
    EXPECT_EQ(lighting != nullptr, f.lit() || f.needs_eye());
    EXPECT_EQ(has_member(lighting, "lights"), f.lit());
    if (f.lit()) {
      for (const auto& m : (*lighting)["members"]) {
        if (m["name"] == "lights") {
          EXPECT_EQ(m["array"], f.lights);
        }
      }
    }
    EXPECT_EQ(has_member(lighting, "eye"), f.needs_eye());
    bool uv = false;
    for (const auto& in : r["vertex_inputs"]) uv |= in["name"] == "in_uv";
    EXPECT_EQ(uv, f.any_texture()) << "uv attribute only when a texture is sampled";
    for (const auto& m : (*mat)["members"]) {
      if (std::string(m["name"]).find("_color") != std::string::npos) {
        EXPECT_EQ(m.contains("relaxed_precision"), f.precision == Precision::relaxed) << m.dump();
      }
    }
  }
}

// The table itself: names unique per block, every id has its row, the
// PointLight fields belong to Lighting, and a variant's Material block is
// never empty.
TEST(BlockMembers, TableIsConsistent) {
  std::set<std::pair<int, std::string>> names;
  for (const BlockMember& m : block_members()) {
    EXPECT_TRUE(names.insert({int(m.block), m.name}).second) << m.name;
    EXPECT_EQ(&member(m.id), &m);
    EXPECT_EQ(find_member(m.block, m.name), &m);
    const std::string type = m.glsl_type;
    if (m.shape == MemberShape::light_array)
      EXPECT_EQ(type, "PointLight") << m.name;
    else
      EXPECT_TRUE(type == "float" || type == "vec3" || type == "vec4" || type == "mat4") << m.name;
    EXPECT_EQ(m.shape == MemberShape::light_field || m.shape == MemberShape::light_array, m.block == Block::lighting &&
                                                                                            m.id != MemberId::lighting_eye)
        << m.name;
  }
  EXPECT_EQ(find_member(Block::material, "center"), nullptr) << "the probe's members are not the material's";
  EXPECT_EQ(find_member(Block::probe, "box_min")->id, MemberId::probe_box_min);
  for_each_feature_point(2, [&](const Features& f) {
    if (f.consistent(2)) {
      EXPECT_FALSE(live_members(Block::material, f).empty()) << f.name();
    }
  });
}

// The N.L gate of docs/method.md §1: a light behind the surface gives no highlight.
TEST(Emit, SpecularIsGatedByNDotL) {
  for (auto model : {SpecularModel::phong, SpecularModel::blinn}) {
    Features f;
    f.term[size_t(Term::specular)] = true;
    f.model = model;
    f.lights = 1;
    EXPECT_NE(emit_glsl(f).fragment.find("float lobe = dot(N, L) > 0.0 ?"), std::string::npos);
  }
}

TEST(Emit, RelaxedPrecisionReachesSpirv) {
  Features f;
  f.term[size_t(Term::diffuse)] = true;
  f.lights = 1;
  f.precision = Precision::relaxed;
  Compiled c = compile(f);
  EXPECT_NE(disassemble_spirv(c.fs).find("RelaxedPrecision"), std::string::npos);
  f.precision = Precision::full;
  Compiled full = compile(f);
  EXPECT_EQ(disassemble_spirv(full.fs).find("RelaxedPrecision"), std::string::npos);
}

TEST(Emit, SourceNamesTheVariant) {
  Features f;
  f.term[size_t(Term::emissive)] = true;
  GlslSource s = emit_glsl(f);
  EXPECT_NE(s.fragment.find(f.name()), std::string::npos);
  EXPECT_NE(s.fragment.find(key_hex(f.key())), std::string::npos);
}
