// The end-to-end judgement of a chain (baker/end_to_end.hpp): the exact
// convolution of the source against brute force and an analytic lobe mean,
// the floor's chain, the per-band errors and the lookup sets.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glint/baker/end_to_end.hpp"
#include "support/test_support.hpp"

using namespace glint;
using namespace glint::bake;

namespace {

// A lat-long map filled by f(direction) at the texel centres.
template <class F>
LatLong make_map(int width, int height, const F& f) {
  LatLong m;
  m.width = width;
  m.height = height;
  m.pixels.resize(size_t(width) * size_t(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      m.pixels[size_t(y) * size_t(width) + size_t(x)] =
          glm::vec3(f(cube::latlong_direction((x + 0.5) / width, (y + 0.5) / height)));
  return m;
}

double rel_diff(const glm::dvec3& a, const glm::dvec3& b) { return glm::length(a - b) / std::max(glm::length(b), 1e-30); }

const glm::dvec3 kDirections[] = {
    {0, 0, -1}, {1, 0, 0}, {0, 1, 0} /* the pole */, {0, -1, 0}, {0, 0.3, 1} /* across the u = 0/1 seam */,
    {0.48, -0.6, 0.64}, {-0.7, 0.7, 0.1}};

}  // namespace

TEST(EndToEnd, ConvolutionWithCutOffMatchesBruteForce) {
  // A bright spot on a dim, varying sky: the cut-off must not lose the spot
  // for any lobe, on the poles or across the seam.
  const LatLong map = make_map(48, 24, [](const glm::dvec3& d) {
    const double spot = std::pow(std::max(0.0, glm::dot(d, glm::normalize(glm::dvec3(0.3, 0.4, -1)))), 200.0);
    return glm::dvec3(0.2 + 0.1 * d.x, 0.3 + 0.2 * d.y, 0.25) + 500.0 * glm::dvec3(spot);
  });
  double worst = 0.0;
  for (double n : {1.0, 2.0, 20.0, 200.0, 2048.0})
    for (LobeKind kind : {LobeKind::phong, LobeKind::blinn})
      for (const glm::dvec3& d : kDirections) {
        const Lobe lobe{kind, n};
        const glm::dvec3 cut = convolve_source(map, d, lobe), brute = convolve_source_brute(map, d, lobe);
        worst = std::max(worst, rel_diff(cut, brute));
        EXPECT_LT(rel_diff(cut, brute), 1e-5) << "n " << n << " dir " << d.x << "," << d.y << "," << d.z;
      }
  fmt::print("cut-off against brute force: worst relative difference {:.2e} (tolerance 1e-5)\n", worst);
}

TEST(EndToEnd, ConvolutionOfALinearMapIsTheAnalyticLobeMean) {
  // For L(ω) = 1 + a·ω the normalised phong lobe about R gives 1 + (a·R)(n+1)/(n+2)
  // (the lobe's mean cosine), independent of glint's code.
  const glm::dvec3 a(0.3, 0.5, -0.2);
  const LatLong map = make_map(512, 256, [&](const glm::dvec3& d) { return glm::dvec3(1.0 + glm::dot(a, d)); });
  double worst = 0.0;
  for (double n : {1.0, 4.0, 32.0, 512.0})
    for (const glm::dvec3& dir : kDirections) {
      const glm::dvec3 r = glm::normalize(dir);
      const double expect = 1.0 + glm::dot(a, r) * (n + 1.0) / (n + 2.0);
      const double got = convolve_source(map, r, Lobe{LobeKind::phong, n}).x;
      worst = std::max(worst, std::abs(got - expect) / expect);
      EXPECT_NEAR(got, expect, 2e-3 * expect) << "n " << n;
    }
  fmt::print("linear map against the analytic lobe mean: worst relative error {:.2e} (tolerance 2e-3)\n", worst);
}

TEST(EndToEnd, AConstantMapHasNoErrorAnywhere) {
  const LatLong map = make_map(32, 16, [](const glm::dvec3&) { return glm::dvec3(0.7, 0.2, 1.5); });
  FilterOptions o;
  o.threads = 2;
  const cube::Chain floor = exact_center_chain(map, 8, 4, o);
  for (const auto& level : floor.levels)
    for (const auto& face : level.faces)
      for (const auto& t : face) EXPECT_NEAR(t.x, 0.7f, 1e-5f);
  const LookupSets sets = make_lookups(map, 200, 7);
  const EndToEnd e = judge_end_to_end(floor, map, sets, o);
  for (size_t b = 0; b < kGlossBands; ++b) {
    EXPECT_GT(e.uniform[b].lookups, 0u) << "band " << b;
    EXPECT_LT(e.uniform[b].rel_rmse, 1e-5);
    EXPECT_LT(e.floor_near_peak[b].p99, 1e-5);
  }
}

TEST(EndToEnd, BandErrorsMeasureAKnownScaleError) {
  // A chain 10 % too bright everywhere, judged against its own lookups.
  const cube::Chain truth_chain = cube::make_test_pattern(16, 5);
  cube::Chain bright = truth_chain;
  for (auto& level : bright.levels)
    for (auto& face : level.faces)
      for (auto& t : face) t = glm::vec4(glm::vec3(t) * 1.1f, 1.0f);
  LatLong dummy = make_map(8, 4, [](const glm::dvec3&) { return glm::dvec3(1.0); });
  const LookupSets sets = make_lookups(dummy, 500, 3);
  std::vector<glm::dvec3> truth;
  for (const Lookup& l : sets.uniform)
    // The linear layout's level, written out here as method.md states it:
    // (1 − g)(L − 1).
    truth.emplace_back(cube::sample_trilinear(truth_chain, (1.0 - l.gloss) * 4.0, l.direction));
  const BandErrors e = judge_chain(bright, sets.uniform, truth, linear_layout(5, GlossMapping{}));
  size_t total = 0;
  for (size_t b = 0; b < kGlossBands; ++b) {
    total += e[b].lookups;
    EXPECT_NEAR(e[b].rel_rmse, 0.1, 1e-6) << "band " << b;
    EXPECT_NEAR(e[b].p99, 0.1, 2e-3) << "band " << b;
  }
  EXPECT_EQ(total, 500u);
  EXPECT_EQ(judge_chain(truth_chain, sets.uniform, truth, linear_layout(5, GlossMapping{}))[0].rel_rmse, 0.0);
}

TEST(EndToEnd, LookupSetsAreDeterministicAndNearPeaksAreNearTheBrightestTexels) {
  LatLong map = make_map(64, 32, [](const glm::dvec3&) { return glm::dvec3(0.1); });
  map.pixels[size_t(10 * 64 + 40)] = glm::vec3(1e5f);  // the sun
  const LookupSets a = make_lookups(map, 300, 11, 3.0, 1), b = make_lookups(map, 300, 11, 3.0, 1);
  ASSERT_EQ(a.uniform.size(), 300u);
  ASSERT_EQ(a.near_peak.size(), 300u);
  const glm::dvec3 sun = cube::latlong_direction(40.5 / 64, 10.5 / 32);
  for (size_t i = 0; i < 300; ++i) {
    EXPECT_EQ(a.uniform[i].direction, b.uniform[i].direction);
    EXPECT_EQ(a.near_peak[i].gloss, b.near_peak[i].gloss);
    EXPECT_GE(glm::dot(a.near_peak[i].direction, sun), std::cos(3.0 * M_PI / 180.0) - 1e-12);
    EXPECT_GE(a.uniform[i].gloss, 0.0);
    EXPECT_LT(a.uniform[i].gloss, 1.0);
  }
  EXPECT_NE(make_lookups(map, 300, 12).uniform[0].direction, a.uniform[0].direction) << "the seed matters";
}

TEST(EndToEnd, TheFloorOfARealMapIsPositiveAndTheFastChainIsNearIt) {
  // venice at 32² faces, 6 levels: what the format loses and what the
  // default method adds, per band (printed; the fast chain must stay
  // within a few times its floor in every band).
  using namespace glint::test;
  const auto path = source_dir() / ".cache/assets/decoded/venice.exr";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "run tools/bootstrap.sh";
  LatLong map;
  std::string error;
  ASSERT_TRUE(load_latlong(path, NegativeRule::clamp, map, error)) << error;
  FilterOptions o;
  o.threads = 2;
  const cube::Level level0 = latlong_to_cube(map, 32);
  const FilterResult fast = filter_chain(level0, 6, o);
  ASSERT_TRUE(fast.error.empty()) << fast.error;
  const EndToEnd e = judge_end_to_end(fast.chain, map, make_lookups(map, 400, 5), o);
  for (size_t b = 0; b < kGlossBands; ++b) {
    fmt::print("band [{:.2f}, {:.2f}): fast {:.3f} (p99 {:.3f}), floor {:.3f} (p99 {:.3f}); near peaks fast {:.3f}, floor {:.3f}\n",
               kGlossBandEdges[b], kGlossBandEdges[b + 1], e.uniform[b].rel_rmse, e.uniform[b].p99,
               e.floor_uniform[b].rel_rmse, e.floor_uniform[b].p99, e.near_peak[b].rel_rmse,
               e.floor_near_peak[b].rel_rmse);
    EXPECT_GT(e.floor_uniform[b].rel_rmse, 0.0);
    EXPECT_LT(e.uniform[b].rel_rmse, 4.0 * e.floor_uniform[b].rel_rmse + 0.02);
  }
}
