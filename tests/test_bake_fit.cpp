// The `fit` method (baker/fit.hpp): the lookup's taps are the renderer's
// lookup, the system's rows are the shader's trilinear lookups, CGLS reaches
// the dense normal-equation solution on tiny chains, the fit lowers the
// lookup error below its centre-value start, samples the brightest texels'
// surroundings beside the sphere, keeps a constant environment,
// does not depend on the thread count, and end to end lies below its
// layout's centre-value floor.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <filesystem>
#include <map>
#include <random>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glint/baker/baker.hpp"
#include "glint/baker/end_to_end.hpp"
#include "glint/baker/fit.hpp"
#include "glint/cubemap/ktx2.hpp"
#include "support/test_support.hpp"

using namespace glint;
using namespace glint::bake;

namespace {

glm::dvec3 random_direction(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
}

cube::Level random_level(int size, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.1f, 2.0f);
  cube::Level lv = cube::constant_level(size, glm::vec3(0.0f));
  for (auto& face : lv.faces)
    for (auto& t : face) t = glm::vec4(u(rng), u(rng), u(rng), 1.0f);
  return lv;
}

// A dim sky with a compact light beside a face edge: where lookups between
// centre values are worst.
cube::Level sky_with_light(int size) {
  const glm::dvec3 light = glm::normalize(glm::dvec3(1.0, 0.35, -0.9));
  cube::Level lv = cube::constant_level(size, glm::vec3(0.0f));
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        const glm::dvec3 d = glm::normalize(cube::texel_direction(f, size, i, j));
        const double spot = std::pow(std::max(0.0, glm::dot(d, light)), 600.0);
        lv.at(f, i, j) = glm::vec4(glm::vec3(float(0.3 + 0.1 * d.y + 200.0 * spot), float(0.3), float(0.2 + 80.0 * spot)), 1.0f);
      }
  return lv;
}

// Σ w |trilinear(chain, lod, d) − y|² over the samples: the fit's objective,
// computed from the renderer's own lookup.
double lookup_error(const cube::Chain& chain, const std::vector<FitSample>& samples) {
  double e = 0.0;
  for (const FitSample& s : samples) {
    const glm::dvec3 d = glm::dvec3(cube::sample_trilinear(chain, s.lod, s.direction)) - s.target;
    e += s.weight * glm::dot(d, d);
  }
  return e;
}

// x of the dense normal equations AᵀA x = Aᵀb, one channel, by Gaussian
// elimination with partial pivoting: the brute-force reference.
// An unknown no sample reads keeps its start, as in CGLS.
std::vector<double> dense_solve(const FitSystem& s, int channel, const std::vector<glm::dvec3>& x0) {
  const size_t n = s.unknowns;
  std::vector<double> a(n * n, 0.0), b(n, 0.0);
  for (size_t r = 0; r < s.rows(); ++r)
    for (uint32_t p = s.row_start[r]; p < s.row_start[r + 1]; ++p) {
      b[s.row_col[p]] += s.row_val[p] * s.rhs[r][channel];
      for (uint32_t q = s.row_start[r]; q < s.row_start[r + 1]; ++q)
        a[s.row_col[p] * n + s.row_col[q]] += s.row_val[p] * s.row_val[q];
    }
  for (size_t k = 0; k < n; ++k)
    if (a[k * n + k] == 0.0) a[k * n + k] = 1.0, b[k] = x0[k][channel];
  for (size_t k = 0; k < n; ++k) {
    size_t piv = k;
    for (size_t i = k + 1; i < n; ++i)
      if (std::abs(a[i * n + k]) > std::abs(a[piv * n + k])) piv = i;
    for (size_t j = 0; j < n; ++j) std::swap(a[k * n + j], a[piv * n + j]);
    std::swap(b[k], b[piv]);
    for (size_t i = k + 1; i < n; ++i) {
      const double m = a[i * n + k] / a[k * n + k];
      for (size_t j = k; j < n; ++j) a[i * n + j] -= m * a[k * n + j];
      b[i] -= m * b[k];
    }
  }
  std::vector<double> x(n);
  for (size_t k = n; k-- > 0;) {
    double v = b[k];
    for (size_t j = k + 1; j < n; ++j) v -= a[k * n + j] * x[j];
    x[k] = v / a[k * n + k];
  }
  return x;
}

FilterOptions fit_options(int size, int threads = 2) {
  FilterOptions o;
  o.method = Method::fit;
  o.threads = threads;
  o.layout = texel_layout(size, GlossMapping{});
  return o;
}

}  // namespace

TEST(Fit, TapsAreTheRenderersBilinearLookupAtEdgesAndCorners) {
  std::mt19937 rng(3);
  double worst = 0.0;
  for (int size : {1, 2, 3, 4}) {
    const cube::Level lv = random_level(size, rng);
    for (int k = 0; k < 400; ++k) {
      // Every fourth direction near a corner of the cube, where three faces meet.
      glm::dvec3 d = random_direction(rng);
      if (k % 4 == 0) d = glm::normalize(glm::sign(d) + 0.02 * d);
      const cube::BilinearTaps t = cube::bilinear_taps(size, d);
      glm::dvec4 sum(0.0);
      double weights = 0.0;
      for (int i = 0; i < t.count; ++i) {
        sum += t.taps[size_t(i)].weight * glm::dvec4(lv.at(t.taps[size_t(i)].face, t.taps[size_t(i)].i, t.taps[size_t(i)].j));
        weights += t.taps[size_t(i)].weight;
      }
      EXPECT_NEAR(weights, 1.0, 1e-12);
      worst = std::max(worst, glm::length(sum - cube::sample_bilinear(lv, d)));
    }
  }
  fmt::print("taps against sample_bilinear: worst {:.3g}\n", worst);
  EXPECT_LT(worst, 1e-12);
  // A corner direction reads three texels for each missing one.
  EXPECT_GT(cube::bilinear_taps(4, glm::normalize(glm::dvec3(1.0, 1.0, 1.0))).count, 4);
}

TEST(Fit, SystemRowsAreTheShadersTrilinearLookups) {
  std::mt19937 rng(5);
  const cube::Level level0 = sky_with_light(8);
  const FilterOptions o = fit_options(8);
  const int levels = o.layout->levels();
  const std::vector<FitSample> samples = fit_samples(level0, levels, o);
  const FitSystem s = fit_system(level0, levels, samples);
  ASSERT_GT(s.rows(), 0u);
  cube::Chain chain = cube::make_chain(8, levels);
  chain.levels[0] = level0;
  for (int l = 1; l < levels; ++l) chain.levels[size_t(l)] = random_level(chain.levels[size_t(l)].size, rng);
  const std::vector<glm::dvec3> x = fit_unknowns(s, chain);
  double worst = 0.0, lowest_lod = 1e9, highest_lod = 0.0;
  for (size_t r = 0; r < s.rows(); ++r) {
    glm::dvec3 ax(0.0);
    for (uint32_t k = s.row_start[r]; k < s.row_start[r + 1]; ++k) ax += s.row_val[k] * x[s.row_col[k]];
    // b = sqrt(w)(y − level 0's part), so Ax − b + sqrt(w)·y is sqrt(w) times the lookup.
    const double sw = std::sqrt(samples[r].weight);
    const glm::dvec3 lookup = (ax - s.rhs[r] + sw * samples[r].target) / sw;
    worst = std::max(worst, glm::length(lookup - glm::dvec3(cube::sample_trilinear(chain, samples[r].lod, samples[r].direction))));
    lowest_lod = std::min(lowest_lod, samples[r].lod);
    highest_lod = std::max(highest_lod, samples[r].lod);
  }
  fmt::print("rows against sample_trilinear: worst {:.3g} over {} rows, lods {:.3f}..{:.3f}\n", worst, s.rows(), lowest_lod,
             highest_lod);
  EXPECT_LT(worst, 1e-5);
  EXPECT_EQ(lowest_lod, 1.0);
  EXPECT_NEAR(highest_lod, o.layout->level(0.0), 0.25 + 1e-9);
}

TEST(Fit, CglsReachesTheDenseNormalEquationSolution) {
  // Two tiny chains (8² linear, 4 levels: 126 unknowns; 8² texel, 3
  // levels), each with blends (4 lod steps) and with levels alone (1 step).
  for (int steps : {1, 4})
    for (bool linear : {true, false}) {
      const int size = 8;
      const cube::Level level0 = sky_with_light(size);
      FilterOptions o = fit_options(size);
      if (linear) o.layout = linear_layout(4, GlossMapping{});
      o.quality = steps;
      const int levels = o.layout->levels();
      const FitSystem s = fit_system(level0, levels, fit_samples(level0, levels, o));
      FitSolveOptions so;
      so.non_negative = false;
      so.iterations = 2000;
      so.tolerance = 1e-13;
      const std::vector<glm::dvec3> x0 = fit_unknowns(s, fit_start(level0, levels, o));
      const FitSolution cg = solve_fit(s, x0, so);
      double worst = 0.0, largest = 0.0;
      for (int c = 0; c < 3; ++c) {
        const std::vector<double> x = dense_solve(s, c, x0);
        for (size_t k = 0; k < x.size(); ++k) {
          worst = std::max(worst, std::abs(x[k] - cg.x[k][c]));
          largest = std::max(largest, std::abs(x[k]));
        }
      }
      fmt::print("{}², {} levels, {} steps: {} unknowns, CGLS {} iterations, worst |x − dense| {:.3g} (largest |x| {:.3g})\n",
                 size, levels, steps, s.unknowns, cg.iterations, worst, largest);
      ASSERT_GT(s.rows(), 0u);
      EXPECT_LT(worst, 1e-7 * largest);
      EXPECT_LE(cg.residual, cg.start_residual);
    }
}

TEST(Fit, FittedChainsLookupErrorIsBelowItsCentreValueStart) {
  const int size = 16;
  const cube::Level level0 = sky_with_light(size);
  const FilterOptions o = fit_options(size);
  const int levels = o.layout->levels();
  // The objective the fit minimises: its samples, balanced against the start.
  const cube::Chain start_chain = fit_start(level0, levels, o);
  std::vector<FitSample> samples = fit_samples(level0, levels, o);
  balance_fit_weights(samples, start_chain, 2);
  const FilterResult fit = filter_chain(level0, levels, o);
  ASSERT_TRUE(fit.error.empty()) << fit.error;
  const double start = lookup_error(start_chain, samples), fitted = lookup_error(fit.chain, samples);
  // And with each level fitted alone, at its own lod only.
  FilterOptions alone = o;
  alone.quality = 1;
  std::vector<FitSample> own = fit_samples(level0, levels, alone);
  balance_fit_weights(own, start_chain, 2);
  const double start_own = lookup_error(start_chain, own);
  const double fitted_own = lookup_error(filter_chain(level0, levels, alone).chain, own);
  fmt::print("lookup error: blends {:.4g} → {:.4g} ({:.3f}×); levels alone {:.4g} → {:.4g} ({:.3f}×)\n", start, fitted,
             fitted / start, start_own, fitted_own, fitted_own / start_own);
  EXPECT_LT(fitted, 0.9 * start);
  EXPECT_LT(fitted_own, 0.9 * start_own);
  for (int l = 1; l < levels; ++l)
    for (const auto& face : fit.chain.levels[size_t(l)].faces)
      for (const glm::vec4& t : face) EXPECT_TRUE(t.x >= 0 && t.y >= 0 && t.z >= 0) << "level " << l;
}

// Each lod has kFitPeakDirections samples within kFitPeakDegrees of level 0's
// brightest texels, weighing kFitPeakShare of its sub-grid, and balanced
// apart from it: after balance_fit_weights each set's start error equals
// the weight it had.
TEST(Fit, SamplesNearTheBrightestTexelsCountBesideTheSphere) {
  const int size = 16;
  const cube::Level level0 = sky_with_light(size);
  const FilterOptions o = fit_options(size);
  const int levels = o.layout->levels();
  std::vector<FitSample> samples = fit_samples(level0, levels, o);
  // The brightest texels, ranked here by brute force.
  std::vector<std::pair<double, glm::dvec3>> texels;
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        const glm::vec4 v = level0.at(f, i, j);
        texels.push_back({0.2126 * v.x + 0.7152 * v.y + 0.0722 * v.z, glm::normalize(cube::texel_direction(f, size, i, j))});
      }
  std::stable_sort(texels.begin(), texels.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  texels.resize(size_t(kFitPeakTexels));
  std::map<double, double> grid_weight, peak_weight;
  std::map<double, int> peak_count;
  bool seen_peak = false;
  double worst_degrees = 0.0;
  for (const FitSample& s : samples) {
    if (!s.near_peak) {
      EXPECT_FALSE(seen_peak) << "the sub-grid comes first";
      grid_weight[s.lod] += s.weight;
      continue;
    }
    seen_peak = true;
    peak_weight[s.lod] += s.weight;
    ++peak_count[s.lod];
    double nearest = 180.0;
    for (const auto& t : texels)
      nearest = std::min(nearest, std::acos(std::clamp(glm::dot(s.direction, t.second), -1.0, 1.0)) * 180.0 / M_PI);
    worst_degrees = std::max(worst_degrees, nearest);
  }
  fmt::print("{} lods; near-peak directions at most {:.3f}° from a brightest texel\n", grid_weight.size(), worst_degrees);
  EXPECT_LE(worst_degrees, kFitPeakDegrees + 1e-9);
  EXPECT_GT(worst_degrees, 0.5 * kFitPeakDegrees) << "spread over the cap, not on its axis";
  ASSERT_EQ(peak_count.size(), grid_weight.size());
  for (const auto& [lod, w] : grid_weight) {
    EXPECT_EQ(peak_count[lod], kFitPeakDirections) << "lod " << lod;
    EXPECT_NEAR(peak_weight[lod], kFitPeakShare * w, 1e-12 * w) << "lod " << lod;
  }
  // Balanced per lod and set.
  balance_fit_weights(samples, fit_start(level0, levels, o), 2);
  const cube::Chain start = fit_start(level0, levels, o);
  std::map<std::pair<double, bool>, double> error;
  for (const FitSample& s : samples) {
    const glm::dvec3 d = glm::dvec3(cube::sample_trilinear(start, s.lod, s.direction)) - s.target;
    error[{s.lod, s.near_peak}] += s.weight * glm::dot(d, d);
  }
  for (const auto& [lod, w] : grid_weight) {
    EXPECT_NEAR((error[{lod, false}]), w, 1e-9 * w) << "lod " << lod;
    EXPECT_NEAR((error[{lod, true}]), kFitPeakShare * w, 1e-9 * w) << "lod " << lod;
  }
}

TEST(Fit, ConstantEnvironmentStaysConstantAndThreadsDoNotMatter) {
  const int size = 16;
  const FilterOptions o = fit_options(size);
  const int levels = o.layout->levels();
  const cube::Chain c = filter_chain(cube::constant_level(size, glm::vec3(0.5f, 1.0f, 2.0f)), levels, o).chain;
  double worst = 0.0;
  for (int l = 1; l < levels; ++l)
    for (const auto& face : c.levels[size_t(l)].faces)
      for (const glm::vec4& t : face)
        worst = std::max({worst, std::abs(t.x / 0.5 - 1.0), std::abs(t.y - 1.0), std::abs(t.z / 2.0 - 1.0)});
  fmt::print("constant environment: worst relative deviation {:.3g}\n", worst);
  EXPECT_LT(worst, 1e-5);
  const cube::Level level0 = sky_with_light(size);
  const cube::Chain one = filter_chain(level0, levels, fit_options(size, 1)).chain;
  const cube::Chain two = filter_chain(level0, levels, fit_options(size, 2)).chain;
  for (int l = 0; l < levels; ++l)
    for (int f = 0; f < 6; ++f) EXPECT_EQ(one.levels[size_t(l)].faces[size_t(f)], two.levels[size_t(l)].faces[size_t(f)]);
}

namespace {

// Per band and set, fit against the floor of its layout; prints both. Every
// uniform band must lie below the floor. Near the peaks, the bands in
// `peaks_below` must too, and the others stay within `peak_slack` of it
// (docs/baking.md, "fit": the mirror's blends are not fitted, and the
// near-peak samples are a share of the objective, not all of it).
void expect_below_floor(const EndToEnd& e, const char* what, std::vector<size_t> peaks_below, double peak_slack) {
  for (size_t b = 0; b < kGlossBands; ++b) {
    fmt::print("{} [{:.2f}, {:.2f}): uniform fit {:.4f} floor {:.4f}; near peaks fit {:.4f} floor {:.4f}\n", what,
               kGlossBandEdges[b], kGlossBandEdges[b + 1], e.uniform[b].rel_rmse, e.floor_uniform[b].rel_rmse,
               e.near_peak[b].rel_rmse, e.floor_near_peak[b].rel_rmse);
    EXPECT_LT(e.uniform[b].rel_rmse, e.floor_uniform[b].rel_rmse) << what << " uniform band " << b;
    const bool below = std::find(peaks_below.begin(), peaks_below.end(), b) != peaks_below.end();
    EXPECT_LT(e.near_peak[b].rel_rmse, (below ? 1.0 : peak_slack) * e.floor_near_peak[b].rel_rmse)
        << what << " near-peak band " << b;
  }
}

}  // namespace

TEST(Fit, EndToEndBelowTheFloorOnASmallMapWithACompactLight) {
  LatLong map;
  map.width = 256;
  map.height = 128;
  map.pixels.resize(size_t(map.width) * size_t(map.height));
  const glm::dvec3 light = glm::normalize(glm::dvec3(0.3, 0.5, -1.0));
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const glm::dvec3 d = cube::latlong_direction((x + 0.5) / map.width, (y + 0.5) / map.height);
      const double spot = std::pow(std::max(0.0, glm::dot(d, light)), 400.0);
      map.pixels[size_t(y * map.width + x)] = glm::vec3(float(0.2 + 0.1 * d.y)) + glm::vec3(float(300.0 * spot));
    }
  const int size = 64;
  FilterOptions o = fit_options(size);
  o.source_convolution = source_convolution_of(map);
  const FilterResult r = filter_chain(latlong_to_cube(map, size), o.layout->levels(), o);
  ASSERT_TRUE(r.error.empty()) << r.error;
  expect_below_floor(judge_end_to_end(r.chain, map, make_lookups(map, 600, 7), o), "light 64²", {0, 1, 2, 3}, 1.05);
}

TEST(Fit, EndToEndBelowTheFloorOnARealMap) {
  const auto path = test::source_dir() / ".cache/assets/decoded/studio.exr";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "run tools/bootstrap.sh";
  LatLong map;
  std::string error;
  ASSERT_TRUE(load_latlong(path, NegativeRule::clamp, map, error)) << error;
  const int size = 32;
  FilterOptions o = fit_options(size);
  o.source_convolution = source_convolution_of(map);
  const FilterResult r = filter_chain(latlong_to_cube(map, size), o.layout->levels(), o);
  ASSERT_TRUE(r.error.empty()) << r.error;
  expect_below_floor(judge_end_to_end(r.chain, map, make_lookups(map, 600, 5), o), "studio 32²", {0, 1, 4}, 1.01);
}

TEST(Fit, GlintBakeTakesTheMethodAndRecordsIt) {
  using namespace glint::test;
  const auto path = source_dir() / ".cache/assets/decoded/studio.exr";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "run tools/bootstrap.sh";
  TempDir dir;
  const auto out = dir.path() / "fit.ktx2";
  const CommandResult r = run(fmt::format("{} bake {} -o {} --size 16 --method fit --threads 2 --quiet",
                                          shell_quote(glint_exe()), shell_quote(path.string()),
                                          shell_quote(out.string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  cube::Chain chain;
  std::map<std::string, std::string> kv;
  std::string error;
  ASSERT_TRUE(cube::decode_ktx2(read_text(out), chain, kv, error)) << error;
  EXPECT_EQ(kv["glint.method"], "fit");
  EXPECT_EQ(chain.level_count(), texel_layout(16, GlossMapping{}).levels());
}
