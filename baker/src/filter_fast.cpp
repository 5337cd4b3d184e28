// `fast`: the cone filter over a pre-downsampled source (in the spirit of
// Manson & Sloan 2016, "Fast Filtering of Reflection Probes"). Level ℓ reads
// the coarsest pyramid level whose texels are at most 1/quality of the
// lobe's width, so every output texel costs about the same number of taps
// whatever its gloss.
//
// A coarse texel stands for the level-0 texels it covers by their summed
// energy Σω·L, placed at their luminance-weighted centroid: a small bright
// light stays exactly where it is at every pyramid level instead of moving
// to its texel's centre, which is what makes texels as wide as the lobe
// usable. The normaliser uses each texel's solid angle at its geometric
// centroid, so a constant environment stays constant (to the float
// rounding of the taps' weights, ~1e-5). It depends on geometry alone, so
// each level computes it for one octant of one face and reads it for all
// 48 symmetric texels: the tap loop then sums energy only.
//
// A second-order correction keeps the error down at that coarseness: a
// coarse texel whose energy spreads s² (angle², about its centroid) is the
// lobe box-averaged over that spread, i.e. the lobe broadened to variance
// σ² + s² with its mass kept.
//
// Each output texel is the convolution at its centre, as the layout's floor
// is (end_to_end.hpp): judged as the shader samples a chain, centre values
// beat footprint averages, which blur a small level's texels a second time
// before its bilinear lookups blur them again (docs/baking.md, "Methods").
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "cap.hpp"
#include "fast_math.hpp"
#include "filter_common.hpp"

namespace glint::bake {
namespace {

// One pyramid level as structure-of-arrays, index (f·n + j)·n + i, padded
// by kLanes so the tap loop may read whole lane groups past a row's end.
constexpr size_t kLanes = 8;  // the widest lane group cap_taps uses
struct CentroidLevel {
  int n = 0;
  std::vector<float> er, eg, eb;  // energy Σ ω·L over the covered level-0 texels
  std::vector<float> omega;       // Σ ω
  std::vector<float> cx, cy, cz;  // luminance-weighted mean direction (unit)
  std::vector<float> gx, gy, gz;  // solid-angle-weighted mean direction (unit)
  std::vector<float> spread;         // luminance-weighted mean angle² about the centroid
  std::vector<float> centre_spread;  // solid-angle-weighted mean angle² about the centre
  glm::dvec3 energy(size_t k) const { return {er[k], eg[k], eb[k]}; }
  // Texels with strong contrast inside (a light's edge, a small light) keep
  // their numerator as their four half-size sub-texels instead (energy,
  // centroid and spread each), or, for the brightest, as finer blocks or
  // their level-0 texels. Their er/eg/eb are 0 so the vector loop adds only
  // their normaliser. Their entries follow each other in texel order, and
  // the entry arrays end with kLanes of zeros. sub_start[k] (one per texel
  // and one past the last) is the first entry of the split texels at k or
  // after, so the entries of a texel span [k0, k1] are [sub_start[k0],
  // sub_start[k1 + 1]): a row's in two loads, without a search.
  std::vector<float> sub_er, sub_eg, sub_eb, sub_cx, sub_cy, sub_cz, sub_spread;
  std::vector<uint32_t> sub_start;           // empty: no texel is split
  glm::dvec3 total_energy(size_t k) const;  // er/eg/eb or the sub-texels' sum
};

glm::dvec3 CentroidLevel::total_energy(size_t k) const {
  if (sub_start.empty() || sub_start[k] == sub_start[k + 1]) return energy(k);
  glm::dvec3 e(0.0);
  for (size_t c = sub_start[k]; c < sub_start[k + 1]; ++c) e += glm::dvec3(sub_er[c], sub_eg[c], sub_eb[c]);
  return e;
}

// A coarse texel is split when one of its sub-texels is at least this much
// brighter (luminance per solid angle) than another, and it holds at least
// the level's mean texel energy: smooth content never is, so a constant
// environment still stays constant.
constexpr double kDetailContrast = 1.25;
// A split texel holding this many times the mean (a light) keeps finer
// entries still: blocks at most half the narrowest lobe reading the level
// wide (light_grid), or its level-0 texels themselves, as points, when
// those are finer and at most 64.
constexpr double kPointSplit = 8.0;

// The grid, a power-of-two multiple of n, whose texels are at most σ/2 wide
// (2/g at a face centre) for a light's entries; n0 or more means points.
int light_grid(int n, int n0, double sigma) {
  int g = 2 * n;
  while (g < n0 && 2.0 / g > 0.5 * sigma && g < 8 * n) g *= 2;
  return g;
}

// What a pyramid texel (or a light's block) sums over the level-0 texels it
// covers, each of solid angle w, value v and unit direction d: the energy
// Σw·v, Σw, Y = Σw·lum·d, Σw·lum and G = Σw·d.
struct Moments {
  glm::dvec3 e{0.0}, y{0.0}, g{0.0};
  double om = 0.0, lum = 0.0;
  void add(double w, const glm::dvec3& v, const glm::dvec3& d) {
    const double l = luminance(v);
    e += w * v, om += w, y += w * l * d, lum += w * l, g += w * d;
  }
  Moments& operator+=(const Moments& o) {
    e += o.e, om += o.om, y += o.y, lum += o.lum, g += o.g;
    return *this;
  }
  // The solid-angle centroid, and the mean angle² about it.
  glm::dvec3 centre() const { return g / glm::length(g); }
  double centre_spread() const { return std::max(0.0, 2.0 * (1.0 - glm::length(g) / om)); }
  // The luminance centroid, and the mean angle² about it; a black texel has
  // none, so its centre's (its energy is zero anyway).
  glm::dvec3 centroid(double& spread) const {
    const double yl = glm::length(y);
    if (!(yl > 0.0 && lum > 0.0)) return spread = centre_spread(), centre();
    spread = std::max(0.0, 2.0 * (1.0 - yl / lum));
    return y / yl;
  }
};

// Builds the pyramid levels p with sigma[p] > 0 in one pass over level 0;
// sigma[p] is the width of the narrowest lobe that reads level p.
// Every coarse texel is a sum over the level-0 texels it covers, so the
// spreads come from the sums too: the weighted mean of 2(1 − d·ȳ) about the
// normalised mean ȳ = Y/|Y| is 2(1 − |Y|/Σw).
std::vector<CentroidLevel> build_pyramid(const cube::Level& level0, const std::vector<double>& sigma, int threads) {
  // (Texels may also be split for detail; see kDetailContrast.)
  const int n0 = level0.size;
  using Sums = std::vector<Moments>;
  std::vector<CentroidLevel> out(sigma.size());
  // Sums on each wanted level's grid (n) and on its half-size sub-grid (2n,
  // which nests exactly: ⌊⌊a·2n/n0⌋/2⌋ = ⌊a·n/n0⌋). Lights' finer blocks
  // are summed from level 0 when a light is split: they are few.
  std::vector<int> grids;
  for (size_t p = 0; p < sigma.size(); ++p) {
    if (!(sigma[p] > 0.0)) continue;
    const int n = cube::level_size(n0, int(p));
    for (int g : {n, 2 * n})
      if (g <= n0 && std::find(grids.begin(), grids.end(), g) == grids.end()) grids.push_back(g);
  }
  std::vector<Sums> sums(grids.size());
  for (size_t q = 0; q < grids.size(); ++q) sums[q].resize(size_t(6) * size_t(grids[q]) * size_t(grids[q]));
  auto grid_sums = [&](int g) -> const Sums* {
    const auto it = std::find(grids.begin(), grids.end(), g);
    return it == grids.end() ? nullptr : &sums[size_t(it - grids.begin())];
  };
  // Every face has the same texel solid angles: one table, not six faces'
  // worth of atan2.
  const std::vector<double> solid_angle = cube::face_solid_angles(n0);
  // A grid whose double is a grid too is summed from it, 2×2 children per
  // texel (the grids nest exactly); the others, usually only the finest,
  // from level 0 in one pass. Faces map onto the same face at every level:
  // one worker per face.
  std::vector<size_t> order(grids.size()), roots;
  for (size_t q = 0; q < grids.size(); ++q) order[q] = q;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return grids[a] > grids[b]; });
  for (size_t q : order)
    if (!grid_sums(2 * grids[q])) roots.push_back(q);
  parallel_for(6, threads, [&](size_t face) {
    const int f = int(face);
    for (int j = 0; j < n0; ++j)
      for (int i = 0; i < n0; ++i) {
        const double w = solid_angle[size_t(j) * size_t(n0) + size_t(i)];
        const glm::dvec3 d = glm::normalize(cube::texel_direction(f, n0, i, j));
        const glm::dvec3 v(level0.at(f, i, j));
        for (size_t q : roots) {
          const int n = grids[q];
          sums[q][(size_t(f) * size_t(n) + size_t(j * n / n0)) * size_t(n) + size_t(i * n / n0)].add(w, v, d);
        }
      }
    for (size_t q : order) {
      const Sums* fine = grid_sums(2 * grids[q]);
      if (!fine) continue;
      const size_t n = size_t(grids[q]);
      Sums& s = sums[q];
      for (size_t j = 0; j < n; ++j)
        for (size_t i = 0; i < n; ++i) {
          const size_t k = (face * n + j) * n + i;
          for (size_t c = 0; c < 4; ++c) s[k] += (*fine)[(face * 2 * n + 2 * j + c / 2) * 2 * n + 2 * i + c % 2];
        }
    }
  });
  for (size_t p = 0; p < sigma.size(); ++p) {
    if (!(sigma[p] > 0.0)) continue;
    const int n = cube::level_size(n0, int(p));
    const Sums& s = *grid_sums(n);
    CentroidLevel& lv = out[p];
    lv.n = n;
    const size_t count = s.size();
    for (auto* v : {&lv.er, &lv.eg, &lv.eb, &lv.omega, &lv.cx, &lv.cy, &lv.cz, &lv.gx, &lv.gy, &lv.gz, &lv.spread,
                    &lv.centre_spread})
      v->assign(count + kLanes, 0.0f);
    for (size_t k = 0; k < count; ++k) {
      const Moments& t = s[k];
      lv.er[k] = float(t.e.x), lv.eg[k] = float(t.e.y), lv.eb[k] = float(t.e.z);
      lv.omega[k] = float(t.om);
      double spread;
      const glm::dvec3 centroid = t.centroid(spread), centre = t.centre();
      lv.cx[k] = float(centroid.x), lv.cy[k] = float(centroid.y), lv.cz[k] = float(centroid.z);
      lv.gx[k] = float(centre.x), lv.gy[k] = float(centre.y), lv.gz[k] = float(centre.z);
      lv.centre_spread[k] = float(t.centre_spread());
      lv.spread[k] = float(spread);
    }
    const Sums* fine = grid_sums(2 * n);
    if (!fine) continue;  // level-0 texels are points already
    // The lights' grid: n0 or more where its texels would be level 0's (points).
    const int lg = light_grid(n, n0, sigma[p]);
    double mean_lum = 0.0;
    for (size_t k = 0; k < count; ++k) mean_lum += s[k].lum;
    mean_lum /= double(count);
    lv.sub_start.assign(count + 1, 0);
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          const size_t k = (size_t(f) * size_t(n) + size_t(j)) * size_t(n) + size_t(i);
          lv.sub_start[k] = uint32_t(lv.sub_er.size());
          if (s[k].lum < mean_lum || s[k].lum <= 0.0) continue;
          size_t sub[4];
          double lo = INFINITY, hi = 0.0;
          for (int c = 0; c < 4; ++c) {
            sub[c] = (size_t(f) * size_t(2 * n) + size_t(2 * j + c / 2)) * size_t(2 * n) + size_t(2 * i + c % 2);
            const double density = (*fine)[sub[c]].lum / (*fine)[sub[c]].om;
            lo = std::min(lo, density), hi = std::max(hi, density);
          }
          if (!(hi > kDetailContrast * lo)) continue;
          auto push = [&](const glm::dvec3& centroid, const glm::dvec3& e, double spread) {
            lv.sub_cx.push_back(float(centroid.x)), lv.sub_cy.push_back(float(centroid.y));
            lv.sub_cz.push_back(float(centroid.z));
            lv.sub_er.push_back(float(e.x)), lv.sub_eg.push_back(float(e.y)), lv.sub_eb.push_back(float(e.z));
            lv.sub_spread.push_back(float(spread));
          };
          // The level-0 texels a with ⌊a·n/n0⌋ = i, per axis.
          const int a0 = (i * n0 + n - 1) / n, a1 = ((i + 1) * n0 + n - 1) / n;
          const int b0 = (j * n0 + n - 1) / n, b1 = ((j + 1) * n0 + n - 1) / n;
          const bool light = s[k].lum >= kPointSplit * mean_lum;
          if (light && lg > 2 * n && lg < n0) {
            // Blocks of the lights' grid, q² of them, each summed from the
            // level-0 texels a with ⌊a·lg/n0⌋ = its column (and rows alike).
            const int q = lg / n;
            for (int bq = j * q; bq < (j + 1) * q; ++bq)
              for (int aq = i * q; aq < (i + 1) * q; ++aq) {
                Moments block;
                for (int b = (bq * n0 + lg - 1) / lg; b < ((bq + 1) * n0 + lg - 1) / lg; ++b)
                  for (int a = (aq * n0 + lg - 1) / lg; a < ((aq + 1) * n0 + lg - 1) / lg; ++a)
                    block.add(solid_angle[size_t(b) * size_t(n0) + size_t(a)], glm::dvec3(level0.at(f, a, b)),
                              glm::normalize(cube::texel_direction(f, n0, a, b)));
                double spread;
                const glm::dvec3 centroid = block.centroid(spread);
                push(centroid, block.e, spread);
              }
          } else if (light && lg >= n0 && (a1 - a0) * (b1 - b0) <= 64) {
            for (int b = b0; b < b1; ++b)
              for (int a = a0; a < a1; ++a)
                push(glm::normalize(cube::texel_direction(f, n0, a, b)),
                     solid_angle[size_t(b) * size_t(n0) + size_t(a)] * glm::dvec3(level0.at(f, a, b)), 0.0);
          } else {
            for (size_t c : sub) {
              double spread;
              const glm::dvec3 centroid = (*fine)[c].centroid(spread);
              push(centroid, (*fine)[c].e, spread);
            }
          }
          lv.er[k] = lv.eg[k] = lv.eb[k] = 0.0f;
        }
      }
    lv.sub_start[count] = uint32_t(lv.sub_er.size());
    if (lv.sub_start[count] == 0) lv.sub_start.clear();  // nothing split: no lookups per row
    // The tap loop reads whole lane groups past a run's end.
    for (auto* v : {&lv.sub_er, &lv.sub_eg, &lv.sub_eb, &lv.sub_cx, &lv.sub_cy, &lv.sub_cz, &lv.sub_spread})
      v->resize(v->size() + kLanes, 0.0f);
  }
  return out;
}

// What one pass of the tap loop sums over the cap: the energy Σ w(centroid)·E
// (the split texels' sub-texels included), or the normaliser Σ w(centre)·Ω,
// which depends on the geometry alone, so a level takes it from one octant
// of one face (level_normalisers).
enum class TapSum { energy, weight };

// The cut-off: bright lights are thousands of times the mean in real maps, so
// the tails matter well below cone's default 1e-4.
constexpr double kFastCutoff = 1e-5;

// Where the logarithm is taken as its series (simd::log_near_one): the
// narrow caps of the sharp levels, which then need no frexp and no division
// per tap.
constexpr double kSeriesReach = simd::kNearOneReach;

// One lobe's cap on one pyramid level, computed once per level: the lobe's
// cut-off cosine c0 (the widest lobe any tap uses; spreads only widen it),
// the bounds the rows are enumerated with, and how its logarithm is taken.
struct TapCap {
  bool phong = true;
  float base_var = 1.0f;  // 1/n of the phong-equivalent exponent
  double c0 = -1.0;
  CapBounds bounds;
  bool series = false;  // 1 − g(c0) ≤ kSeriesReach
  // Per pyramid texel and per split entry, the energy pass's broadened
  // exponent κ/(var + s²), when the cap serves a whole level (energy_tables);
  // empty: computed per tap.
  std::vector<float> energy_e, sub_e;
};
TapCap tap_cap(const CentroidLevel& src, const Lobe& lobe) {
  TapCap t;
  t.phong = lobe.kind == LobeKind::phong;
  t.base_var = float(1.0 / lobe.phong_equivalent());
  t.c0 = lobe.cutoff_cos(kFastCutoff);
  // Taps sit at centroids or centres, anywhere in their texel.
  t.bounds = cap_bounds(src.n, t.c0, CapTexels::footprints);
  const double g0 = t.phong ? t.c0 : 0.5 * (1.0 + t.c0);
  t.series = 1.0 - g0 <= kSeriesReach;
  return t;
}

// Fills the cap's exponent tables for the energy pass over a whole level:
// a division per texel once instead of once per tap.
void energy_tables(const CentroidLevel& src, TapCap& t) {
  const float kappa = t.phong ? 1.0f : 2.0f;
  t.energy_e.resize(src.spread.size());
  for (size_t k = 0; k < src.spread.size(); ++k) t.energy_e[k] = kappa / (t.base_var + src.spread[k]);
  t.sub_e.resize(src.sub_spread.size());
  for (size_t k = 0; k < src.sub_spread.size(); ++k) t.sub_e[k] = kappa / (t.base_var + src.sub_spread[k]);
}

// log g for g in [1 − kSeriesReach, 1] (kSeries) or any g > 0.
template <bool kSeries, class F>
GLINT_INLINE F lobe_log(F g) {
  if constexpr (kSeries) {
    return simd::log_near_one(g);
  } else {
    return simd::log(simd::max(g, simd::splat<F>(1e-30f)));
  }
}

// The taps of one sub-direction r over the cap c ≥ c0 of a pyramid level.
// A tap's lobe is broadened by its texel's spread, e = κ/(var + s²), and
// scaled by e so it keeps its mass; in log form the weight is e·g(c) with
// phong g = log c, κ = 1, and blinn g = log((1 + c)/2), κ = 2 (n/2, n = 4/var).
// Rows run in lanes of kWidth independent accumulators (vector extensions),
// summed in a fixed order: results depend on which of the compiled loops
// runs (cap_taps_any), never on the thread count.
// Returns the energy, or the normaliser in x.
template <bool kPhong, bool kSeries, int kWidth, TapSum kSum>
GLINT_INLINE glm::dvec3 cap_taps(const CentroidLevel& src, const glm::vec3& r, const TapCap& cap) {
  using F = typename simd::Lanes<kWidth>::F;
  constexpr bool kEnergy = kSum == TapSum::energy;
  const float base_var = cap.base_var;
  const F kappa = simd::splat<F>(kPhong ? 1.0f : 2.0f), c0 = simd::splat<F>(float(cap.c0));
  using IntF = simd::IntOf<F>;
  F lane, half_lane;  // l, and l mod kWidth/2
  IntF upper;         // lanes kWidth/2 and up
  for (int l = 0; l < kWidth; ++l)
    lane[l] = float(l), half_lane[l] = float(l % (kWidth / 2)), upper[l] = l >= kWidth / 2 ? -1 : 0;
  auto load = [](const std::vector<float>& v, size_t k) __attribute__((always_inline)) {
    F x;
    std::memcpy(&x, v.data() + k, sizeof x);
    return x;
  };
  // The tap's point (centroid or centre), spread and what it weights.
  const std::vector<float>& px = kEnergy ? src.cx : src.gx;
  const std::vector<float>& py = kEnergy ? src.cy : src.gy;
  const std::vector<float>& pz = kEnergy ? src.cz : src.gz;
  const std::vector<float>& spread = kEnergy ? src.spread : src.centre_spread;
  // Lane accumulators run over the whole cap and are summed once, in lane
  // order, at the end; the split texels' sub-texels have their own.
  F ar{}, ag{}, ab{}, dr{}, dg{}, db{};
  double weight = 0.0;
  const bool tables = !cap.energy_e.empty();
  const int m = src.n;
  // Taps' weights e·exp(e·g(c)) at cosines c with exponents e, 0 outside
  // the cap and in the lanes `in` leaves out.
  auto weights = [&](F c, F e, IntF in) __attribute__((always_inline)) {
    return simd::select<F>((c >= c0) & in, e * simd::exp(e * lobe_log<kSeries>(kPhong ? c : 0.5f * (1.0f + c))),
                           F{});
  };
  // One lane group of pyramid texels: get(v) loads array v's kWidth values,
  // `in` marks the lanes that are taps of this cap's rows.
  auto group = [&](const auto& get, IntF in) __attribute__((always_inline)) {
    const F c = r.x * get(px) + r.y * get(py) + r.z * get(pz);
    const F w = weights(c, kEnergy && tables ? get(cap.energy_e) : kappa / (base_var + get(spread)), in);
    if constexpr (kEnergy) {
      ar += w * get(src.er);
      ag += w * get(src.eg);
      ab += w * get(src.eb);
    } else {
      // In double: one normaliser serves 48 texels.
      const F wo = w * get(src.omega);
      for (int l = 0; l < kWidth; ++l) weight += double(wo[l]);
    }
  };
  // One lane group of split texels' entries.
  auto sub_group = [&](const auto& get, IntF in) __attribute__((always_inline)) {
    const F c = r.x * get(src.sub_cx) + r.y * get(src.sub_cy) + r.z * get(src.sub_cz);
    const F w = weights(c, tables ? get(cap.sub_e) : kappa / (base_var + get(src.sub_spread)), in);
    dr += w * get(src.sub_er), dg += w * get(src.sub_eg), db += w * get(src.sub_eb);
  };
  // A run [first, end) of one family of arrays goes to `body` in whole
  // groups while more than half a group is left. On 8 lanes the tail (the
  // whole run when it is short, as a cap's top and bottom rows are) waits
  // in `waiting` and shares a group with the next family member's tail.
  struct Tail {
    size_t at = 0, count = 0;
  };
  constexpr size_t kHalf = kWidth / 2;
  auto whole = [&](size_t k) {
    return [&, k](const std::vector<float>& v) __attribute__((always_inline)) { return load(v, k); };
  };
  auto feed = [&](const auto& body, Tail& waiting, size_t first, size_t end) __attribute__((always_inline)) {
    size_t k = first;
    if constexpr (kWidth == 8) {
      for (; k + kHalf < end; k += kWidth) body(whole(k), lane < simd::splat<F>(float(end - k)));
      if (k >= end) return;
      if (waiting.count == 0) {
        waiting = {k, end - k};
        return;
      }
      // Lanes 0..3 from the waiting tail, 4..7 from this one.
      const size_t a = waiting.at, b = k;
      body(
          [&](const std::vector<float>& v) __attribute__((always_inline)) {
            typename simd::Lanes<int(kHalf)>::F lo, hi;
            std::memcpy(&lo, v.data() + a, sizeof lo);
            std::memcpy(&hi, v.data() + b, sizeof hi);
            return F(__builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7));
          },
          ((half_lane < simd::splat<F>(float(waiting.count))) & ~upper) |
              ((half_lane < simd::splat<F>(float(end - k))) & upper));
      waiting.count = 0;
    } else {
      for (; k < end; k += kWidth) body(whole(k), lane < simd::splat<F>(float(end - k)));
    }
  };
  auto flush = [&](const auto& body, const Tail& waiting) __attribute__((always_inline)) {
    if (waiting.count) body(whole(waiting.at), lane < simd::splat<F>(float(waiting.count)));
  };
  Tail row_tail, entry_tail;
  auto row_taps = [&](int face, int row, int i0, int i1) __attribute__((always_inline)) {
    const size_t row_base = (size_t(face) * size_t(m) + size_t(row)) * size_t(m);
    feed(group, row_tail, row_base + size_t(i0), row_base + size_t(i1) + 1);
    if (!kEnergy || src.sub_start.empty()) return;
    // Split texels in the span: their entries, one run in column order.
    const uint32_t first = src.sub_start[row_base + size_t(i0)], end = src.sub_start[row_base + size_t(i1) + 1];
    if (first != end) feed(sub_group, entry_tail, first, end);
  };
  for_each_cap_row(m, glm::dvec3(r), cap.bounds, row_taps);
  flush(group, row_tail);
  flush(sub_group, entry_tail);
  if constexpr (!kEnergy) return glm::dvec3(weight, 0.0, 0.0);
  glm::dvec3 out(0.0);
  for (int l = 0; l < kWidth; ++l) out += glm::dvec3(dr[l], dg[l], db[l]);
  for (int l = 0; l < kWidth; ++l) out += glm::dvec3(ar[l], ag[l], ab[l]);
  return out;
}

// The tap loop is compiled twice on x86-64: 8 lanes with fused multiply-adds
// for AVX2+FMA machines, chosen at run time, and 4 (SSE2) otherwise. Lane
// groups fix the order of the sums, so a chain depends on which of the two
// a machine runs (never on the thread count).
template <int kWidth, TapSum kSum>
GLINT_INLINE glm::dvec3 cap_taps_of(const CentroidLevel& src, const glm::vec3& r, const TapCap& cap) {
  if (cap.phong)
    return cap.series ? cap_taps<true, true, kWidth, kSum>(src, r, cap) : cap_taps<true, false, kWidth, kSum>(src, r, cap);
  return cap.series ? cap_taps<false, true, kWidth, kSum>(src, r, cap) : cap_taps<false, false, kWidth, kSum>(src, r, cap);
}
template <TapSum kSum>
glm::dvec3 cap_taps_4(const CentroidLevel& src, const glm::vec3& r, const TapCap& cap) {
  return cap_taps_of<4, kSum>(src, r, cap);
}
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
template <TapSum kSum>
__attribute__((target("avx2,fma"))) glm::dvec3 cap_taps_8(const CentroidLevel& src, const glm::vec3& r,
                                                      const TapCap& cap) {
  return cap_taps_of<8, kSum>(src, r, cap);
}
template <TapSum kSum>
glm::dvec3 cap_taps_any(const CentroidLevel& src, const glm::vec3& r, const TapCap& cap, TapLanes lanes) {
  static const bool avx2_fma = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return avx2_fma && lanes == TapLanes::widest ? cap_taps_8<kSum>(src, r, cap) : cap_taps_4<kSum>(src, r, cap);
}
#else
template <TapSum kSum>
glm::dvec3 cap_taps_any(const CentroidLevel& src, const glm::vec3& r, const TapCap& cap, TapLanes) {
  return cap_taps_4<kSum>(src, r, cap);
}
#endif

// Records a lobe of width sigma reading pyramid level p: narrowest[p] is the
// narrowest such lobe (0: none), which build_pyramid sizes lights' blocks by.
void note_reader(std::vector<double>& narrowest, int p, double sigma) {
  double& w = narrowest[size_t(p)];
  w = w > 0.0 ? std::min(w, sigma) : sigma;
}

// The coarsest pyramid level (face max(1, n0 >> p)) whose centre texels,
// 2/size radians wide, are at most `sigma / quality`.
int pyramid_level_for(int n0, double sigma, double quality) {
  int p = 0;
  while ((n0 >> (p + 1)) >= 1 && 2.0 / double(n0 >> (p + 1)) <= sigma / quality) ++p;
  return p;
}

// One sum of the tap loop at direction `d` (any length).
template <TapSum kSum>
glm::dvec3 lobe_taps(const CentroidLevel& src, const TapCap& cap, const glm::dvec3& d,
                     TapLanes lanes = TapLanes::widest) {
  return cap_taps_any<kSum>(src, glm::vec3(glm::normalize(d)), cap, lanes);
}

// The energy over the normaliser or, for a lobe narrower than its nearest
// texel (no tap in its cut-off cone), that texel.
glm::dvec3 normalised(const CentroidLevel& src, const glm::dvec3& energy, double weight, const glm::dvec3& d) {
  if (weight > 0.0) return energy / weight;
  const int m = src.n;
  const cube::FaceCoord c = cube::face_coord(d);
  const size_t k = (size_t(c.face) * size_t(m) + size_t(std::min(m - 1, int(c.t * m)))) * size_t(m) +
                   size_t(std::min(m - 1, int(c.s * m)));
  return src.total_energy(k) / double(src.omega[k]);
}

// The convolution with a (non-mirror) lobe at direction `d` (any length)
// over one pyramid level: what fast_point_values gives a query.
glm::dvec3 convolve_at(const CentroidLevel& src, const Lobe& lobe, const glm::dvec3& d, TapLanes lanes) {
  const TapCap cap = tap_cap(src, lobe);
  return normalised(src, lobe_taps<TapSum::energy>(src, cap, d, lanes), lobe_taps<TapSum::weight>(src, cap, d, lanes).x,
                    d);
}

// The normalisers of an n² output level's texel centres. They depend on
// geometry alone, and the cube's symmetries map texels onto texels, pyramid
// and output alike: every face is +X turned or mirrored, and a face is
// symmetric under its 8 flips and swaps. So one octant of +X is computed
// (a ≤ b < ⌈n/2⌉) and read through normaliser_index. A mirrored texel's
// float dot products round differently, so its normaliser and the energy
// pass's weights may differ by ~1e-5 relative: a constant environment stays
// constant to that.
std::vector<double> level_normalisers(const CentroidLevel& src, const TapCap& cap, int n, int threads) {
  const int h = (n + 1) / 2;
  std::vector<double> out(size_t(h) * size_t(h), 0.0);
  parallel_for(size_t(h), threads, [&](size_t b) {
    for (size_t a = 0; a <= b; ++a)
      out[b * size_t(h) + a] =
          lobe_taps<TapSum::weight>(src, cap, cube::texel_direction(cube::pos_x, n, int(a), int(b))).x;
  });
  return out;
}
size_t normaliser_index(int n, int i, int j) {
  int a = std::min(i, n - 1 - i), b = std::min(j, n - 1 - j);
  if (a > b) std::swap(a, b);
  return size_t(b) * size_t((n + 1) / 2) + size_t(a);
}

// How finely one level samples: its pyramid texels are at most σ/pyramid wide.
struct LevelPlan {
  double pyramid = 1.0;
};

// Relative work of one level: texels × taps per texel.
double level_cost(int n0, int n, const Lobe& lobe, const LevelPlan& plan) {
  const double sigma = lobe.width();
  const int m = cube::level_size(n0, pyramid_level_for(n0, sigma, plan.pyramid));
  const double theta = std::acos(std::max(-1.0, lobe.cutoff_cos(kFastCutoff)));
  const double cap = std::min(4.0 * M_PI, 2.0 * M_PI * (1.0 - std::cos(theta)));
  const double taps = cap / (4.0 * M_PI) * 6.0 * m * m;
  return 6.0 * double(n) * double(n) * std::max(1.0, taps);
}

// Per-level plans: `quality` sets the base (pyramid σ/quality). Levels with
// few texels are then refined by a finer pyramid (up to 4×) while each costs
// at most as much as level 1: coarse levels have wide texels
// next to sharp lobes, and there accuracy is cheap. The plan depends only on
// sizes and exponents, never on threads. n0 is the pyramid base's face, and
// chain level ℓ has the face of its level ℓ + shift.
std::vector<LevelPlan> level_plans(int n0, int shift, int levels, const FilterOptions& o, double quality) {
  const LevelPlan base{quality};
  std::vector<LevelPlan> plans(size_t(levels), base);
  if (levels < 2) return plans;
  const double budget = level_cost(n0, cube::level_size(n0, 1 + shift), level_lobe(1, levels, o), base);
  for (int l = 2; l < levels; ++l) {
    const Lobe lobe = level_lobe(l, levels, o);
    if (lobe.is_mirror()) continue;
    const int n = cube::level_size(n0, l + shift);
    LevelPlan& p = plans[size_t(l)];
    for (LevelPlan finer{2.0 * p.pyramid}; finer.pyramid <= 4.0 * base.pyramid && level_cost(n0, n, lobe, finer) <= budget;
         finer.pyramid *= 2.0)
      p = finer;
  }
  return plans;
}

}  // namespace

cube::Chain filter_fast(const cube::Level& level0, int levels, const FilterOptions& o) {
  const double quality = o.quality > 0 ? o.quality : default_quality(Method::fast);
  // The pyramid starts at the detail cube when there is one: level ℓ of the
  // chain is pyramid level ℓ + shift.
  const cube::Level& base = filter_source(level0, o);
  const int n0 = base.size;
  int shift = 0;
  while ((level0.size << shift) < n0) ++shift;
  const std::vector<LevelPlan> plans = level_plans(n0, shift, levels, o, quality);
  // The pyramid level each output level reads (the mirror: its own, whose
  // texels are the footprint averages of level 0), built once up front.
  std::vector<int> source(size_t(levels), 0);
  std::vector<double> narrowest(size_t(cube::max_levels(n0)), 0.0);
  for (int l = 1; l < levels; ++l) {
    if (!o.filters(l)) continue;
    const Lobe lobe = level_lobe(l, levels, o);
    source[size_t(l)] =
        lobe.is_mirror() ? l + shift : pyramid_level_for(n0, lobe.width(), plans[size_t(l)].pyramid);
    note_reader(narrowest, source[size_t(l)], lobe.is_mirror() ? 2.0 / n0 : lobe.width());
  }
  const std::vector<CentroidLevel> pyramid = build_pyramid(base, narrowest, o.threads);
  std::vector<TapCap> caps(static_cast<size_t>(levels));
  std::vector<std::vector<double>> normalisers(static_cast<size_t>(levels));
  for (int l = 1; l < levels; ++l) {
    const Lobe lobe = level_lobe(l, levels, o);
    if (!o.filters(l) || lobe.is_mirror()) continue;
    const CentroidLevel& src = pyramid[size_t(source[size_t(l)])];
    caps[size_t(l)] = tap_cap(src, lobe);
    normalisers[size_t(l)] = level_normalisers(src, caps[size_t(l)], cube::level_size(level0.size, l), o.threads);
    energy_tables(src, caps[size_t(l)]);
  }
  return filter_per_texel(level0, levels, o, [&](const Lobe& lobe, int l, int n, int f, int i, int j) -> glm::dvec3 {
    const CentroidLevel& src = pyramid[size_t(source[size_t(l)])];
    if (lobe.is_mirror()) {
      const size_t k = (size_t(f) * size_t(n) + size_t(j)) * size_t(n) + size_t(i);
      return src.total_energy(k) / double(src.omega[k]);
    }
    const glm::dvec3 d = cube::texel_direction(f, n, i, j);
    return normalised(src, lobe_taps<TapSum::energy>(src, caps[size_t(l)], d),
                      normalisers[size_t(l)][normaliser_index(n, i, j)], d);
  });
}

std::vector<glm::dvec3> fast_point_values(const cube::Level& level0, const std::vector<PointQuery>& queries,
                                          double quality, int threads, TapLanes lanes) {
  const int n0 = level0.size;
  std::vector<double> narrowest(size_t(cube::max_levels(n0)), 0.0);
  auto source_of = [&](const Lobe& lobe) {
    return pyramid_level_for(n0, lobe.width(), quality);
  };
  for (const PointQuery& q : queries)
    if (!q.lobe.is_mirror()) note_reader(narrowest, source_of(q.lobe), q.lobe.width());
  const std::vector<CentroidLevel> pyramid = build_pyramid(level0, narrowest, threads);
  std::vector<glm::dvec3> out(queries.size());
  constexpr size_t kBlock = 256;
  parallel_for((queries.size() + kBlock - 1) / kBlock, threads, [&](size_t b) {
    for (size_t k = b * kBlock; k < std::min(queries.size(), (b + 1) * kBlock); ++k) {
      const PointQuery& q = queries[k];
      const glm::dvec3 r = glm::normalize(q.direction);
      if (q.lobe.is_mirror()) {
        out[k] = glm::dvec3(cube::sample_bilinear(level0, r));
        continue;
      }
      out[k] = convolve_at(pyramid[size_t(source_of(q.lobe))], q.lobe, q.direction, lanes);
    }
  });
  return out;
}

}  // namespace glint::bake
