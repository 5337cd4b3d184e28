// Chain layouts (baker/lobe.hpp Layout, cubemap/cube.hpp GlossLod): the
// texel rule, the shader's inverse of the table, the KTX2 key that records
// it, and the floor it buys against the linear layout on a small map.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glint/baker/end_to_end.hpp"
#include "glint/cubemap/ktx2.hpp"

using namespace glint;
using namespace glint::bake;

namespace {
double gloss_of(double n) { return (std::log2(n) - 1.0) / 10.0; }  // n = 2^(10g + 1)
}  // namespace

TEST(Layout, TexelLayoutStartsAsSharpAsTexelsAllowAndEndsAtGlossZeroOnTwoSquared) {
  for (int size : {4, 16, 32, 64, 128, 256, 512, 1024})
    for (double texels : {1.0, 1.5, 2.0}) {
      const Layout l = texel_layout(size, GlossMapping{}, LobeKind::phong, texels);
      ASSERT_GE(l.levels(), 2) << size;
      EXPECT_TRUE(std::isinf(l.exponents[0]));
      // Level 1: its lobe (width n^-1/2) spans at least `texels` face-centre texels (2/S_1).
      const double s1 = cube::level_size(size, 1);
      EXPECT_GE(std::sqrt(1.0 / l.exponents[1]) / (2.0 / s1), texels - 1e-9) << size;
      EXPECT_LE(gloss_of(l.exponents[1]), 0.9 + 1e-12) << "level 1 below the mirror";
      if (l.levels() > 2) {
        // The last level is the 2² face and holds gloss 0 exactly.
        EXPECT_EQ(cube::level_size(size, l.levels() - 1), 2) << size;
        EXPECT_DOUBLE_EQ(l.exponents.back(), 2.0) << size;
        // Equal steps in log2 n between them, each under 4× (a 4× step is what
        // the texel-per-lobe rule alone would give, and it blends worst).
        const double step = std::log2(l.exponents[1] / l.exponents[2]);
        EXPECT_GT(step, 0.0);
        EXPECT_LT(step, 2.0) << size << " texels " << texels;
        for (int i = 2; i < l.levels(); ++i)
          EXPECT_NEAR(std::log2(l.exponents[size_t(i - 1)] / l.exponents[size_t(i)]), step, 1e-9) << size << " " << i;
      }
    }
  // 128² at one texel: level 1 as sharp as 64² allows (n = 32² = 1024), then
  // 1.8 octaves per level down to 2² at gloss 0.
  const Layout l = texel_layout(128, GlossMapping{});
  EXPECT_EQ(l.levels(), 7);
  EXPECT_DOUBLE_EQ(l.exponents[1], 1024.0);
  EXPECT_NEAR(std::log2(l.exponents[2]), 8.2, 1e-12);
  EXPECT_DOUBLE_EQ(l.exponents[6], 2.0);
  // 256²: level 1 at the gloss cap (n = 1024), 1.5 octaves per level, 8 levels.
  const Layout l256 = texel_layout(256, GlossMapping{});
  EXPECT_EQ(l256.levels(), 8);
  EXPECT_NEAR(std::log2(l256.exponents[2]), 8.5, 1e-12);
  EXPECT_NEAR(l256.lod.slope, 10.0 / 1.5, 1e-12);
  // A 2² chain is the mirror and one level; a 1² chain is the mirror alone.
  EXPECT_EQ(texel_layout(2, GlossMapping{}).levels(), 2);
  EXPECT_EQ(texel_layout(1, GlossMapping{}).levels(), 1);
  // --levels caps the chain; the shader then clamps there.
  EXPECT_EQ(texel_layout(128, GlossMapping{}, LobeKind::phong, 1.0, 4).levels(), 4);
  EXPECT_DOUBLE_EQ(texel_layout(128, GlossMapping{}, LobeKind::phong, 1.0, 4).exponents[2], l.exponents[2]);
  // A larger minimum face: fewer levels, the last still at gloss 0.
  const Layout m4 = texel_layout(128, GlossMapping{}, LobeKind::phong, 1.0, 0, 4);
  EXPECT_EQ(m4.levels(), 6);
  EXPECT_DOUBLE_EQ(m4.exponents.back(), 2.0);
  // blinn's lobe is as wide as phong's n/4: level 1 holds four times the exponent.
  EXPECT_DOUBLE_EQ(texel_layout(32, GlossMapping{}, LobeKind::blinn).exponents[1], 4.0 * texel_layout(32, GlossMapping{}).exponents[1]);
}

TEST(Layout, ShaderLevelInvertsTheTable) {
  for (const Layout& l : {texel_layout(128, GlossMapping{}), texel_layout(256, GlossMapping{}), linear_layout(8, GlossMapping{}),
                          linear_layout(2, GlossMapping{})}) {
    EXPECT_NEAR(l.level(1.0), 0.0, 1e-12) << "gloss 1 is the mirror";
    for (int i = 1; i < l.levels(); ++i) EXPECT_NEAR(l.level(gloss_of(l.exponents[size_t(i)])), double(i), 1e-9);
    // between levels: linear in log2 n, so monotone and continuous at g1
    for (double g = 0.0; g < 1.0; g += 0.01) EXPECT_GE(l.level(g), l.level(g + 0.01) - 1e-12);
    EXPECT_NEAR(l.level(l.lod.gloss1 + 1e-9), 1.0, 1e-6);
    EXPECT_LE(l.level(-5.0), double(l.levels() - 1)) << "clamped to the chain";
  }
  const Layout lin = linear_layout(8, GlossMapping{});
  for (double g : {0.0, 0.1, 0.5, 0.93}) EXPECT_NEAR(lin.level(g), (1.0 - g) * 7.0, 1e-12) << "the original rule";
  EXPECT_DOUBLE_EQ(GlossLod::linear(1).level(0.2), 0.0);
}

TEST(Layout, ExponentsRoundTripThroughTheFileAndGiveTheSameTable) {
  for (const Layout& l : {texel_layout(128, GlossMapping{}), linear_layout(8, GlossMapping{}), texel_layout(32, GlossMapping{}, LobeKind::blinn)}) {
    std::vector<double> back;
    ASSERT_TRUE(parse_exponents(format_exponents(l.exponents), back));
    ASSERT_EQ(back.size(), l.exponents.size());
    for (size_t i = 0; i < back.size(); ++i) EXPECT_EQ(back[i], l.exponents[i]) << "exact to the bit";
    GlossLod lod;
    std::string error;
    ASSERT_TRUE(lod_from_exponents(back, GlossMapping{}, lod, error)) << error;
    EXPECT_NEAR(lod.mirror_slope, l.lod.mirror_slope, 1e-9);
    EXPECT_NEAR(lod.gloss1, l.lod.gloss1, 1e-12);
    EXPECT_NEAR(lod.slope, l.lod.slope, 1e-9);
    EXPECT_EQ(lod.last, l.lod.last);

    // KTX2: the key sets the decoded chain's table.
    const cube::Chain chain = cube::make_chain(128, l.levels());
    cube::Ktx2Options o;
    o.key_values = {{"glint.level_exponents", format_exponents(l.exponents)}, {"glint.gloss_scale", "10"},
                    {"glint.gloss_bias", "1"}};
    cube::Chain decoded;
    std::map<std::string, std::string> kv;
    ASSERT_TRUE(cube::decode_ktx2(cube::encode_ktx2(chain, o), decoded, kv, error)) << error;
    ASSERT_TRUE(decoded.lod.has_value());
    for (double g : {0.0, 0.3, 0.87, 0.95}) EXPECT_NEAR(decoded.gloss_lod().level(g), l.level(g), 1e-9);
  }
  // A file without the key: the linear layout of its level count.
  cube::Chain decoded;
  std::map<std::string, std::string> kv;
  std::string error;
  ASSERT_TRUE(cube::decode_ktx2(cube::encode_ktx2(cube::make_chain(16, 5), {}), decoded, kv, error)) << error;
  EXPECT_FALSE(decoded.lod.has_value());
  EXPECT_DOUBLE_EQ(decoded.gloss_lod().level(0.5), 2.0);
  // Tables a shader cannot invert, and keys that do not match the file, are refused.
  GlossLod lod;
  EXPECT_FALSE(lod_from_exponents({INFINITY, 100, 50, 10}, GlossMapping{}, lod, error));
  EXPECT_FALSE(lod_from_exponents({100, 50}, GlossMapping{}, lod, error));
  EXPECT_FALSE(lod_from_exponents({INFINITY, 4096}, GlossMapping{}, lod, error)) << "level 1 past gloss 1";
  cube::Ktx2Options bad;
  bad.key_values = {{"glint.level_exponents", "inf 1024 256"}};
  EXPECT_FALSE(cube::decode_ktx2(cube::encode_ktx2(cube::make_chain(16, 5), bad), decoded, kv, error));
  EXPECT_NE(error.find("lists 3 levels"), std::string::npos) << error;
  bad.key_values = {{"glint.level_exponents", "inf x 3 4 5"}};
  EXPECT_FALSE(cube::decode_ktx2(cube::encode_ktx2(cube::make_chain(16, 5), bad), decoded, kv, error));
}

TEST(Layout, TexelLayoutLowersTheFloorWhereTheLinearOneIsWorst) {
  // A small map with a bright, compact light on a dim sky: the case where
  // sub-texel lobes on the 2² and 1² levels fail. The floor is the exact
  // chain of each layout, sampled as the shader samples it.
  LatLong map;
  map.width = 64;
  map.height = 32;
  map.pixels.resize(size_t(64 * 32));
  const glm::dvec3 light = glm::normalize(glm::dvec3(0.3, 0.5, -1.0));
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) {
      const glm::dvec3 d = cube::latlong_direction((x + 0.5) / 64, (y + 0.5) / 32);
      const double spot = std::pow(std::max(0.0, glm::dot(d, light)), 400.0);
      map.pixels[size_t(y * 64 + x)] = glm::vec3(float(0.2 + 0.1 * d.y)) + glm::vec3(float(300.0 * spot));
    }
  const LookupSets sets = make_lookups(map, 600, 7);
  FilterOptions o;
  o.threads = 2;
  double lowest[2] = {};
  for (int k = 0; k < 2; ++k) {
    const Layout l = k == 0 ? linear_layout(cube::max_levels(32), GlossMapping{}) : texel_layout(32, GlossMapping{});
    o.layout = l;
    const cube::Chain floor = exact_center_chain(map, 32, l.levels(), o);
    const BandErrors e = judge_chain(floor, sets.near_peak, exact_lookups(map, sets.near_peak, o), l);
    lowest[k] = e[0].rel_rmse;
  }
  fmt::print("floor at gloss [0, .25) near the light, 32²: linear {:.3f}, texel {:.3f}\n", lowest[0], lowest[1]);
  EXPECT_LT(lowest[1], 0.5 * lowest[0]);
}
