// The emitter's "only live features" promise, proven on the compiled SPIR-V
// through reflection, over a structured sweep of the feature space.
#include <gtest/gtest.h>

#include <fmt/format.h>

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
    EXPECT_EQ(has_member(mat, "sphere_radius"), f.correction == CorrectionKind::sphere);
    EXPECT_EQ(has_member(mat, "box_min"), f.correction == CorrectionKind::box);
    EXPECT_EQ(has_member(mat, "probe_center"), f.correction != CorrectionKind::none);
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
