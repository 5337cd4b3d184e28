// The importance-sampling filters: `importance` on the CPU against `exact`,
// its invariants, and `vulkan` (the same algorithm in a compute shader)
// against the CPU under the validation layer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glint/baker/filter.hpp"
#include "glint/baker_vulkan/filter_vulkan.hpp"
#include "glint/runtime/context.hpp"

using namespace glint;
using namespace glint::bake;
using cube::constant_level;

namespace {

// Low-order and positive: every lobe of the chain resolves it.
cube::Level smooth_level(int n) {
  cube::Level lv;
  lv.size = n;
  for (int f = 0; f < 6; ++f) {
    lv.faces[size_t(f)].resize(size_t(n) * size_t(n));
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const glm::dvec3 d = glm::normalize(cube::texel_direction(f, n, i, j));
        lv.at(f, i, j) = glm::vec4(float(1.0 + 0.6 * d.x + 0.3 * d.y * d.z), float(1.0 + 0.8 * d.y * d.y),
                                   float(1.2 - 0.5 * d.z + 0.2 * d.x * d.y), 1.0f);
      }
  }
  return lv;
}

// Face colours and one-texel grid lines: sharp edges, no high dynamic range.
cube::Level sharp_level(int n) { return cube::make_test_pattern(n, 1).levels[0]; }

// The sharp map with a 2×2 "sun" 50 times brighter on +Y.
cube::Level sunny_level(int n) {
  cube::Level lv = sharp_level(n);
  for (int j = std::max(0, n / 2 - 1); j <= std::min(n - 1, n / 2); ++j)
    for (int i = n / 4; i <= std::min(n - 1, n / 4 + 1); ++i)
      lv.at(cube::pos_y, i, j) = glm::vec4(50.0f, 45.0f, 40.0f, 1.0f);
  return lv;
}

// sqrt(Σ|got − ref|²) / sqrt(Σ|ref|²) over the texels of one level, RGB.
double rel_rmse(const cube::Level& got, const cube::Level& ref) {
  double num = 0, den = 0;
  for (int f = 0; f < 6; ++f)
    for (size_t t = 0; t < ref.faces[size_t(f)].size(); ++t)
      for (int c = 0; c < 3; ++c) {
        const double r = ref.faces[size_t(f)][t][c], g = got.faces[size_t(f)][t][c];
        num += (g - r) * (g - r);
        den += r * r;
      }
  return std::sqrt(num / den);
}

bool all_finite_positive(const cube::Chain& c) {
  for (const auto& lv : c.levels)
    for (const auto& face : lv.faces)
      for (const auto& t : face)
        for (int k = 0; k < 3; ++k)
          if (!std::isfinite(t[k]) || t[k] <= 0.0f) return false;
  return true;
}

// The worst relative deviation from `c` over every texel of every level.
double furnace_error(const cube::Chain& chain, glm::vec3 c) {
  double worst = 0;
  for (const auto& lv : chain.levels)
    for (const auto& face : lv.faces)
      for (const auto& t : face)
        for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(double(t[k]) / double(c[k]) - 1.0));
  return worst;
}

FilterOptions importance(int samples = 0) {
  FilterOptions o;
  o.method = Method::importance;
  o.samples = samples;
  return o;
}

// The Vulkan path under the validation layer.
FilterResult on_gpu(const cube::Level& level0, int levels, FilterOptions o) {
  o.method = Method::vulkan;
  o.validation = true;
  return filter_vulkan(level0, levels, o);
}

// Why no validated Vulkan context can be made here ("" when one can).
std::string no_vulkan() {
  std::string error;
  return vk::Context::create({true, ""}, error) ? std::string() : error;
}

#define SKIP_WITHOUT_VULKAN()                                           \
  do {                                                                  \
    if (std::string why = no_vulkan(); !why.empty()) GTEST_SKIP() << why; \
  } while (0)

void expect_clean(const FilterResult& r) {
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_TRUE(r.validation_messages.empty()) << r.validation_messages.size() << " messages, first: "
                                             << (r.validation_messages.empty() ? "" : r.validation_messages[0]);
}

constexpr int kSize = 16, kLevels = 5;

cube::Level level_named(const std::string& name, int n) {
  return name == "smooth" ? smooth_level(n) : name == "sharp" ? sharp_level(n) : sunny_level(n);
}

// filter_exact of a test environment at 16², 5 levels, computed once.
const cube::Chain& exact_of(const std::string& name) {
  static std::map<std::string, cube::Chain> done;
  auto it = done.find(name);
  if (it == done.end()) it = done.emplace(name, filter_exact(level_named(name, kSize), kLevels, {})).first;
  return it->second;
}

// Per-level rel RMSE of `importance` (N samples) against `exact`, each below
// bound[level − 1]; prints every level and the worst ratio to its bound.
void expect_close_to_exact(const std::string& name, int samples, const std::vector<double>& bound) {
  const cube::Chain got = filter_importance(level_named(name, kSize), kLevels, importance(samples));
  double worst = 0;
  for (int l = 1; l < kLevels; ++l) {
    const double e = rel_rmse(got.levels[size_t(l)], exact_of(name).levels[size_t(l)]);
    fmt::print("{} level {}: rel RMSE {:.2e} (bound {:.1e})\n", name, l, e, bound[size_t(l - 1)]);
    worst = std::max(worst, e / bound[size_t(l - 1)]);
    EXPECT_LT(e, bound[size_t(l - 1)]) << name << " level " << l;
  }
  fmt::print("worst error / bound {:.2f}\n", worst);
}

}  // namespace

TEST(Importance, WhiteFurnaceStaysConstantAtEveryLevel) {
  const glm::vec3 c(0.7f, 2.0f, 1e4f);
  const double worst = furnace_error(filter_importance(constant_level(kSize, c), kLevels, importance()), c);
  fmt::print("worst relative deviation {:.2e}\n", worst);
  EXPECT_LT(worst, 1e-5);
}

TEST(Importance, BlinnWhiteFurnaceStaysConstant) {
  const glm::vec3 c(0.7f, 2.0f, 1e4f);
  FilterOptions o = importance();
  o.lobe = LobeKind::blinn;
  const double worst = furnace_error(filter_importance(constant_level(kSize, c), kLevels, o), c);
  fmt::print("worst relative deviation {:.2e}\n", worst);
  EXPECT_LT(worst, 1e-5);
}

// A single texel 1e6 bright is the hardest input for a sampler: on the 2²
// and 1² levels an output texel's samples spread over a quarter or a whole
// face, and few of them see the hot texel (N = 256 measured: 0.9 %, 1.5 %,
// 6.5 %, 40 % from level 1 to 4). The sums are exact in expectation, so the
// finer levels are held to 3 %, the two coarsest only to 50 %.
TEST(Importance, HotTexelConservesEnergy) {
  cube::Level lv = constant_level(kSize, glm::vec3(0.0f));
  lv.at(cube::pos_z, 5, 9) = glm::vec4(1e6f, 1e6f, 1e6f, 1.0f);
  const double e0 = cube::level_energy(lv, 0);
  const cube::Chain c = filter_importance(lv, kLevels, importance(256));
  double worst_fine = 0, worst_coarse = 0;
  for (int l = 1; l < kLevels; ++l) {
    const double err = std::abs(cube::level_energy(c.levels[size_t(l)], 0) / e0 - 1.0);
    const bool coarse = c.levels[size_t(l)].size <= 2;
    fmt::print("level {} ({}²): energy error {:.4f}\n", l, c.levels[size_t(l)].size, err);
    (coarse ? worst_coarse : worst_fine) = std::max(coarse ? worst_coarse : worst_fine, err);
    EXPECT_LT(err, coarse ? 0.5 : 0.03) << "level " << l;
  }
  fmt::print("worst energy error {:.4f} (faces 4² and up), {:.4f} (2² and 1²)\n", worst_fine, worst_coarse);
}

// Bounds: the measured errors (N = 256) with a margin of about 1.4–1.7.
TEST(Importance, MatchesExactOnASmoothEnvironment) {
  // measured 9.3e-4, 1.9e-3, 5.3e-3, 8.7e-3
  expect_close_to_exact("smooth", 256, {1.5e-3, 3e-3, 8e-3, 1.2e-2});
}

TEST(Importance, MatchesExactOnASharpEnvironment) {
  // measured 3.4e-2, 3.2e-2, 3.0e-2, 3.2e-2: level 1's lobe is narrower
  // than a source texel, where bilinear lookups and `exact`'s texel-centre
  // sums reconstruct the grid lines differently.
  expect_close_to_exact("sharp", 256, {5e-2, 5e-2, 5e-2, 5e-2});
}

// High dynamic range is the sampler's weak spot: few samples carry the sun
// on the coarse levels (at N = 1024 every level is under 5 %).
TEST(Importance, MatchesExactOnASunnyEnvironmentLoosely) {
  // measured 0.149, 0.060, 0.290, 0.311
  expect_close_to_exact("sunny", 256, {0.2, 0.1, 0.4, 0.4});
}

TEST(Importance, ErrorFallsAsSamplesGrow) {
  const cube::Level lv = sharp_level(kSize);
  const cube::Chain few = filter_importance(lv, kLevels, importance(16));
  const cube::Chain many = filter_importance(lv, kLevels, importance(256));
  double worst = 0;
  for (int l = 1; l < kLevels; ++l) {
    const double e16 = rel_rmse(few.levels[size_t(l)], exact_of("sharp").levels[size_t(l)]);
    const double e256 = rel_rmse(many.levels[size_t(l)], exact_of("sharp").levels[size_t(l)]);
    fmt::print("level {}: rel RMSE {:.2e} (N=16) -> {:.2e} (N=256)\n", l, e16, e256);
    worst = std::max(worst, e256 / e16);
    EXPECT_LT(e256, 0.6 * e16) << "level " << l;
  }
  fmt::print("worst ratio N=256 / N=16: {:.2f}\n", worst);
}

TEST(Importance, BitIdenticalForOneAndTwoThreads) {
  const cube::Level lv = sharp_level(kSize);
  FilterOptions one = importance(64), two = importance(64);  // sharp map: many distinct values
  one.threads = 1;
  two.threads = 2;
  const cube::Chain a = filter_importance(lv, kLevels, one), b = filter_importance(lv, kLevels, two);
  for (int l = 0; l < kLevels; ++l)
    for (int f = 0; f < 6; ++f)
      EXPECT_EQ(0, std::memcmp(a.levels[size_t(l)].faces[size_t(f)].data(), b.levels[size_t(l)].faces[size_t(f)].data(),
                               a.levels[size_t(l)].faces[size_t(f)].size() * sizeof(glm::vec4)))
          << "level " << l << " face " << f;
}

TEST(Importance, GlossZeroAndTheMirrorAreFinite) {
  const cube::Level lv = sunny_level(kSize);
  FilterOptions wide = importance(64);
  wide.gloss.bias = 0.0;  // gloss 0 is n = 1, the widest phong lobe
  EXPECT_TRUE(all_finite_positive(filter_importance(lv, kLevels, wide)));
  FilterOptions mirror = importance(64);
  mirror.gloss.scale = 1e5;  // every level but the last is +inf
  ASSERT_TRUE(level_lobe(1, kLevels, mirror).is_mirror());
  const cube::Chain m = filter_importance(lv, kLevels, mirror);
  EXPECT_TRUE(all_finite_positive(m));
  // A mirror texel box-filters level 0 over its footprint: the sun keeps its
  // energy at a mirror level, to within the bilinear taps' spill.
  const double ratio = cube::level_energy(m.levels[1], 0) / cube::level_energy(lv, 0);
  fmt::print("mirror level 1: energy ratio {:.4f}\n", ratio);
  EXPECT_NEAR(ratio, 1.0, 0.05);
}

TEST(Importance, TinyFaces) {
  for (int n : {1, 2, 3}) {
    const int levels = std::max(2, cube::max_levels(n));  // face size 1: level 1 is 1² too
    const cube::Chain c = filter_importance(sunny_level(n), levels, importance(64));
    ASSERT_EQ(c.level_count(), levels);
    EXPECT_TRUE(all_finite_positive(c)) << n;
    const glm::vec3 k(0.5f, 1.0f, 3.0f);
    const double worst = furnace_error(filter_importance(constant_level(n, k), levels, importance(64)), k);
    EXPECT_LT(worst, 1e-5) << n;
  }
}

TEST(Importance, ReportsProgressUpToTheTotal) {
  FilterOptions o = importance(16);
  size_t last = 0, total = 0;
  o.progress = [&](size_t done, size_t all) {
    last = std::max(last, done);
    total = all;
  };
  filter_importance(sharp_level(8), 4, o);
  EXPECT_EQ(total, size_t(6 * (16 + 4 + 1)));
  EXPECT_EQ(last, total);
}

TEST(Vulkan, WhiteFurnaceStaysConstantAtEveryLevel) {
  SKIP_WITHOUT_VULKAN();
  const glm::vec3 c(0.7f, 2.0f, 1e4f);
  for (LobeKind kind : {LobeKind::phong, LobeKind::blinn}) {
    FilterOptions o;
    o.lobe = kind;
    const FilterResult r = on_gpu(constant_level(kSize, c), kLevels, o);
    expect_clean(r);
    const double worst = furnace_error(r.chain, c);
    fmt::print("{}: worst relative deviation {:.2e}\n", lobe_name(kind), worst);
    EXPECT_LT(worst, 1e-5) << lobe_name(kind);
  }
}

// Bound 1e-3: Vulkan only promises 4 bits of sub-texel and mip-level
// precision to hardware samplers; lavapipe filters in float (measured 7e-7).
TEST(Vulkan, MatchesTheCpuImportanceSampler) {
  SKIP_WITHOUT_VULKAN();
  for (LobeKind kind : {LobeKind::phong, LobeKind::blinn}) {
    FilterOptions o = importance(256);
    o.lobe = kind;
    const cube::Level lv = sunny_level(kSize);
    const cube::Chain cpu = filter_importance(lv, kLevels, o);
    const FilterResult gpu = on_gpu(lv, kLevels, o);
    expect_clean(gpu);
    ASSERT_EQ(gpu.chain.level_count(), kLevels);
    EXPECT_EQ(rel_rmse(gpu.chain.levels[0], lv), 0.0);
    double worst = 0;
    for (int l = 1; l < kLevels; ++l) {
      const double e = rel_rmse(gpu.chain.levels[size_t(l)], cpu.levels[size_t(l)]);
      fmt::print("{} level {}: GPU vs CPU rel RMSE {:.2e}\n", lobe_name(kind), l, e);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-3) << lobe_name(kind) << " level " << l;
    }
    fmt::print("{}: worst GPU vs CPU rel RMSE {:.2e}\n", lobe_name(kind), worst);
  }
}

TEST(Vulkan, GlossZeroAndTheMirrorAreFinite) {
  SKIP_WITHOUT_VULKAN();
  const cube::Level lv = sunny_level(kSize);
  FilterOptions wide = importance(64), mirror = importance(64);
  wide.gloss.bias = 0.0;
  mirror.gloss.scale = 1e5;
  double worst = 0;
  for (const FilterOptions& o : {wide, mirror}) {
    const FilterResult r = on_gpu(lv, kLevels, o);
    expect_clean(r);
    EXPECT_TRUE(all_finite_positive(r.chain));
    const cube::Chain cpu = filter_importance(lv, kLevels, o);
    for (int l = 1; l < kLevels; ++l) {
      const double e = rel_rmse(r.chain.levels[size_t(l)], cpu.levels[size_t(l)]);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-3) << "level " << l;
    }
  }
  fmt::print("worst GPU vs CPU rel RMSE {:.2e}\n", worst);
}

TEST(Vulkan, TinyFaces) {
  SKIP_WITHOUT_VULKAN();
  double worst = 0;
  for (int n : {1, 2, 3}) {
    const int levels = std::max(2, cube::max_levels(n));
    const FilterResult r = on_gpu(sunny_level(n), levels, importance(64));
    expect_clean(r);
    ASSERT_EQ(r.chain.level_count(), levels);
    EXPECT_TRUE(all_finite_positive(r.chain)) << n;
    const cube::Chain cpu = filter_importance(sunny_level(n), levels, importance(64));
    for (int l = 1; l < levels; ++l) {
      const double e = rel_rmse(r.chain.levels[size_t(l)], cpu.levels[size_t(l)]);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-3) << "face " << n << " level " << l;
    }
  }
  fmt::print("worst GPU vs CPU rel RMSE {:.2e}\n", worst);
}

TEST(Vulkan, ReportsProgressPerLevel) {
  SKIP_WITHOUT_VULKAN();
  FilterOptions o = importance(16);
  std::vector<size_t> calls;
  size_t total = 0;
  o.progress = [&](size_t done, size_t all) {
    calls.push_back(done);
    total = all;
  };
  expect_clean(on_gpu(sharp_level(8), 4, o));
  EXPECT_EQ(calls, (std::vector<size_t>{6 * 16, 6 * 20, 6 * 21}));
  EXPECT_EQ(total, size_t(6 * 21));
}

TEST(Vulkan, AnUnknownDeviceIsAnErrorNotAThrow) {
  SKIP_WITHOUT_VULKAN();
  FilterOptions o;
  o.device = "no such device";
  FilterResult r;
  EXPECT_NO_THROW(r = filter_vulkan(sharp_level(4), 3, o));
  EXPECT_NE(r.error.find("no such device"), std::string::npos) << r.error;
  EXPECT_TRUE(r.chain.levels.empty());
}

