// Planner: constant folding, the funnel, filters, ordering. Pure: no backend.
#include <gtest/gtest.h>

#include "glint/compiler/planner.hpp"
#include "support/test_support.hpp"

using namespace glint;
using glint::test::analyze_text;
using glint::test::dump;

namespace {
struct Fixture {
  DiagnosticSink sink;
  Library lib;
  explicit Fixture(const std::string& src) : lib(analyze_text(src, sink)) {
    EXPECT_FALSE(sink.has_errors()) << dump(sink);
  }
  Features fold(const std::string& name) const { return fold_material(*lib.find(name)); }
};
constexpr uint64_t kAxisProduct(int max_lights) {
  // 4 terms on/off, 4 texture flags, 2 models, 3 reflection modes,
  // 21 corrections (none, offset, sphere, box, depth(0..16)), 2 blur modes,
  // 0..max lights, 2 precisions.
  return 16ull * 16 * 2 * 3 * 21 * 2 * uint64_t(max_lights + 1) * 2;
}
}  // namespace

TEST(Fold, ConstantZeroColourRemovesTerm) {
  Fixture f("material m { ambient { color: #000000; } diffuse { color: #ffffff; } }");
  Features x = f.fold("m");
  EXPECT_FALSE(x.has(Term::ambient));
  EXPECT_TRUE(x.has(Term::diffuse));
}

TEST(Fold, ConstantZeroIntensityRemovesTerm) {
  Fixture f("material m { specular { intensity: 0; } diffuse { } }");
  EXPECT_FALSE(f.fold("m").has(Term::specular));
}

TEST(Fold, ZeroFactorOnTextureRemovesTerm) {
  Fixture f("material m { diffuse { color: texture(\"t\") * rgb(0, 0, 0); } ambient {} }");
  EXPECT_FALSE(f.fold("m").has(Term::diffuse));
  EXPECT_FALSE(f.fold("m").is_textured(Term::diffuse));
}

TEST(Fold, ParameterKeepsFeatureLive) {
  Fixture f(R"(material m {
    param k: float = 0 in [0, 1];
    param black: color = #000000;
    ambient { color: black; }
    reflect { reflectance: k; gloss: 1; }
  })");
  Features x = f.fold("m");
  EXPECT_TRUE(x.has(Term::ambient)) << "a parameter with default 0 may be set at run time";
  EXPECT_EQ(x.reflection, ReflectionMode::mirror);
}

TEST(Fold, ReflectanceZeroRemovesReflection) {
  Fixture f("material m { diffuse {} reflect { reflectance: 0; correction: sphere; } }");
  Features x = f.fold("m");
  EXPECT_EQ(x.reflection, ReflectionMode::off);
  EXPECT_EQ(x.correction, CorrectionKind::none);
}

TEST(Fold, ReflectanceOneFoldsLocalTermsAway) {
  Fixture f("material m { diffuse {} specular {} emissive {} reflect { reflectance: 1; } }");
  Features x = f.fold("m");
  EXPECT_FALSE(x.has(Term::diffuse));
  EXPECT_FALSE(x.has(Term::specular));
  EXPECT_FALSE(x.has(Term::emissive));
  EXPECT_EQ(x.reflection, ReflectionMode::mirror);
  EXPECT_FALSE(x.lit());
}

TEST(Fold, GlossSelectsMirrorOrBlurred) {
  Fixture f(R"(material mirror { reflect { gloss: 1; } }
    material blurred { reflect { gloss: 0.99; } }
    material param_gloss { param g: float = 1 in [0, 1]; reflect { gloss: g; } })");
  EXPECT_EQ(f.fold("mirror").reflection, ReflectionMode::mirror);
  EXPECT_EQ(f.fold("blurred").reflection, ReflectionMode::blurred);
  EXPECT_EQ(f.fold("param_gloss").reflection, ReflectionMode::blurred) << "a gloss parameter needs the blur path";
}

TEST(Fold, TextureAndModelAxes) {
  Fixture f("material m { specular { color: texture(\"s\"); model: blinn; } reflect { reflectance: 0.5; correction: box; } }");
  Features x = f.fold("m");
  EXPECT_TRUE(x.is_textured(Term::specular));
  EXPECT_EQ(x.model, SpecularModel::blinn);
  EXPECT_EQ(x.correction, CorrectionKind::box);
  EXPECT_EQ(x.depth_steps, 0);
}

TEST(Fold, DepthStepsAndDistanceBlur) {
  Fixture f(R"(material d { reflect { gloss: 0.5; correction: depth; blur: distance; } }
    material d9 { reflect { correction: depth(9); } }
    material mirror_blur { reflect { gloss: 1; correction: box; blur: distance; } })");
  Features d = f.fold("d");
  EXPECT_EQ(d.correction, CorrectionKind::depth);
  EXPECT_EQ(d.depth_steps, 4) << "depth means depth(4)";
  EXPECT_TRUE(d.distance_blur);
  EXPECT_EQ(f.fold("d9").depth_steps, 9);
  EXPECT_FALSE(f.fold("d9").distance_blur);
  EXPECT_FALSE(f.fold("mirror_blur").distance_blur) << "a mirror has no blur to correct";
  Plan p = plan_variants({f.lib.find("d")}, {});
  EXPECT_EQ(p.materials[0].valid, 2u) << "unlit: two precisions, one depth and blur point";
  for (const auto& v : p.variants) {
    EXPECT_EQ(v.features.depth_steps, 4);
    EXPECT_TRUE(v.features.distance_blur);
  }
}

// Existing features keep their canonical strings (and so their keys); the
// new axes show only when not at their default.
TEST(Features, CanonicalStringsOfOldFeaturesAreUnchanged) {
  Features x;
  x.term = {true, true, true, false};
  x.textured = {false, true, false, false};
  x.reflection = ReflectionMode::blurred;
  x.correction = CorrectionKind::box;
  x.lights = 2;
  EXPECT_EQ(x.canonical(), "a1d1s1e0|t0100|m=phong|r=blurred|c=box|l=2|p=full");
  x.distance_blur = true;
  EXPECT_EQ(x.canonical(), "a1d1s1e0|t0100|m=phong|r=blurred|c=box|l=2|p=full|b=distance");
  EXPECT_EQ(x.name(), "amb.dif-tex.spec-phong.refl-blur-box-dist.l2.fp32");
  x.distance_blur = false;
  x.correction = CorrectionKind::depth;
  x.depth_steps = 4;
  EXPECT_EQ(x.canonical(), "a1d1s1e0|t0100|m=phong|r=blurred|c=depth4|l=2|p=full");
  EXPECT_EQ(x.name(), "amb.dif-tex.spec-phong.refl-blur-depth4.l2.fp32");
  x.correction = CorrectionKind::offset;
  x.depth_steps = 0;
  EXPECT_EQ(x.canonical(), "a1d1s1e0|t0100|m=phong|r=blurred|c=offset|l=2|p=full");
}

TEST(Plan, FunnelCountsForLitMaterial) {
  Fixture f("material m { diffuse {} }");
  Plan p = plan_variants({f.lib.find("m")}, {});
  ASSERT_EQ(p.materials.size(), 1u);
  EXPECT_EQ(p.materials[0].space, kAxisProduct(kDefaultMaxLights));
  EXPECT_EQ(p.materials[0].valid, uint64_t(kDefaultMaxLights) * 2) << "light counts x precisions";
  EXPECT_EQ(p.materials[0].variants.size(), p.materials[0].valid);
}

TEST(Plan, UnlitMaterialHasNoLightAxis) {
  Fixture f("material m { ambient {} emissive {} }");
  Plan p = plan_variants({f.lib.find("m")}, {});
  EXPECT_EQ(p.materials[0].valid, 2u);
  for (const auto& v : p.variants) EXPECT_EQ(v.features.lights, 0);
}

TEST(Plan, MaxLightsOption) {
  Fixture f("material m { diffuse {} }");
  Plan p = plan_variants({f.lib.find("m")}, {}, PlanOptions{7});
  EXPECT_EQ(p.materials[0].space, kAxisProduct(7));
  EXPECT_EQ(p.materials[0].valid, 14u);
  int max_seen = 0;
  for (const auto& v : p.variants) max_seen = std::max(max_seen, v.features.lights);
  EXPECT_EQ(max_seen, 7);
}

TEST(Plan, SceneFilterNarrowsSelection) {
  Fixture f("material a { diffuse {} }\nmaterial b { specular {} }\nmaterial c { ambient {} }");
  std::vector<const Material*> mats{f.lib.find("a"), f.lib.find("b"), f.lib.find("c")};
  SceneFilter filter;
  filter.light_counts = std::set<int>{2};
  filter.precisions = std::set<Precision>{Precision::full};
  filter.materials = std::set<std::string>{"a", "c"};
  Plan p = plan_variants(mats, filter);
  ASSERT_EQ(p.materials.size(), 3u);
  EXPECT_EQ(p.materials[0].variants.size(), 1u);
  EXPECT_EQ(p.materials[1].variants.size(), 0u) << "b is not in the scene";
  EXPECT_EQ(p.materials[1].valid, 8u) << "valid is counted before the filter";
  EXPECT_EQ(p.materials[2].variants.size(), 1u) << "unlit c ignores the light filter";
  ASSERT_EQ(p.variants.size(), 2u);
  for (const auto& v : p.variants) EXPECT_EQ(v.features.precision, Precision::full);
}

TEST(Plan, KeyFilterSelectsExactVariants) {
  Fixture f("material a { diffuse {} }");
  Plan all = plan_variants({f.lib.find("a")}, {});
  SceneFilter filter;
  filter.keys = std::set<uint64_t>{all.variants[3].key};
  Plan one = plan_variants({f.lib.find("a")}, filter);
  ASSERT_EQ(one.variants.size(), 1u);
  EXPECT_EQ(one.variants[0].key, all.variants[3].key);
}

TEST(Plan, SharedVariantsAreUniqueAndSorted) {
  Fixture f("material a { diffuse { color: #ff0000; } }\nmaterial b { diffuse { color: #00ff00; } }");
  Plan p = plan_variants({f.lib.find("b"), f.lib.find("a")}, {});
  EXPECT_EQ(p.variants.size(), 8u) << "a and b differ only in uniform values";
  for (size_t i = 1; i < p.variants.size(); ++i) EXPECT_LT(p.variants[i - 1].key, p.variants[i].key);
  EXPECT_EQ(p.materials[0].material, "a") << "materials sorted by name";
  EXPECT_EQ(p.materials[0].variants, p.materials[1].variants);
  EXPECT_NE(p.find(p.variants[5].key), nullptr);
  EXPECT_EQ(p.find(12345), nullptr);
}

TEST(Plan, IsDeterministic) {
  DiagnosticSink sink;
  LoadOptions o;
  auto lib = analyze(load_sources(glint::test::sample_files(), o, sink), sink);
  ASSERT_FALSE(sink.has_errors());
  Plan p1 = plan_variants(lib.buildable(), {});
  auto rev = lib.buildable();
  std::reverse(rev.begin(), rev.end());
  Plan p2 = plan_variants(rev, {});
  ASSERT_EQ(p1.variants.size(), p2.variants.size());
  for (size_t i = 0; i < p1.variants.size(); ++i) EXPECT_EQ(p1.variants[i].key, p2.variants[i].key);
}

TEST(Features, KeysAndNamesAreDistinctOverTheValidSpace) {
  // Every consistent point must have its own key and its own name.
  std::set<uint64_t> keys;
  std::set<std::string> names;
  size_t consistent = 0;
  uint64_t space = for_each_feature_point(4, [&](const Features& x) {
    if (!x.consistent(4)) return;
    ++consistent;
    keys.insert(x.key());
    names.insert(x.name());
  });
  EXPECT_EQ(space, kAxisProduct(4));
  EXPECT_GT(consistent, 1000u);
  EXPECT_EQ(keys.size(), consistent);
  EXPECT_EQ(names.size(), consistent);
}

TEST(Features, InconsistentPointsAreRejected) {
  Features x;
  x.term[size_t(Term::ambient)] = true;
  EXPECT_TRUE(x.consistent(4));
  Features tex_without_term = x;
  tex_without_term.textured[size_t(Term::diffuse)] = true;
  EXPECT_FALSE(tex_without_term.consistent(4));
  Features lights_unlit = x;
  lights_unlit.lights = 1;
  EXPECT_FALSE(lights_unlit.consistent(4));
  Features correction_without_reflection = x;
  correction_without_reflection.correction = CorrectionKind::box;
  EXPECT_FALSE(correction_without_reflection.consistent(4));
  Features blurred = x;
  blurred.reflection = ReflectionMode::blurred;
  blurred.correction = CorrectionKind::box;
  EXPECT_TRUE(blurred.consistent(4));
  Features steps_without_depth = blurred;
  steps_without_depth.depth_steps = 3;
  EXPECT_FALSE(steps_without_depth.consistent(4)) << "steps belong to depth";
  Features too_many_steps = blurred;
  too_many_steps.correction = CorrectionKind::depth;
  too_many_steps.depth_steps = 17;
  EXPECT_FALSE(too_many_steps.consistent(4));
  for (auto kind : {CorrectionKind::none, CorrectionKind::offset}) {
    Features blur_without_hit = blurred;
    blur_without_hit.correction = kind;
    blur_without_hit.distance_blur = true;
    EXPECT_FALSE(blur_without_hit.consistent(4)) << correction_name(kind) << " has no hit point";
  }
  Features mirror_blur = blurred;
  mirror_blur.reflection = ReflectionMode::mirror;
  mirror_blur.distance_blur = true;
  EXPECT_FALSE(mirror_blur.consistent(4)) << "a mirror has no blur";
  Features depth_blur = blurred;
  depth_blur.correction = CorrectionKind::depth;
  depth_blur.depth_steps = 0;
  depth_blur.distance_blur = true;
  EXPECT_TRUE(depth_blur.consistent(4));
  Features nothing;
  EXPECT_FALSE(nothing.consistent(4)) << "a variant that draws nothing";
}

// The planner enumerates each material's valid variants directly (its
// folded features over light count and precision); walking the whole axis
// product and keeping the points consistent with the folded features must
// find exactly the same funnel and keys.
TEST(Planner, DirectEnumerationEqualsTheWalkOfTheWholeSpace) {
  DiagnosticSink sink;
  LoadOptions o;
  auto lib = analyze(load_sources(glint::test::sample_files(), o, sink), sink);
  ASSERT_FALSE(sink.has_errors());
  for (int max_lights : {1, 2, 4}) {
    const Plan plan = plan_variants(lib.buildable(), {}, PlanOptions{max_lights});
    for (const MaterialPlan& mp : plan.materials) {
      const Features folded = fold_material(*lib.find(mp.material));
      std::set<uint64_t> walked;
      uint64_t valid = 0;
      const uint64_t space = for_each_feature_point(max_lights, [&](const Features& f) {
        Features statics = f;
        statics.lights = folded.lights;
        statics.precision = folded.precision;
        if (!f.consistent(max_lights) || !(statics == folded)) return;
        ++valid;
        walked.insert(f.key());
      });
      EXPECT_EQ(mp.space, space) << mp.material;
      EXPECT_EQ(mp.valid, valid) << mp.material << " at " << max_lights << " lights";
      EXPECT_EQ(std::set<uint64_t>(mp.variants.begin(), mp.variants.end()), walked) << mp.material;
    }
  }
  EXPECT_EQ(feature_space_size(4), kAxisProduct(4));
}
