// KTX 2.0 cube chains: glint's writer and reader, and an independent reader
// (ktx-parse, run by node) on glint's files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>
#include <glm/gtc/packing.hpp>
#include <nlohmann/json.hpp>

#include "glint/cubemap/half_float.hpp"
#include "glint/cubemap/ktx2.hpp"
#include "support/test_support.hpp"

using namespace glint;
using namespace glint::cube;
using glint::test::TempDir;

namespace {
Chain sample_chain(int size, int levels) {
  Chain c = make_test_pattern(size, levels);
  c.levels[0].at(2, 0, 0) = glm::vec4(1e5f, -3.0f, 0.0f, 1.0f);  // HDR past fp16 and a negative
  return c;
}
}  // namespace

TEST(Ktx2, Rgba32fRoundTripIsExact) {
  Chain c = sample_chain(16, 5);
  Chain back;
  std::map<std::string, std::string> kv;
  std::string error;
  ASSERT_TRUE(decode_ktx2(encode_ktx2(c, {Ktx2Format::rgba32f, {{"glint.gloss_scale", "10"}}}), back, kv, error)) << error;
  ASSERT_EQ(back.level_count(), 5);
  for (int l = 0; l < 5; ++l)
    for (int f = 0; f < 6; ++f) EXPECT_EQ(back.levels[size_t(l)].faces[size_t(f)], c.levels[size_t(l)].faces[size_t(f)]);
  EXPECT_EQ(kv.at("glint.gloss_scale"), "10");
}

TEST(HalfFloat, NearestHalfTiesToEvenOnEveryStrideOfFloatsAndBothPathsAgree) {
  // Every 4099th bit pattern (finite ones), plus the edges: the half chosen
  // must be the nearest of its neighbours (glm decodes halves exactly), ties
  // going to the even significand, and the F16C path must give the same bits
  // as the scalar one.
  std::vector<float> in;
  for (uint64_t bits = 0; bits < (uint64_t(1) << 32); bits += 4099) {
    float f;
    const uint32_t b = uint32_t(bits);
    std::memcpy(&f, &b, 4);
    if (std::isfinite(f)) in.push_back(f);
  }
  for (float f : {0.0f, -0.0f, 65504.0f, -65504.0f, 65519.0f, 65520.0f, 1e30f, -1e30f, 6.1035156e-05f, 5.9604645e-08f,
                  2.9802322e-08f, 8.940697e-08f, 1.0f + 1.0f / 2048.0f, 1.0f + 3.0f / 2048.0f, 0.33333334f})
    in.push_back(f);
  std::vector<uint16_t> fast(in.size());
  pack_halves(in.data(), in.size(), fast.data());
  size_t ties = 0;
  for (size_t i = 0; i < in.size(); ++i) {
    const uint16_t h = half_from_float(in[i]);
    ASSERT_EQ(fast[i], h) << in[i];
    const double x = std::clamp(double(in[i]), -65504.0, 65504.0), got = glm::unpackHalf1x16(h);
    ASSERT_TRUE(std::isfinite(got)) << in[i];
    for (int step : {-1, 1}) {
      const uint16_t n = uint16_t(h + step);
      const double other = glm::unpackHalf1x16(n);
      if ((n & 0x7c00) == 0x7c00 || ((h & 0x7fff) == 0 && step < 0)) continue;  // past the finite halves, or -0
      const double d_got = std::abs(got - x), d_other = std::abs(other - x);
      ASSERT_LE(d_got, d_other) << in[i] << " -> " << got << " but " << other << " is nearer";
      if (d_got == d_other) {
        ++ties;
        ASSERT_EQ(h & 1, 0) << in[i] << ": a tie goes to the even significand";
      }
    }
  }
  EXPECT_GT(ties, 0u) << "the sweep holds ties";
  EXPECT_EQ(half_from_float(1e30f), 0x7bff) << "clamped to 65504, not infinite";
  EXPECT_EQ(half_from_float(-0.0f), 0x8000);
  EXPECT_EQ(half_from_float(5.9604645e-08f), 0x0001) << "the smallest subnormal";
  EXPECT_EQ(half_from_float(2.9802322e-08f), 0x0000) << "half of it ties to even: zero";
}

TEST(Ktx2, Rgba16fRoundTripWithinHalfPrecisionAndClamps) {
  Chain c = sample_chain(8, 4);
  Chain back;
  std::map<std::string, std::string> kv;
  std::string error;
  ASSERT_TRUE(decode_ktx2(encode_ktx2(c, {Ktx2Format::rgba16f, {}}), back, kv, error)) << error;
  EXPECT_EQ(back.levels[0].at(2, 0, 0).x, 65504.0f) << "past fp16 range: clamped, never inf";
  EXPECT_EQ(back.levels[0].at(2, 0, 0).y, -3.0f);
  for (int f = 0; f < 6; ++f)
    for (size_t t = 1; t < back.levels[1].faces[size_t(f)].size(); ++t)
      for (int ch = 0; ch < 3; ++ch) {
        float a = c.levels[1].faces[size_t(f)][t][ch], b = back.levels[1].faces[size_t(f)][t][ch];
        EXPECT_NEAR(b, a, std::abs(a) * 1e-3 + 1e-7);
      }
}

TEST(Ktx2, RangeCheckCountsWhatFp16WouldClipAndPicksTheSmallestFormat) {
  Chain c = make_test_pattern(8, 4);
  RangeCheck r = check_range(c);
  EXPECT_EQ(r.clipped, 0u);
  EXPECT_LE(r.max_abs, kHalfMax);
  EXPECT_EQ(smallest_format(r), Ktx2Format::rgba16f) << "values within fp16: the smaller format";
  c.levels[0].at(2, 0, 0) = glm::vec4(1e6f, -7e4f, kHalfMax, 1.0f);  // two past the range, one exactly on it
  c.levels[3].at(5, 0, 0).z = 65505.0f;
  r = check_range(c);
  EXPECT_EQ(r.clipped, 3u);
  EXPECT_EQ(r.max_abs, 1e6f);
  EXPECT_EQ(smallest_format(r), Ktx2Format::rgba32f);
  EXPECT_STREQ(format_name(smallest_format(r)), "rgba32f");
}

TEST(Ktx2, OneTexelFaces) {
  Chain c = make_test_pattern(1, 1);
  Chain back;
  std::map<std::string, std::string> kv;
  std::string error;
  ASSERT_TRUE(decode_ktx2(encode_ktx2(c, {}), back, kv, error)) << error;
  EXPECT_EQ(back.size(), 1);
}

TEST(Ktx2, MalformedFilesAreRejectedWithAMessage) {
  const std::string good = encode_ktx2(sample_chain(8, 4), {});
  struct Case {
    std::string bytes, message;
  };
  std::string nan_file = good;
  {  // poison the first texel of level 0 (its offset is in the level index)
    uint64_t off = 0;
    for (int i = 0; i < 8; ++i) off |= uint64_t(static_cast<unsigned char>(good[80 + size_t(i)])) << (8 * i);
    const float nan = std::nanf("");
    std::memcpy(&nan_file[size_t(off)], &nan, 4);
  }
  std::string two_d = good;
  two_d[36] = 1;  // faceCount 1
  std::string levels = good;
  levels[40] = 9;  // more levels than log2(8)+1
  std::string one_layer = good;
  one_layer[32] = 1;  // layerCount 1: an array of one cube
  std::string no_type_size = good;
  no_type_size[16] = 0;  // typeSize 0
  std::string no_levels = good;
  no_levels[40] = 0;  // levelCount 0: generate mips
  const Case cases[] = {
      {"", "bad identifier"},
      {good.substr(0, 12), "truncated header: 12 bytes"},
      {good.substr(0, 40), "truncated header: 40 bytes"},
      {good.substr(0, 79), "truncated header: 79 bytes"},
      {"\xABKTX 2", "truncated header"},
      {one_layer, "no array layers (layerCount 1, must be 0)"},
      {no_type_size, "typeSize 0 does not match vkFormat 109 (expected 4)"},
      {no_levels, "levelCount 0"},
      {"KTX 11 nope", "bad identifier"},
      {good.substr(0, good.size() - 7), "truncated or has the wrong size"},
      {two_d, "not a cube map"},
      {levels, "exceeds log2(size)+1"},
      {nan_file, "non-finite texel at level 0, face 0, texel (0, 0)"},
  };
  for (const auto& c : cases) {
    Chain out;
    std::map<std::string, std::string> kv;
    std::string error;
    EXPECT_FALSE(decode_ktx2(c.bytes, out, kv, error)) << c.message;
    EXPECT_NE(error.find(c.message), std::string::npos) << error << " (expected: " << c.message << ")";
  }
}

TEST(Ktx2, IndependentReaderAcceptsGlintFiles) {
  const auto script = glint::test::source_dir() / "tests" / "ktx_read.mjs";
  ASSERT_TRUE(std::filesystem::exists(glint::test::source_dir() / ".cache/node/node_modules/ktx-parse"))
      << "run tools/bootstrap.sh: it installs ktx-parse";
  TempDir dir;
  for (Ktx2Format fmt : {Ktx2Format::rgba16f, Ktx2Format::rgba32f}) {
    auto path = dir.path() / "env.ktx2";
    std::string error;
    ASSERT_TRUE(write_ktx2(path, sample_chain(16, 5), {fmt, {{"glint.gloss_bias", "1"}, {"KTXwriter", "glint"}}}, error))
        << error;
    auto r = glint::test::run("node " + glint::test::shell_quote(script.string()) + " " +
                              glint::test::shell_quote(path.string()));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    auto j = nlohmann::json::parse(r.output);
    EXPECT_EQ(j["vkFormat"], fmt == Ktx2Format::rgba16f ? 97 : 109);
    EXPECT_EQ(j["faceCount"], 6);
    EXPECT_EQ(j["levelCount"], 5);
    EXPECT_EQ(j["pixelWidth"], 16);
    EXPECT_EQ(j["levelBytes"][0], 16 * 16 * 6 * (fmt == Ktx2Format::rgba16f ? 8 : 16));
    EXPECT_EQ(j["colorModel"], 1);
    EXPECT_EQ(j["transferFunction"], 1) << "linear";
    EXPECT_EQ(j["samples"], 4);
    EXPECT_EQ(j["keyValue"]["glint.gloss_bias"], "1");
    EXPECT_EQ(j["keyValue"]["KTXwriter"], "glint");
  }
}
