// Filtering from the source (FilterOptions::detail): when the source map is
// finer than level 0, the blurred levels read a finer cube of it, so narrow
// lobes see the source's own detail instead of level 0's footprint averages.
// Judged against the convolution of the source itself.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glint/baker/cube_io.hpp"
#include "glint/baker/end_to_end.hpp"
#include "glint/baker/metrics.hpp"
#include "glint/image/image_file.hpp"
#include "support/test_support.hpp"

using namespace glint;
using namespace glint::bake;

namespace {

// 512×256 with detail far finer than a 16² face: a dim sky, a grid of
// small bright spots and thin stripes.
LatLong detailed_map() {
  LatLong m;
  m.width = 512;
  m.height = 256;
  m.pixels.resize(size_t(m.width) * size_t(m.height));
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      glm::vec3 v(0.2f, 0.3f, 0.4f);
      if (x % 8 == 0) v += glm::vec3(1.5f, 1.0f, 0.5f);             // thin stripes
      if (x % 37 == 5 && y % 29 == 7) v += glm::vec3(400.0f);        // small lights
      m.pixels[size_t(y) * size_t(m.width) + size_t(x)] = v;
    }
  return m;
}

}  // namespace

TEST(Detail, TheDetailFaceFollowsTheSourceAndTheSharpestLobe) {
  EXPECT_EQ(detail_size(16, 2 * M_PI / 512), 256);  // 2/256 ≤ 0.0123 < 2/128
  EXPECT_EQ(detail_size(256, 2 * M_PI / 512), 256) << "a coarser source: no detail";
  EXPECT_EQ(detail_size(16, 1e-6), 1024) << "capped";
  EXPECT_EQ(detail_size(16, 1e-6, 64), 64);
  EXPECT_EQ(detail_size(16, 0.0), 16) << "no useful texel: no detail";
  // Half the sharpest blurred lobe's width: linear 16², level 1 n = 2^8.5.
  const Layout linear = linear_layout(5, GlossMapping{});
  EXPECT_NEAR(finest_useful_texel(linear, LobeKind::phong), 0.5 / std::sqrt(std::pow(2.0, 8.5)), 1e-12);
  // Blinn's exponent n is as wide as phong's n/4.
  EXPECT_NEAR(finest_useful_texel(linear, LobeKind::blinn), 0.5 / std::sqrt(std::pow(2.0, 8.5) / 4), 1e-12);
}

TEST(Detail, ADetailCubeOfTheWrongSizeIsRefused) {
  cube::Level level0;
  level0.size = 4;
  for (auto& f : level0.faces) f.assign(16, glm::vec4(1.0f));
  FilterOptions o;
  auto detail = std::make_shared<cube::Level>();
  detail->size = 12;  // 3× is not a power of two
  for (auto& f : detail->faces) f.assign(144, glm::vec4(1.0f));
  o.detail = detail;
  const FilterResult r = filter_chain(level0, 3, o);
  EXPECT_NE(r.error.find("not level 0's 4² times a power of two"), std::string::npos) << r.error;
}

TEST(Detail, SharpLevelsOfASmallChainSeeTheSourcesDetail) {
  // A 16² linear chain (5 levels) of a 512×256 map: without the detail its
  // sharp levels blur level 0's 16² footprint averages. Texel by texel
  // against the convolution of the source itself at the texel centres,
  // fast's and cone's sharp levels come much closer with it. Level 0 (the
  // mirror) is the same either way. (End to end this layout's floor at 16²
  // hides the gain: its lookups cannot represent such lobes at all.)
  // importance reads level 0 either way: its 256 samples per texel turn
  // finer detail into noise (0.19 → 0.21 at level 1 when it read the detail).
  const LatLong map = detailed_map();
  const int size = 16, levels = 5;
  const Layout layout = linear_layout(levels, GlossMapping{});
  const cube::Level level0 = latlong_to_cube(map, size);
  const int face = detail_size(size, std::max(M_PI / map.height, finest_useful_texel(layout, LobeKind::phong)));
  ASSERT_EQ(face, 128);
  const auto detail = std::make_shared<const cube::Level>(latlong_to_cube(map, face));
  FilterOptions o;
  o.threads = 2;
  o.layout = layout;
  const cube::Chain centres = exact_center_chain(map, size, levels, o);
  for (Method m : {Method::fast, Method::cone}) {
    o.method = m;
    o.detail.reset();
    const FilterResult plain = filter_chain(level0, levels, o);
    o.detail = detail;
    const FilterResult fine = filter_chain(level0, levels, o);
    ASSERT_TRUE(plain.error.empty() && fine.error.empty()) << plain.error << fine.error;
    EXPECT_EQ(plain.chain.levels[0].faces, fine.chain.levels[0].faces);
    for (int l = 1; l <= 2; ++l) {
      const cube::Level& truth = centres.levels[size_t(l)];
      ASSERT_EQ(truth.size, cube::level_size(size, l));
      const double before = compare_level(plain.chain.levels[size_t(l)], truth).rel_rmse;
      const double after = compare_level(fine.chain.levels[size_t(l)], truth).rel_rmse;
      fmt::print("{} level {} (n = {:.0f}): rel RMSE against the source's convolution {:.3f} from level 0, {:.3f} "
                 "from the {}² detail\n",
                 method_name(m), l, layout.exponents[size_t(l)], before, after, face);
      EXPECT_LT(after, 0.5 * before) << method_name(m) << " level " << l;
    }
  }
}

TEST(Detail, LoadEnvironmentGivesADetailCubeOnlyWhenTheSourceIsFiner) {
  using namespace glint::test;
  TempDir dir;
  const LatLong map = detailed_map();
  std::vector<float> px;
  for (const glm::vec3& p : map.pixels) px.insert(px.end(), {p.x, p.y, p.z});
  const auto path = dir.path() / "map.exr";
  std::string error;
  ASSERT_TRUE(image::write_exr(path, map.width, map.height, 3, px, error)) << error;
  cube::Level level0;
  size_t negatives = 0;
  std::shared_ptr<const cube::Level> detail;
  ASSERT_TRUE(load_environment(path.string(), NegativeRule::clamp, 16, level0, negatives, error, 2, &detail, 0.0))
      << error;
  ASSERT_NE(detail, nullptr);
  EXPECT_EQ(detail->size, 256);  // 2/256 ≤ π/256 < 2/128
  ASSERT_TRUE(load_environment(path.string(), NegativeRule::clamp, 16, level0, negatives, error, 2, &detail, 0.1))
      << error;
  ASSERT_NE(detail, nullptr);
  EXPECT_EQ(detail->size, 32) << "no finer than the sharpest lobe can use";
  ASSERT_TRUE(load_environment(path.string(), NegativeRule::clamp, 256, level0, negatives, error, 2, &detail, 0.0))
      << error;
  EXPECT_EQ(detail, nullptr) << "the source is coarser than a 256² level 0";
}
