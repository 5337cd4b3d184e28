// The cone and fast filters: the cap enumeration they share, the vector
// log/exp, and the baker issue's stability cases for both, with fast
// measured against exact.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "../baker/src/cap.hpp"
#include "../baker/src/fast_math.hpp"
#include "../baker/src/filter_common.hpp"
#include "glint/baker/baker.hpp"
#include "glint/baker/metrics.hpp"

using namespace glint;
using namespace glint::bake;
using cube::constant_level;

namespace {

// A sharp environment: the test pattern plus a small light 200× brighter
// straddling the +X/+Z edge, where seams would show.
cube::Level sharp_level(int n) {
  cube::Level lv = cube::make_test_pattern(n, 1).levels[0];
  for (int j = n / 2 - 1; j <= n / 2; ++j) {
    lv.at(cube::pos_x, 0, j) = glm::vec4(200.0f, 180.0f, 150.0f, 1.0f);
    lv.at(cube::pos_z, n - 1, j) = glm::vec4(200.0f, 180.0f, 150.0f, 1.0f);
  }
  return lv;
}

FilterOptions with(Method m, LobeKind lobe = LobeKind::phong) {
  FilterOptions o;
  o.method = m;
  o.lobe = lobe;
  return o;
}

}  // namespace

TEST(Cap, RowSpansHoldEveryTexelInsideTheCone) {
  // Brute force: every texel centre with r·d ≥ c0 must be visited, on every
  // face, for directions at face centres, edges, corners and at random.
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  std::vector<glm::dvec3> dirs = {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {0, -1, 0}, {-0.2, 0.1, -1}};
  for (int k = 0; k < 40; ++k) dirs.push_back({g(rng), g(rng), g(rng)});
  for (int n : {1, 3, 16}) {
    for (glm::dvec3 r : dirs) {
      r = glm::normalize(r);
      for (double c0 : {0.999, 0.99, 0.9, 0.5, 0.1, -0.5}) {
        std::vector<char> visited(size_t(6 * n * n), 0);
        for_each_cap_row(n, r, c0, [&](int f, int j, int i0, int i1) {
          for (int i = i0; i <= i1; ++i) visited[size_t((f * n + j) * n + i)] = 1;
        });
        for (int f = 0; f < 6; ++f)
          for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
              if (glm::dot(r, glm::normalize(cube::texel_direction(f, n, i, j))) >= c0) {
                ASSERT_TRUE(visited[size_t((f * n + j) * n + i)])
                    << "n " << n << " c0 " << c0 << " face " << f << " texel " << i << "," << j;
              }
      }
    }
  }
}

TEST(Cap, FootprintSpansHoldEveryTexelThatMeetsTheCone) {
  // Taps at centroids may sit anywhere in their texel: every texel with a
  // point of its footprint (a 5×5 grid including the corners) inside the cap
  // must be visited.
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  std::vector<glm::dvec3> dirs = {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {0.3, -1, 0.01}};
  for (int k = 0; k < 30; ++k) dirs.push_back({g(rng), g(rng), g(rng)});
  for (int n : {1, 4, 32}) {
    for (glm::dvec3 r : dirs) {
      r = glm::normalize(r);
      for (double c0 : {0.9999, 0.999, 0.99, 0.9, 0.3}) {
        std::vector<char> visited(size_t(6 * n * n), 0);
        for_each_cap_row(
            n, r, c0,
            [&](int f, int j, int i0, int i1) {
              for (int i = i0; i <= i1; ++i) visited[size_t((f * n + j) * n + i)] = 1;
            },
            CapTexels::footprints);
        for (int f = 0; f < 6; ++f)
          for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
              bool meets = false;
              for (int b = 0; b <= 4 && !meets; ++b)
                for (int a = 0; a <= 4 && !meets; ++a)
                  meets = glm::dot(r, glm::normalize(cube::direction(f, (i + a / 4.0) / n, (j + b / 4.0) / n))) >= c0;
              if (meets) {
                ASSERT_TRUE(visited[size_t((f * n + j) * n + i)])
                    << "n " << n << " c0 " << c0 << " face " << f << " texel " << i << "," << j;
              }
            }
      }
    }
  }
}

TEST(Cap, NarrowCapsVisitFewTexels) {
  int centres = 0, footprints = 0;
  const glm::dvec3 r(0, 0, 1);
  const double c0 = std::cos(0.05);
  for_each_cap_row(256, r, c0, [&](int, int, int i0, int i1) { centres += i1 - i0 + 1; });
  for_each_cap_row(256, r, c0, [&](int, int, int i0, int i1) { footprints += i1 - i0 + 1; }, CapTexels::footprints);
  // The cap holds ~π(0.05·128)² ≈ 129 texel centres; the spans are tight, so
  // centres visit no more than those, and footprints add one ring (the cap
  // widened by a texel's half-diagonal: π(6.4 + 0.71)² ≈ 159).
  EXPECT_GT(centres, 110);
  EXPECT_LT(centres, 140);
  EXPECT_GE(footprints, centres);
  EXPECT_LT(footprints, 175);
}

TEST(FastMath, LogAndExpAreAccurate) {
  double worst_log = 0, worst_exp = 0;
  for (int k = 0; k < 20000; ++k) {
    const float x = std::exp(-20.0f * float(k) / 20000.0f) * (1.0f - 1e-7f * float(k % 7));
    const float y = -87.0f * float(k) / 20000.0f;
    using F = simd::Lanes<4>::F;
    F vx = simd::splat<F>(x), vy = simd::splat<F>(y);
    // Arguments near 1 too, where log's mantissa split matters.
    const float x2 = 0.5f * x + 0.25f;
    const F l3 = simd::log(simd::splat<F>(x2));
    const double l = simd::log(vx)[0], e = simd::exp(vy)[0];
    ASSERT_NEAR(l3[0], std::log(double(x2)), 3e-7 * std::max(1e-3, std::abs(std::log(double(x2)))));
    worst_log = std::max(worst_log, std::abs(l - std::log(double(x))) / std::max(1e-3, std::abs(std::log(double(x)))));
    // The float argument itself carries |y|·6e-8 of relative error.
    worst_exp = std::max(worst_exp, std::abs(e - std::exp(double(y))) / std::exp(double(y)) / (1.0 + std::abs(y)));
  }
  fmt::print("fast log: worst relative error {:.2e}; fast exp: {:.2e}\n", worst_log, worst_exp);
  EXPECT_LT(worst_log, 1e-6);
  EXPECT_LT(worst_exp, 2e-7);
  using F = simd::Lanes<4>::F;
  // The series the tap loop takes near 1, over its whole reach and a little
  // past 1 (float cosines of nearly equal unit vectors).
  double worst_near_one = 0;
  for (int k = 0; k <= 20000; ++k) {
    const float x = float(1.0 - simd::kNearOneReach * k / 20000.0) + (k % 3 == 0 ? 1e-7f : 0.0f);
    const double truth = std::log(double(x)), got = simd::log_near_one(simd::splat<F>(x))[0];
    worst_near_one = std::max(worst_near_one, std::abs(got - truth) / std::max(1e-7, std::abs(truth)));
  }
  fmt::print("log near 1: worst relative error {:.2e}\n", worst_near_one);
  EXPECT_LT(worst_near_one, 3e-7);  // measured 2.3e-7
  EXPECT_EQ(simd::exp(simd::splat<F>(-100.0f))[0], 0.0f) << "flushes below e^-87";
  EXPECT_NEAR(simd::exp(simd::splat<F>(0.0f))[0], 1.0f, 2e-7f);
}

TEST(Filters, WhiteFurnaceStaysConstantAtEveryLevel) {
  for (Method m : {Method::cone, Method::fast})
    for (LobeKind lobe : {LobeKind::phong, LobeKind::blinn}) {
      cube::Chain c = filter_chain(constant_level(16, glm::vec3(0.7f, 2.0f, 1e4f)), 5, with(m, lobe)).chain;
      double worst = 0;
      for (const auto& lv : c.levels)
        for (const auto& face : lv.faces)
          for (const auto& t : face) worst = std::max(worst, std::abs(t.z - 1e4) / 1e4);
      fmt::print("{} {}: furnace worst relative error {:.1e}\n", method_name(m), lobe_name(lobe), worst);
      // cone sums the energy and the normaliser with the same weights.
      // fast reads each level's normaliser from one octant of +X, where the
      // taps' float weights round differently (~1e-7 in a dot product moves
      // a sharp lobe's weight ~1e-6): 1.5e-5 here, 1/60 of an fp16 step.
      EXPECT_LT(worst, m == Method::cone ? 1e-6 : 5e-5) << method_name(m) << " " << lobe_name(lobe);
    }
}

TEST(Filters, FastHotTexelConservesEnergy) {
  // fast takes centre values, so energy holds where a lobe spans its texels:
  // the texel layout (at 16²: 8², 4², 2² with n = 16, 5.7, 2). Sampling the
  // 2² level's lobe, 0.7 rad wide, at its 24 texel centres is a quadrature
  // within 3 % (the exact centre values, cone with its cut-off at 1e-10,
  // hold 99.1–100.2 %), and fast's coarse pyramid at its default quality
  // adds up to 2.5 % to that.
  cube::Level lv = constant_level(16, glm::vec3(0.0f));
  lv.at(cube::pos_z, 5, 9) = glm::vec4(1e6f, 1e6f, 1e6f, 1.0f);
  const double e0 = cube::level_energy(lv, 0);
  FilterOptions o = with(Method::fast);
  o.layout = texel_layout(16, o.gloss);
  ASSERT_EQ(o.layout->levels(), 4);
  const cube::Chain c = filter_chain(lv, 4, o).chain;
  FilterOptions ro = o;
  ro.method = Method::cone;
  ro.quality = 10.0;
  const cube::Chain ref = filter_chain(lv, 4, ro).chain;
  for (int l = 1; l < 4; ++l) {
    const double e = cube::level_energy(c.levels[size_t(l)], 0), er = cube::level_energy(ref.levels[size_t(l)], 0);
    fmt::print("fast level {}: energy ratio {:.4f} (centre values {:.4f})\n", l, e / e0, er / e0);
    EXPECT_NEAR(e / e0, 1.0, 0.04) << "level " << l;
    EXPECT_NEAR(er / e0, 1.0, 0.03) << "level " << l;
    EXPECT_NEAR(e / er, 1.0, 0.025) << "level " << l;
  }
}

TEST(Filters, FastFourLaneLoopMatchesTheWidest) {
  // The 4-lane SSE2 tap loop is what x86-64 machines without AVX2 or FMA
  // run; on those that have both it is otherwise never reached (elsewhere
  // the two calls run the same loop, and the test says so). Both sum the
  // same taps (split lights' entries and paired row tails included) in
  // different lane orders, with and without fused multiply-adds. A tap's
  // weight is exp(n·log c) with c a float cosine: one rounding of c (6e-8)
  // moves it by about n·6e-8, so the two agree to that, not to float
  // rounding, for sharp lobes (measured: up to 1.2e-7·n).
  const cube::Level lv = sharp_level(64);
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  std::vector<PointQuery> queries;
  for (double n : {4.0, 40.0, 400.0, 4000.0, 40000.0})
    for (int k = 0; k < 60; ++k) {
      // Half of them around the light on the +X/+Z edge.
      const glm::dvec3 d = k % 2 ? glm::dvec3(g(rng), g(rng), g(rng))
                                 : glm::dvec3(1.0, 0.0, 1.0) + 0.05 * glm::dvec3(g(rng), g(rng), g(rng));
      queries.push_back({d, Lobe{LobeKind::phong, n}});
      queries.push_back({d, Lobe{LobeKind::blinn, 4.0 * n}});
    }
  const std::vector<glm::dvec3> widest = fast_point_values(lv, queries, 0.5, 2, TapLanes::widest);
  const std::vector<glm::dvec3> four = fast_point_values(lv, queries, 0.5, 2, TapLanes::four);
  double worst = 0.0, worst_share = 0.0;
  for (size_t k = 0; k < queries.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      ASSERT_GT(four[k][c], 0.0) << k;
      const double rel = std::abs(four[k][c] - widest[k][c]) / widest[k][c];
      const double allowed = 1e-5 + 2.5e-7 * queries[k].lobe.phong_equivalent();
      worst = std::max(worst, rel), worst_share = std::max(worst_share, rel / allowed);
      EXPECT_LT(rel, allowed) << "query " << k << " n " << queries[k].lobe.exponent;
    }
  fmt::print("fast 4 lanes against the widest: worst relative difference {:.2e}, {:.2f} of its allowance ({} queries)\n",
             worst, worst_share, queries.size());
  if (worst == 0.0) fmt::print("(identical: this machine runs the 4-lane loop for both)\n");
}

TEST(Filters, FastMatchesTheExactCentreValuesOnASharpEnvironment) {
  // fast's texels are the convolution at their centres (what the layout's
  // floor holds); the reference is cone with its cut-off at 1e-10, i.e.
  // every texel of level 0 that matters. Texel by texel at quality 1. The
  // default, 0.5, is chosen end to end, where the layout's floor dominates
  // (test_bake_end_to_end).
  const cube::Level lv = sharp_level(16);
  for (LobeKind lobe : {LobeKind::phong, LobeKind::blinn}) {
    FilterOptions eo = with(Method::cone, lobe);
    eo.quality = 10.0;
    const cube::Chain ref = filter_chain(lv, 5, eo).chain;
    FilterOptions q1 = with(Method::fast, lobe);
    q1.quality = 1.0;
    const cube::Chain fast = filter_chain(lv, 5, q1).chain;
    for (int l = 1; l < 5; ++l) {
      const ErrorStats e = compare_level(fast.levels[size_t(l)], ref.levels[size_t(l)]);
      fmt::print("fast {} level {}: rel RMSE {:.3f} %, max rel {:.2f} %\n", lobe_name(lobe), l, 100 * e.rel_rmse,
                 100 * e.max_rel);
      // Blinn's tails are heavier than the Gaussian the corrections assume.
      EXPECT_LT(e.rel_rmse, lobe == LobeKind::phong ? 0.01 : 0.02) << lobe_name(lobe) << " level " << l;
    }
  }
}

TEST(Filters, ConePointSamplingIsCloseOnlyWhereLobesAreWide) {
  // cone point-samples each output texel at its centre (as cmft does): close
  // to exact on fine levels, off on coarse ones; the report shows by how much.
  const cube::Level lv = sharp_level(16);
  FilterOptions wide = with(Method::cone);
  wide.gloss.scale = 2.0;  // level 1: n ≈ 5.7, σ ≈ 0.42 rad against 0.25 rad texels
  const cube::Chain exact = filter_exact(lv, 5, wide);
  const cube::Chain cone = filter_chain(lv, 5, wide).chain;
  const ErrorStats fine = compare_level(cone.levels[1], exact.levels[1]);
  fmt::print("cone, wide lobes, level 1: rel RMSE {:.3f} %\n", 100 * fine.rel_rmse);
  EXPECT_LT(fine.rel_rmse, 0.02);
  // Narrow lobes on wide texels are where point sampling fails.
  const cube::Chain exact_default = filter_exact(lv, 5, {});
  const cube::Chain cone_default = filter_chain(lv, 5, with(Method::cone)).chain;
  const ErrorStats coarse = compare_level(cone_default.levels[1], exact_default.levels[1]);
  fmt::print("cone, default lobes, level 1: rel RMSE {:.3f} %\n", 100 * coarse.rel_rmse);
  EXPECT_GT(coarse.rel_rmse, 2 * fine.rel_rmse);
}

TEST(Filters, BlinnExponentMapsToAQuarterPhongExponent) {
  // cos(θ/2)^(4n) and cos^n θ agree near the peak, so their chains are close.
  const cube::Level lv = cube::make_test_pattern(16, 1).levels[0];
  FilterOptions phong = with(Method::fast), blinn = with(Method::fast, LobeKind::blinn);
  blinn.gloss.bias = phong.gloss.bias + 2.0;  // ×4
  const cube::Chain a = filter_chain(lv, 5, phong).chain, b = filter_chain(lv, 5, blinn).chain;
  const ErrorStats e = compare_level(b.levels[1], a.levels[1]);
  fmt::print("blinn 4n vs phong n, level 1: rel RMSE {:.3f} %\n", 100 * e.rel_rmse);
  EXPECT_LT(e.rel_rmse, 0.03);
  EXPECT_DOUBLE_EQ(Lobe({LobeKind::blinn, 400.0}).phong_equivalent(), 100.0);
}

TEST(Filters, ExtremeExponentsStayFinite) {
  const cube::Level lv = cube::make_test_pattern(8, 1).levels[0];
  for (Method m : {Method::cone, Method::fast})
    for (double scale : {0.0, 19.0, 1e5}) {  // gloss-independent 2^bias, 2^20, +inf
      FilterOptions o = with(m);
      o.gloss.scale = scale;
      const cube::Chain c = filter_chain(lv, 4, o).chain;
      for (const auto& level : c.levels)
        for (const auto& face : level.faces)
          for (const auto& t : face) ASSERT_TRUE(std::isfinite(t.x) && t.x > 0.0f) << method_name(m) << " " << scale;
    }
}

TEST(Filters, TinyAndNonPowerOfTwoFaces) {
  for (Method m : {Method::cone, Method::fast})
    for (int n : {1, 2, 3, 6}) {
      const cube::Chain c = filter_chain(constant_level(n, glm::vec3(2.0f)), cube::max_levels(n), with(m)).chain;
      ASSERT_EQ(c.level_count(), cube::max_levels(n));
      for (const auto& level : c.levels)
        for (const auto& face : level.faces)
          for (const auto& t : face) EXPECT_NEAR(t.x, 2.0, 2e-5) << method_name(m) << " " << n;
    }
}

TEST(Filters, BitIdenticalForOneAndTwoThreads) {
  const cube::Level lv = sharp_level(16);
  for (Method m : {Method::cone, Method::fast}) {
    FilterOptions one = with(m), two = with(m);
    one.threads = 1;
    two.threads = 2;
    const cube::Chain a = filter_chain(lv, 5, one).chain, b = filter_chain(lv, 5, two).chain;
    for (int l = 0; l < 5; ++l)
      for (int f = 0; f < 6; ++f)
        EXPECT_EQ(a.levels[size_t(l)].faces[size_t(f)], b.levels[size_t(l)].faces[size_t(f)]) << method_name(m);
  }
}

TEST(Filters, NoSeamsAtAnyLevel) {
  // A smooth environment, f(d) = 4 + d·(1, 2, 3): across the +Z/+X edge
  // (+Z's last column meets +X's first) neighbours differ no more than
  // neighbours inside a face do.
  const int n0 = 32;
  cube::Level lv = constant_level(n0, glm::vec3(0.0f));
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n0; ++j)
      for (int i = 0; i < n0; ++i) {
        const glm::dvec3 d = glm::normalize(cube::texel_direction(f, n0, i, j));
        lv.at(f, i, j) = glm::vec4(float(4.0 + d.x + 2.0 * d.y + 3.0 * d.z), 1.0f, 1.0f, 1.0f);
      }
  for (Method m : {Method::cone, Method::fast}) {
    const cube::Chain c = filter_chain(lv, cube::max_levels(n0), with(m)).chain;
    for (int l = 0; l + 1 < c.level_count(); ++l) {  // faces of 2² and up
      const cube::Level& v = c.levels[size_t(l)];
      const int n = v.size;
      double across = 0, inside = 0;
      for (int j = 0; j < n; ++j) {
        across = std::max(across, double(std::abs(v.at(cube::pos_z, n - 1, j).x - v.at(cube::pos_x, 0, j).x)));
        inside = std::max(inside, double(std::abs(v.at(cube::pos_x, 0, j).x - v.at(cube::pos_x, 1, j).x)));
        inside = std::max(inside, double(std::abs(v.at(cube::pos_z, n - 1, j).x - v.at(cube::pos_z, n - 2, j).x)));
      }
      EXPECT_LE(across, 1.5 * inside + 1e-6) << method_name(m) << " level " << l;
    }
  }
}
