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
// centroid, so a constant environment stays constant exactly.
//
// Second-order corrections keep the error down at that coarseness: a coarse
// texel whose energy spreads s² (angle², about its centroid) is the lobe
// box-averaged over that spread, i.e. the lobe broadened to variance σ² + s²
// with its mass kept; and an output footprint integrated with k×k
// sub-directions of spacing d is, per sub-direction, the lobe broadened by
// d²/12.
#include <cmath>
#include <memory>
#include <mutex>

#include <glm/geometric.hpp>

#include "cap.hpp"
#include "filter_common.hpp"

namespace glint::bake {
namespace {

// One pyramid level as structure-of-arrays, index (f·n + j)·n + i.
struct CentroidLevel {
  int n = 0;
  std::vector<glm::vec3> energy;    // Σ ω·L over the covered level-0 texels
  std::vector<float> omega;         // Σ ω
  std::vector<glm::vec3> centroid;  // luminance-weighted mean direction (unit)
  std::vector<glm::vec3> centre;    // solid-angle-weighted mean direction (unit)
  std::vector<float> spread;        // luminance-weighted mean angle² about centroid
  std::vector<float> centre_spread; // solid-angle-weighted mean angle² about centre
};

CentroidLevel build_level(const cube::Level& level0, int n) {
  const int n0 = level0.size;
  const size_t count = size_t(6) * size_t(n) * size_t(n);
  std::vector<glm::dvec3> e(count, glm::dvec3(0.0)), y(count, glm::dvec3(0.0)), g(count, glm::dvec3(0.0));
  std::vector<double> om(count, 0.0);
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n0; ++j)
      for (int i = 0; i < n0; ++i) {
        const size_t k = (size_t(f) * size_t(n) + size_t(j * n / n0)) * size_t(n) + size_t(i * n / n0);
        const double w = cube::texel_solid_angle(n0, i, j);
        const glm::dvec3 d = glm::normalize(cube::texel_direction(f, n0, i, j));
        const glm::dvec3 v(level0.at(f, i, j));
        const double lum = 0.2126 * v.x + 0.7152 * v.y + 0.0722 * v.z;
        e[k] += w * v;
        om[k] += w;
        y[k] += w * lum * d;
        g[k] += w * d;
      }
  CentroidLevel lv;
  lv.n = n;
  lv.energy.resize(count);
  lv.omega.resize(count);
  lv.centroid.resize(count);
  lv.centre.resize(count);
  lv.spread.assign(count, 0.0f);
  lv.centre_spread.assign(count, 0.0f);
  std::vector<double> lum_sum(count, 0.0);
  for (size_t k = 0; k < count; ++k) {
    lv.energy[k] = glm::vec3(e[k]);
    lv.omega[k] = float(om[k]);
    lv.centre[k] = glm::vec3(glm::normalize(g[k]));
    // A black texel has no luminance centroid; its energy is zero anyway.
    lv.centroid[k] = glm::length(y[k]) > 0.0 ? glm::vec3(glm::normalize(y[k])) : lv.centre[k];
  }
  if (n == n0) return lv;  // level-0 texels are points: no spread
  // Second pass: spreads about the centroids, 2(1 − cos) ≈ angle².
  std::fill(om.begin(), om.end(), 0.0);
  std::vector<double> sp(count, 0.0), csp(count, 0.0);
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n0; ++j)
      for (int i = 0; i < n0; ++i) {
        const size_t k = (size_t(f) * size_t(n) + size_t(j * n / n0)) * size_t(n) + size_t(i * n / n0);
        const double w = cube::texel_solid_angle(n0, i, j);
        const glm::dvec3 d = glm::normalize(cube::texel_direction(f, n0, i, j));
        const glm::dvec3 v(level0.at(f, i, j));
        const double lum = 0.2126 * v.x + 0.7152 * v.y + 0.0722 * v.z;
        sp[k] += w * lum * 2.0 * (1.0 - glm::dot(d, glm::dvec3(lv.centroid[k])));
        lum_sum[k] += w * lum;
        csp[k] += w * 2.0 * (1.0 - glm::dot(d, glm::dvec3(lv.centre[k])));
        om[k] += w;
      }
  for (size_t k = 0; k < count; ++k) {
    lv.centre_spread[k] = float(csp[k] / om[k]);
    // Equal to centre_spread for uniform content, so the furnace stays exact.
    lv.spread[k] = lum_sum[k] > 0.0 ? float(sp[k] / lum_sum[k]) : lv.centre_spread[k];
  }
  return lv;
}

// The coarsest pyramid level (face max(1, n0 >> p)) whose centre texels,
// 2/size radians wide, are at most `sigma / quality`.
int pyramid_level_for(int n0, double sigma, double quality) {
  int p = 0;
  while ((n0 >> (p + 1)) >= 1 && 2.0 / double(n0 >> (p + 1)) <= sigma / quality) ++p;
  return p;
}

// The cut-off: bright lights are thousands of times the mean in real maps, so
// the tails matter well below cone's default 1e-4.
constexpr double kFastCutoff = 1e-6;

// How finely one level samples: its pyramid texels are at most σ/pyramid
// wide, and its footprint sub-directions at most σ/footprint apart.
struct LevelPlan {
  double pyramid = 1.0, footprint = 2.0;
};

// Relative work of one level: sub-directions × taps per sub-direction.
double level_cost(int n0, int n, const Lobe& lobe, const LevelPlan& plan) {
  const double sigma = 1.0 / std::sqrt(lobe.phong_equivalent());
  const int m = cube::level_size(n0, pyramid_level_for(n0, sigma, plan.pyramid));
  const int ks = footprint_subdivisions(lobe, n, plan.footprint);
  const double theta = std::acos(std::max(-1.0, lobe.cutoff_cos(kFastCutoff)));
  const double cap = std::min(4.0 * M_PI, 2.0 * M_PI * (1.0 - std::cos(theta)));
  const double taps = cap / (4.0 * M_PI) * 6.0 * m * m;
  return 6.0 * double(n * ks) * double(n * ks) * std::max(1.0, taps);
}

// Per-level plans: `quality` sets the base (pyramid σ/quality, footprint
// σ/(2·quality)). Levels with few texels are then refined, greedily by the
// cheaper of a finer pyramid or a denser footprint (each up to 4×), while
// each costs at most half of level 1: coarse levels have wide texels
// next to sharp lobes, and there accuracy is cheap. The plan depends only on
// sizes and exponents, never on threads.
std::vector<LevelPlan> level_plans(int n0, int levels, const FilterOptions& o, double quality) {
  const LevelPlan base{quality, 2.0 * quality};
  std::vector<LevelPlan> plans(size_t(levels), base);
  if (levels < 2) return plans;
  const double budget = level_cost(n0, cube::level_size(n0, 1), level_lobe(1, levels, o), base) / 2.0;
  for (int l = 2; l < levels; ++l) {
    const Lobe lobe = level_lobe(l, levels, o);
    if (lobe.is_mirror()) continue;
    const int n = cube::level_size(n0, l);
    LevelPlan& p = plans[size_t(l)];
    for (;;) {
      LevelPlan finer = p, denser = p;
      finer.pyramid *= 2.0;
      denser.footprint *= 2.0;
      const bool can_finer = finer.pyramid <= 4.0 * base.pyramid, can_denser = denser.footprint <= 4.0 * base.footprint;
      const double c_finer = can_finer ? level_cost(n0, n, lobe, finer) : INFINITY;
      const double c_denser = can_denser ? level_cost(n0, n, lobe, denser) : INFINITY;
      const double best = std::min(c_finer, c_denser);
      if (!(best <= budget)) break;
      p = c_finer <= c_denser ? finer : denser;
    }
  }
  return plans;
}

}  // namespace

cube::Chain filter_fast(const cube::Level& level0, int levels, const FilterOptions& o) {
  const double quality = o.quality > 0 ? o.quality : default_quality(Method::fast);
  const std::vector<LevelPlan> plans = level_plans(level0.size, levels, o, quality);
  const int n0 = level0.size;
  // Pyramid levels are built on first use, once, by whichever worker needs
  // them first (the result does not depend on which).
  std::vector<std::unique_ptr<CentroidLevel>> pyramid(size_t(cube::max_levels(n0)));
  std::vector<std::once_flag> built(pyramid.size());
  auto level = [&](int p) -> const CentroidLevel& {
    std::call_once(built[size_t(p)], [&] {
      pyramid[size_t(p)] = std::make_unique<CentroidLevel>(build_level(level0, cube::level_size(n0, p)));
    });
    return *pyramid[size_t(p)];
  };
  return filter_per_texel(level0, levels, o, [&](const Lobe& lobe, int n, int f, int i, int j) -> glm::dvec3 {
    if (lobe.is_mirror()) {
      // The footprint average of level 0: exactly the pyramid texel below.
      const CentroidLevel& lv = level(cube::max_levels(n0) - cube::max_levels(n));
      const size_t k = (size_t(f) * size_t(n) + size_t(j)) * size_t(n) + size_t(i);
      return glm::dvec3(lv.energy[k]) / double(lv.omega[k]);
    }
    const LevelPlan& plan = plans[size_t(cube::max_levels(n0) - cube::max_levels(n))];
    const double var = 1.0 / lobe.phong_equivalent();
    const double sigma = std::sqrt(var);
    const CentroidLevel& src = level(pyramid_level_for(n0, sigma, plan.pyramid));
    const int m = src.n;
    // Sub-directions a fraction of the lobe's width apart integrate the output
    // texel's footprint (only wide texels of small levels need them).
    const int ks = footprint_subdivisions(lobe, n, plan.footprint);
    // In log form the weight is e·g(c): phong g = log c, e = 1/var;
    // blinn g = log((1 + c)/2), e = 2/var (n/2 with n = 4/var).
    const bool phong = lobe.kind == LobeKind::phong;
    const double kappa = phong ? 1.0 : 2.0;
    // The cut-off of the widest lobe any tap uses (spreads only widen it).
    const double c0 = lobe.cutoff_cos(kFastCutoff);
    glm::dvec3 texel(0.0);
    double texel_w = 0.0;
    for (int sj = 0; sj < ks; ++sj)
      for (int si = 0; si < ks; ++si) {
        const glm::dvec3 raw = cube::direction(f, (i + (si + 0.5) / ks) / n, (j + (sj + 0.5) / ks) / n);
        const glm::vec3 r(glm::normalize(raw));
        const double w = 1.0 / std::pow(glm::dot(raw, raw), 1.5);  // solid angle on the face plane
        // Angular sub-spacing here: 2/(n·ks) on the plane, times |d|^-3/2.
        const double d = 2.0 / (n * ks) * std::sqrt(std::sqrt(w));
        const float base_var = float(var + d * d / 12.0);
        glm::dvec3 sum(0.0);
        double wsum = 0.0;
        auto weight = [&](float c, float spread) {
          const float e = float(kappa) / (base_var + spread);
          const float g = phong ? std::log(c) : std::log(0.5f * (1.0f + c));
          return e * std::exp(e * g);  // e: the broadened lobe keeps its mass
        };
        for_each_cap_row(m, glm::dvec3(r), c0, [&](int face, int row, int i0, int i1) {
          const size_t base = (size_t(face) * size_t(m) + size_t(row)) * size_t(m);
          for (size_t k = base + size_t(i0); k <= base + size_t(i1); ++k) {
            const float ce = glm::dot(r, src.centroid[k]), cg = glm::dot(r, src.centre[k]);
            if (ce >= c0) sum += double(weight(ce, src.spread[k])) * glm::dvec3(src.energy[k]);
            if (cg >= c0) wsum += double(weight(cg, src.centre_spread[k])) * double(src.omega[k]);
          }
        });
        if (wsum > 0.0) {
          texel += w * sum / wsum;
        } else {  // a lobe narrower than its nearest texel: that texel
          const cube::FaceCoord c = cube::face_coord(raw);
          const size_t k = (size_t(c.face) * size_t(m) + size_t(std::min(m - 1, int(c.t * m)))) * size_t(m) +
                           size_t(std::min(m - 1, int(c.s * m)));
          texel += w * glm::dvec3(src.energy[k]) / double(src.omega[k]);
        }
        texel_w += w;
      }
    return texel / texel_w;
  });
}

}  // namespace glint::bake
