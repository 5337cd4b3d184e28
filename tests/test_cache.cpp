// The on-disk cache: round trip, corruption detection, warm builds doing no
// tool work.
#include <gtest/gtest.h>

#include <fstream>

#include "glint/compiler/cache.hpp"
#include "glint/compiler/variant_compiler.hpp"
#include "support/test_support.hpp"

using namespace glint;
using glint::test::TempDir;

TEST(Blobs, RoundTrip) {
  Blobs b{{"a", "hello"}, {"b", std::string("\0\1\2", 3)}, {"empty", ""}};
  auto back = decode_blobs(encode_blobs("k1", b), "k1");
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(*back, b);
}

TEST(Blobs, AnyFlippedByteIsDetected) {
  std::string enc = encode_blobs("k1", {{"spv.frag", "some module bytes"}});
  for (size_t i = 0; i < enc.size(); ++i) {
    std::string bad = enc;
    bad[i] = static_cast<char>(bad[i] ^ 0x20);
    EXPECT_FALSE(decode_blobs(bad, "k1").has_value()) << "byte " << i;
  }
  EXPECT_FALSE(decode_blobs(enc.substr(0, enc.size() - 1), "k1").has_value()) << "truncated";
  EXPECT_FALSE(decode_blobs("", "k1").has_value());
}

TEST(Cache, StoreLoadAndCorruption) {
  TempDir dir;
  Cache cache(dir.path());
  std::string err;
  ASSERT_TRUE(cache.store("0123456789abcdef0123456789abcdef", {{"x", "y"}}, err)) << err;
  Blobs out;
  EXPECT_EQ(cache.load("0123456789abcdef0123456789abcdef", out), Cache::Lookup::hit);
  EXPECT_EQ(out.at("x"), "y");
  EXPECT_EQ(cache.load("ffffffffffffffffffffffffffffffff", out), Cache::Lookup::miss);
  std::ofstream(cache.entry_path("0123456789abcdef0123456789abcdef"), std::ios::binary | std::ios::trunc) << "garbage";
  EXPECT_EQ(cache.load("0123456789abcdef0123456789abcdef", out), Cache::Lookup::corrupt);
}

// An entry records its own key: a file holding another key's entry (swapped,
// or copied over by a sync tool) is corrupt, not a hit with the wrong shaders.
TEST(Cache, EntryHoldingAnotherKeysContentIsCorrupt) {
  TempDir dir;
  Cache cache(dir.path());
  const std::string a = "0123456789abcdef0123456789abcdef", b = "fedcba9876543210fedcba9876543210";
  std::string err;
  ASSERT_TRUE(cache.store(a, {{"spv.frag", "variant A"}}, err)) << err;
  ASSERT_TRUE(cache.store(b, {{"spv.frag", "variant B"}}, err)) << err;
  std::filesystem::copy_file(cache.entry_path(b), cache.entry_path(a), std::filesystem::copy_options::overwrite_existing);
  Blobs out;
  EXPECT_EQ(cache.load(a, out), Cache::Lookup::corrupt);
  EXPECT_EQ(cache.load(b, out), Cache::Lookup::hit);
  EXPECT_EQ(out.at("spv.frag"), "variant B");
  EXPECT_FALSE(decode_blobs(encode_blobs(b, {{"x", "y"}}), a).has_value());
}

// Entries of the previous format (no key recorded) are misses: rebuilt and
// rewritten, never trusted.
TEST(Cache, PreviousFormatEntryIsAMiss) {
  TempDir dir;
  Cache cache(dir.path());
  const std::string key = "0123456789abcdef0123456789abcdef";
  std::string err;
  ASSERT_TRUE(cache.store(key, {{"x", "y"}}, err)) << err;
  std::string old = "GLINTC01";
  for (int i = 0; i < 8; ++i) old.push_back(char(i == 0));  // one blob follows
  std::ofstream(cache.entry_path(key), std::ios::binary | std::ios::trunc) << old << "whatever";
  Blobs out;
  EXPECT_EQ(cache.load(key, out), Cache::Lookup::miss);
}

namespace {
Plan small_plan(Library& lib, DiagnosticSink& sink) {
  lib = glint::test::analyze_text("material m { diffuse {} specular {} }", sink);
  SceneFilter f;
  f.light_counts = std::set<int>{1, 2};
  return plan_variants(lib.buildable(), f);
}
}  // namespace

TEST(Cache, WarmBuildRunsNoTools) {
  TempDir dir;
  DiagnosticSink sink;
  Library lib;
  Plan plan = small_plan(lib, sink);
  BuildOptions opts;
  opts.cache = dir.path();
  BuildStats cold;
  auto a = build_variants(plan, opts, cold, sink);
  ASSERT_FALSE(sink.has_errors());
  EXPECT_EQ(cold.cache_misses, plan.variants.size());
  EXPECT_EQ(cold.glslang_runs, 2 * plan.variants.size());
  BuildStats warm;
  auto b = build_variants(plan, opts, warm, sink);
  EXPECT_EQ(warm.cache_hits, plan.variants.size());
  EXPECT_EQ(warm.glslang_runs, 0u);
  EXPECT_EQ(warm.spirv_opt_runs, 0u);
  EXPECT_EQ(warm.spirv_cross_runs, 0u);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].blobs, b[i].blobs);
}

TEST(Cache, CorruptEntryIsRebuilt) {
  TempDir dir;
  DiagnosticSink sink;
  Library lib;
  Plan plan = small_plan(lib, sink);
  BuildOptions opts;
  opts.cache = dir.path();
  BuildStats s1;
  auto good = build_variants(plan, opts, s1, sink);
  Cache cache(dir.path());
  auto victim = cache.entry_path(variant_cache_key(plan.variants[0], opts.compile));
  {
    std::fstream f(victim, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(40);
    f.put('!');
  }
  BuildStats s2;
  auto again = build_variants(plan, opts, s2, sink);
  EXPECT_EQ(s2.cache_corrupt, 1u);
  EXPECT_EQ(s2.glslang_runs, 2u) << "only the corrupted variant is recompiled";
  EXPECT_EQ(again[0].blobs, good[0].blobs);
  Blobs reread;
  EXPECT_EQ(cache.load(variant_cache_key(plan.variants[0], opts.compile), reread), Cache::Lookup::hit) << "and re-stored";
}

TEST(Cache, KeyDependsOnOptions) {
  DiagnosticSink sink;
  Library lib;
  Plan plan = small_plan(lib, sink);
  CompileOptions a, b, c;
  b.opt = OptLevel::none;
  c.targets = {Target::spirv};
  EXPECT_NE(variant_cache_key(plan.variants[0], a), variant_cache_key(plan.variants[0], b));
  EXPECT_NE(variant_cache_key(plan.variants[0], a), variant_cache_key(plan.variants[0], c));
  EXPECT_NE(variant_cache_key(plan.variants[0], a), variant_cache_key(plan.variants[1], a));
  EXPECT_EQ(variant_cache_key(plan.variants[0], a), variant_cache_key(plan.variants[0], a));
}
