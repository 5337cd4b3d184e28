// The permutation suite: every variant of the sample library compiles,
// validates and cross-compiles for every target, and the cross-API outputs
// are re-checked by real tools. Prints its counts.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "glint/base/thread_pool.hpp"
#include "glint/compiler/variant_compiler.hpp"
#include "support/test_support.hpp"

using namespace glint;

namespace {

struct Counts {
  size_t spirv = 0, hlsl = 0, gl = 0, msl = 0;
};

// Compiles every variant of the plan for every target and re-checks the
// outputs with the real tools: spirv-val; HLSL back through glslang's HLSL
// front end and spirv-val; GLSL 330 / ES 300 through glslang for their
// profiles (vertex and fragment linked). MSL has no compiler here.
Counts check_all_targets(const Plan& plan, OptLevel opt = OptLevel::performance) {
  DiagnosticSink sink;
  BuildOptions opts;  // no cache: the suite must exercise the tools
  opts.compile.opt = opt;
  BuildStats stats;
  auto artifacts = build_variants(plan, opts, stats, sink);
  EXPECT_FALSE(sink.has_errors()) << glint::test::dump(sink);
  if (sink.has_errors()) return {};
  std::atomic<size_t> spirv_ok{0}, hlsl_ok{0}, gl_ok{0}, msl_present{0};
  std::vector<std::string> failures(plan.variants.size());
  parallel_for(plan.variants.size(), 0, [&](size_t i) {
    const Blobs& b = artifacts[i].blobs;
    std::string& fail = failures[i];
    const std::string name = plan.variants[i].name;
    for (Stage s : {Stage::vertex, Stage::fragment}) {
      const char* st = stage_name(s);
      auto spv = validate_spirv(bytes_to_words(b.at(fmt::format("spv.{}", st))));
      if (spv.ok) ++spirv_ok; else fail += fmt::format("{} {} spv: {}\n", name, st, spv.log);
      for (const char* hlsl : {"hlsl50", "hlsl60"}) {
        auto back = compile_hlsl_to_spirv(b.at(fmt::format("{}.{}", hlsl, st)), s);
        auto val = back.ok ? validate_spirv(back.words) : ToolResult{};
        if (back.ok && val.ok) ++hlsl_ok;
        else fail += fmt::format("{} {} {}: {}{}\n", name, st, hlsl, back.log, val.log);
      }
      if (!b.at(fmt::format("msl21.{}", st)).empty()) ++msl_present;
    }
    for (bool es : {false, true}) {
      const char* id = es ? "essl300" : "glsl330";
      auto r = check_gl_program(b.at(fmt::format("{}.vert", id)), b.at(fmt::format("{}.frag", id)), es);
      if (r.ok) ++gl_ok; else fail += fmt::format("{} {}: {}\n", name, id, r.log);
    }
  });
  for (const auto& f : failures) EXPECT_TRUE(f.empty()) << f;
  const size_t n = plan.variants.size();
  EXPECT_EQ(spirv_ok, 2 * n);
  EXPECT_EQ(hlsl_ok, 4 * n);
  EXPECT_EQ(gl_ok, 2 * n);
  EXPECT_EQ(msl_present, 2 * n);
  return {spirv_ok, hlsl_ok, gl_ok, msl_present};
}

void print_counts(const char* what, const Plan& plan, const Counts& c) {
  fmt::print("{}: {} unique variants; {} SPIR-V modules valid, {} HLSL modules round-tripped (SM 5.0 + 6.0), "
             "{} GLSL 330 / ES 300 programs linked, {} MSL modules emitted (not compiled: no Metal compiler here)\n",
             what, plan.variants.size(), c.spirv, c.hlsl, c.gl, c.msl);
}

}  // namespace

TEST(Permutations, EverySampleVariantOnEveryTarget) {
  DiagnosticSink sink;
  LoadOptions load;
  Library lib = analyze(load_sources(glint::test::sample_files(), load, sink), sink);
  ASSERT_FALSE(sink.has_errors()) << glint::test::dump(sink);
  Plan plan = plan_variants(lib.buildable(), {});
  ASSERT_GT(plan.variants.size(), 40u);
  size_t selected = 0;
  for (const auto& m : plan.materials) selected += m.variants.size();
  fmt::print("sample library: {} materials, {} selected variants\n", plan.materials.size(), selected);
  print_counts("sample library", plan, check_all_targets(plan));
}

// Beyond the samples: every axis value, on every target.
TEST(Permutations, FeatureSweepOnEveryTarget) {
  Plan plan;
  for (const Features& f : glint::test::feature_sweep()) plan.variants.push_back({f.key(), f.name(), f});
  std::sort(plan.variants.begin(), plan.variants.end(), [](auto& a, auto& b) { return a.key < b.key; });
  print_counts("feature sweep", plan, check_all_targets(plan));
}

// A tool rejecting generated code is a glint bug: it must surface as an
// internal error naming the variant, never as a user diagnostic.
TEST(Permutations, ToolFailureIsAnInternalErrorNamingTheVariant) {
  Features broken;  // inconsistent on purpose: lit, but zero lights
  broken.term[size_t(Term::diffuse)] = true;
  broken.lights = 0;
  ASSERT_FALSE(broken.consistent(kDefaultMaxLights));
  Plan plan;
  plan.variants.push_back({broken.key(), broken.name(), broken});
  DiagnosticSink sink;
  BuildStats stats;
  auto out = build_variants(plan, BuildOptions{}, stats, sink);
  EXPECT_FALSE(out[0].ok);
  ASSERT_EQ(sink.error_count(), 1u);
  const Diagnostic& d = sink.all()[0];
  EXPECT_EQ(d.code, DiagCode::internal);
  EXPECT_TRUE(d.location.file.empty()) << "never a position in the user's file";
  EXPECT_NE(d.message.find("internal compiler error in variant " + broken.name()), std::string::npos) << d.message;
  EXPECT_NE(d.message.find(key_hex(broken.key())), std::string::npos);
  EXPECT_NE(d.message.find("glslang rejected the generated frag shader"), std::string::npos) << d.message;
}

namespace {
Plan sample_plan(const SceneFilter& filter) {
  DiagnosticSink sink;
  LoadOptions load;
  static Library lib;
  lib = analyze(load_sources(glint::test::sample_files(), load, sink), sink);
  EXPECT_FALSE(sink.has_errors()) << glint::test::dump(sink);
  return plan_variants(lib.buildable(), filter);
}
}  // namespace

// -O0 and -Os outputs pass the same checks as the default performance passes.
TEST(Permutations, EveryOptLevelOnEveryTarget) {
  SceneFilter filter;
  filter.light_counts = std::set<int>{1, 4};
  Plan plan = sample_plan(filter);
  for (OptLevel o : {OptLevel::none, OptLevel::size}) {
    SCOPED_TRACE(opt_level_name(o));
    print_counts(opt_level_name(o), plan, check_all_targets(plan, o));
  }
}

// The binding interface is a contract: no optimisation level may change a
// block's members, offsets or sizes, the samplers or the vertex inputs.
TEST(Permutations, OptLevelsKeepTheBindingInterface) {
  Plan plan = sample_plan({});
  for (const Variant& v : plan.variants) {
    SCOPED_TRACE(v.name);
    std::string reference;
    for (OptLevel o : {OptLevel::performance, OptLevel::none, OptLevel::size}) {
      CompileOptions opts;
      opts.opt = o;
      opts.targets = {Target::spirv};
      BuildStats stats;
      std::string log;
      auto a = compile_variant(v, opts, stats, log);
      ASSERT_TRUE(a.ok) << log;
      auto r = nlohmann::json::parse(a.blobs.at("reflection.json"));
      std::string iface = r["uniform_blocks"].dump() + r["samplers"].dump() + r["vertex_inputs"].dump();
      if (reference.empty()) reference = iface;
      EXPECT_EQ(iface, reference) << opt_level_name(o);
    }
  }
}
