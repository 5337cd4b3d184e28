// `fit`: texels chosen so that the shader's seamless trilinear lookups best
// reproduce the convolution (glint/baker/fit.hpp, docs/baking.md "fit").
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include <glm/geometric.hpp>

#include "filter_common.hpp"
#include "glint/baker/end_to_end.hpp"
#include "glint/baker/fit.hpp"
#include "glint/base/thread_pool.hpp"
#include "splitmix.hpp"

namespace glint::bake {
namespace {

// Rows or columns per parallel task: enough work to amortise a task.
constexpr size_t kBlock = 2048;

void parallel_blocks(size_t n, int threads, const std::function<void(size_t, size_t)>& fn) {
  parallel_for((n + kBlock - 1) / kBlock, threads, [&](size_t b) { fn(b * kBlock, std::min(n, (b + 1) * kBlock)); });
}

// The exponent at fractional level `lod`: the level's own at an integer lod,
// else the one the gloss that the shader maps to `lod` means (what the
// end-to-end truth convolves with).
double lod_exponent(const Layout& layout, double lod, const FilterOptions& o) {
  const double whole = std::round(lod);
  if (std::abs(lod - whole) < 1e-12 && whole >= 0 && whole < layout.levels()) return layout.exponents[size_t(whole)];
  return gloss_exponent(layout.lod.gloss(lod), o);
}

// Componentwise sums in index order (deterministic whatever the threads).
glm::dvec3 dot3(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  glm::dvec3 s(0.0);
  for (size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

void multiply(const FitSystem& s, const std::vector<glm::dvec3>& x, std::vector<glm::dvec3>& out, int threads) {
  out.assign(s.rows(), glm::dvec3(0.0));
  parallel_blocks(s.rows(), threads, [&](size_t r0, size_t r1) {
    for (size_t r = r0; r < r1; ++r) {
      glm::dvec3 v(0.0);
      for (uint32_t k = s.row_start[r]; k < s.row_start[r + 1]; ++k) v += s.row_val[k] * x[s.row_col[k]];
      out[r] = v;
    }
  });
}

void multiply_transposed(const FitSystem& s, const std::vector<glm::dvec3>& r, std::vector<glm::dvec3>& out,
                         int threads) {
  out.assign(s.unknowns, glm::dvec3(0.0));
  parallel_blocks(s.unknowns, threads, [&](size_t c0, size_t c1) {
    for (size_t c = c0; c < c1; ++c) {
      glm::dvec3 v(0.0);
      for (uint32_t k = s.col_start[c]; k < s.col_start[c + 1]; ++k) v += s.col_val[k] * r[s.col_row[k]];
      out[c] = v;
    }
  });
}

void residual(const FitSystem& s, const std::vector<glm::dvec3>& x, std::vector<glm::dvec3>& r, int threads) {
  multiply(s, x, r, threads);
  for (size_t k = 0; k < r.size(); ++k) r[k] = s.rhs[k] - r[k];
}

double total(const glm::dvec3& v) { return v.x + v.y + v.z; }

// The directions of a level's `count` brightest texels by luminance.
std::vector<glm::dvec3> brightest_directions(const cube::Level& level, size_t count) {
  const size_t n = size_t(level.size), per_face = n * n;
  std::vector<glm::dvec3> out;
  for (size_t k : brightest(6 * per_face, count, [&](size_t k) {
         return luminance(glm::dvec3(glm::vec3(level.faces[k / per_face][k % per_face])));
       }))
    out.push_back(glm::normalize(cube::texel_direction(int(k / per_face), level.size, int(k % per_face % n), int(k % per_face / n))));
  return out;
}

}  // namespace

std::vector<FitSample> fit_samples(const cube::Level& level0, int levels, const FilterOptions& o) {
  std::vector<FitSample> out;
  if (levels < 2) return out;
  const Layout layout = chain_layout(o, levels);
  const double steps = std::max(1.0, std::round(o.quality > 0 ? o.quality : kFitDefaultSteps));
  // Gloss 0 is the widest lobe a material asks for; lods past it are never read.
  const double lod_max = layout.level(0.0);
  const int n0 = level0.size;
  // From lod 1: the blends of the mirror with level 1 are not fitted. Level 0
  // stays the input, and fitting level 1 to those blends too did not move
  // the [.9, 1) band on sky.exr at 128² while costing a third of the samples.
  for (int k = int(steps); k / steps <= lod_max + 1e-12; ++k) {
    const double lod = k / steps;
    // The gloss interval this lod stands for (uniform gloss, as materials and
    // the end-to-end lookups draw it).
    const double lo = std::max(0.0, lod - 0.5 / steps), hi = std::min(lod_max, lod + 0.5 / steps);
    const double dgloss = std::abs(layout.lod.gloss(lo) - layout.lod.gloss(hi));
    // Directions on a sub-grid of the finer of the two levels blended (level
    // 1 for the blends with the mirror, which stays the input).
    const int base = std::clamp(int(std::floor(lod)), 1, levels - 1);
    const int g = kFitSubgrid * cube::level_size(n0, base);
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < g; ++j)
        for (int i = 0; i < g; ++i)
          out.push_back({glm::normalize(cube::texel_direction(f, g, i, j)), lod,
                         cube::texel_solid_angle(g, i, j) * dgloss, glm::dvec3(0.0)});
  }
  // Near the brightest texels, the same lods; each lod's set weighs
  // kFitPeakShare of its sub-grid (4π times its gloss interval), which
  // balance_fit_weights keeps.
  const std::vector<glm::dvec3> peaks = brightest_directions(level0, size_t(kFitPeakTexels));
  const size_t grid = out.size();
  SplitMix64 r{0x6c696768u};
  const double cap = kFitPeakDegrees * std::numbers::pi / 180.0;
  for (size_t s = 0; s < grid && !peaks.empty(); ++s) {
    if (s > 0 && out[s].lod == out[s - 1].lod) continue;
    double lod_weight = 0.0;
    for (size_t t = s; t < grid && out[t].lod == out[s].lod; ++t) lod_weight += out[t].weight;
    for (int k = 0; k < kFitPeakDirections; ++k) {
      const glm::dvec3& axis = peaks[size_t(k) % peaks.size()];
      out.push_back({direction_in_cap(r, axis, cap), out[s].lod, kFitPeakShare * lod_weight / kFitPeakDirections,
                     glm::dvec3(0.0), true});
    }
  }
  std::vector<glm::dvec3> directions(out.size());
  std::vector<Lobe> lobes(out.size());
  for (size_t s = 0; s < out.size(); ++s) {
    directions[s] = out[s].direction;
    lobes[s] = Lobe{o.lobe, lod_exponent(layout, out[s].lod, o)};
  }
  const std::vector<glm::dvec3> y = fit_targets(level0, directions, lobes, o);
  for (size_t s = 0; s < out.size(); ++s) out[s].target = y[s];
  return out;
}

std::vector<glm::dvec3> fit_targets(const cube::Level& level0, const std::vector<glm::dvec3>& directions,
                                    const std::vector<Lobe>& lobes, const FilterOptions& o) {
  // A level-0 texel at a face centre is 2/S radians wide.
  const double texel = 2.0 / level0.size;
  auto from_source = [&](const Lobe& l) {
    return o.source_convolution && !l.is_mirror() && l.width() < kFitSourceTexels * texel;
  };
  std::vector<glm::dvec3> out(directions.size());
  std::vector<size_t> sharp, wide;
  for (size_t k = 0; k < directions.size(); ++k) (from_source(lobes[k]) ? sharp : wide).push_back(k);
  parallel_blocks(sharp.size(), o.threads, [&](size_t a, size_t b) {
    for (size_t k = a; k < b; ++k) out[sharp[k]] = o.source_convolution(directions[sharp[k]], lobes[sharp[k]]);
  });
  std::vector<PointQuery> queries;
  queries.reserve(wide.size());
  for (size_t k : wide) queries.push_back({directions[k], lobes[k]});
  const std::vector<glm::dvec3> values = fast_point_values(level0, queries, kFitPyramidQuality, o.threads);
  for (size_t k = 0; k < wide.size(); ++k) out[wide[k]] = values[k];
  return out;
}

void balance_fit_weights(std::vector<FitSample>& samples, const cube::Chain& start, int threads) {
  std::vector<double> err(samples.size());
  parallel_blocks(samples.size(), threads, [&](size_t s0, size_t s1) {
    for (size_t s = s0; s < s1; ++s) {
      const glm::dvec3 d = glm::dvec3(cube::sample_trilinear(start, samples[s].lod, samples[s].direction)) - samples[s].target;
      err[s] = samples[s].weight * glm::dot(d, d);
    }
  });
  // Samples of one lod and set are contiguous (fit_samples).
  for (size_t a = 0; a < samples.size();) {
    size_t b = a;
    double e = 0.0, w = 0.0, y2 = 0.0;
    for (; b < samples.size() && samples[b].lod == samples[a].lod && samples[b].near_peak == samples[a].near_peak; ++b) {
      e += err[b];
      w += samples[b].weight;
      y2 += samples[b].weight * glm::dot(samples[b].target, samples[b].target);
    }
    const double floor = 1e-6 * y2;
    const double scale = std::max(e, floor) > 0.0 ? w / std::max(e, floor) : 1.0;
    for (size_t k = a; k < b; ++k) samples[k].weight *= scale;
    a = b;
  }
}

cube::Chain fit_start(const cube::Level& level0, int levels, const FilterOptions& o) {
  cube::Chain chain = cube::make_chain(level0.size, levels);
  chain.levels[0] = level0;
  std::vector<glm::dvec3> directions;
  std::vector<Lobe> lobes;
  for (int l = 1; l < levels; ++l) {
    const int n = chain.levels[size_t(l)].size;
    const Lobe lobe = level_lobe(l, levels, o);
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          directions.push_back(glm::normalize(cube::texel_direction(f, n, i, j)));
          lobes.push_back(lobe);
        }
  }
  const std::vector<glm::dvec3> y = fit_targets(level0, directions, lobes, o);
  size_t k = 0;
  for (int l = 1; l < levels; ++l)
    for (auto& face : chain.levels[size_t(l)].faces)
      for (glm::vec4& t : face) t = glm::vec4(glm::vec3(y[k++]), 1.0f);
  return chain;
}

FitSystem fit_system(const cube::Level& level0, int levels, const std::vector<FitSample>& samples) {
  FitSystem s;
  s.levels = levels;
  for (int l = 0; l < levels; ++l) {
    const int n = cube::level_size(level0.size, l);
    s.level_size.push_back(n);
    s.level_offset.push_back(s.unknowns);
    if (l > 0) s.unknowns += size_t(6) * size_t(n) * size_t(n);
  }
  s.row_start.push_back(0);
  s.rhs.reserve(samples.size());
  for (const FitSample& x : samples) {
    const cube::LevelBlend blend = cube::trilinear_levels(levels, x.lod);
    const double sw = std::sqrt(x.weight);
    glm::dvec3 y = x.target;
    auto add = [&](int l, double w) {
      const cube::BilinearTaps taps = cube::bilinear_taps(s.level_size[size_t(l)], x.direction);
      for (int k = 0; k < taps.count; ++k) {
        const cube::Tap& t = taps.taps[size_t(k)];
        if (l == 0) {
          y -= w * t.weight * glm::dvec3(level0.at(t.face, t.i, t.j));
          continue;
        }
        const size_t n = size_t(s.level_size[size_t(l)]);
        s.row_col.push_back(uint32_t(s.level_offset[size_t(l)] + (size_t(t.face) * n + size_t(t.j)) * n + size_t(t.i)));
        s.row_val.push_back(sw * w * t.weight);
      }
    };
    // As sample_trilinear: level l1 only when it is blended in.
    if (blend.f == 0.0 || blend.l1 == blend.l0) {
      add(blend.l0, 1.0);
    } else {
      add(blend.l0, 1.0 - blend.f);
      add(blend.l1, blend.f);
    }
    s.row_start.push_back(uint32_t(s.row_col.size()));
    s.rhs.push_back(sw * y);
  }
  // CSC by a counting sort: each column's entries in row order.
  s.col_start.assign(s.unknowns + 1, 0);
  for (uint32_t c : s.row_col) ++s.col_start[c + 1];
  for (size_t c = 0; c < s.unknowns; ++c) s.col_start[c + 1] += s.col_start[c];
  std::vector<uint32_t> fill(s.col_start.begin(), s.col_start.end() - 1);
  s.col_row.resize(s.row_col.size());
  s.col_val.resize(s.row_col.size());
  for (size_t r = 0; r < s.rows(); ++r)
    for (uint32_t k = s.row_start[r]; k < s.row_start[r + 1]; ++k) {
      const uint32_t at = fill[s.row_col[k]]++;
      s.col_row[at] = uint32_t(r);
      s.col_val[at] = s.row_val[k];
    }
  return s;
}

std::vector<glm::dvec3> fit_unknowns(const FitSystem& s, const cube::Chain& chain) {
  std::vector<glm::dvec3> x(s.unknowns);
  for (int l = 1; l < s.levels; ++l) {
    const size_t n = size_t(s.level_size[size_t(l)]);
    for (int f = 0; f < 6; ++f)
      for (size_t k = 0; k < n * n; ++k)
        x[s.level_offset[size_t(l)] + size_t(f) * n * n + k] = glm::dvec3(chain.levels[size_t(l)].faces[size_t(f)][k]);
  }
  return x;
}

void fit_store(const FitSystem& s, const std::vector<glm::dvec3>& x, cube::Chain& chain) {
  for (int l = 1; l < s.levels; ++l) {
    const size_t n = size_t(s.level_size[size_t(l)]);
    for (int f = 0; f < 6; ++f)
      for (size_t k = 0; k < n * n; ++k)
        chain.levels[size_t(l)].faces[size_t(f)][k] =
            glm::vec4(glm::vec3(x[s.level_offset[size_t(l)] + size_t(f) * n * n + k]), 1.0f);
  }
}

double fit_residual(const FitSystem& s, const std::vector<glm::dvec3>& x, int threads) {
  std::vector<glm::dvec3> r;
  residual(s, x, r, threads);
  return total(dot3(r, r));
}

// CGLS (conjugate gradients on AᵀA·x = Aᵀb without forming AᵀA), the three
// channels as three independent problems sharing A. Texels held at 0 are
// masked out of the gradient, so the iterates never move them.
FitSolution solve_fit(const FitSystem& s, std::vector<glm::dvec3> x0, const FitSolveOptions& so) {
  FitSolution out;
  out.x = std::move(x0);
  std::vector<glm::dvec3>& x = out.x;
  std::vector<glm::dvec3> movable(s.unknowns, glm::dvec3(1.0));  // 0 where held at 0
  std::vector<glm::dvec3> r, g, p, q;
  residual(s, x, r, so.threads);
  out.start_residual = total(dot3(r, r));
  const int passes = so.non_negative ? std::max(1, so.passes) : 1;
  for (int pass = 0; pass < passes; ++pass) {
    if (pass > 0) residual(s, x, r, so.threads);
    multiply_transposed(s, r, g, so.threads);
    for (size_t c = 0; c < g.size(); ++c) g[c] *= movable[c];
    p = g;
    glm::dvec3 gamma = dot3(g, g);
    const glm::dvec3 stop = gamma * (so.tolerance * so.tolerance);
    for (int it = 0; it < so.iterations; ++it) {
      glm::bvec3 active(gamma.x > stop.x && gamma.x > 0, gamma.y > stop.y && gamma.y > 0,
                        gamma.z > stop.z && gamma.z > 0);
      if (!active.x && !active.y && !active.z) break;
      ++out.iterations;
      multiply(s, p, q, so.threads);
      const glm::dvec3 delta = dot3(q, q);
      glm::dvec3 alpha(0.0);
      for (int c = 0; c < 3; ++c)
        if (active[c] && delta[c] > 0) alpha[c] = gamma[c] / delta[c];
      for (size_t k = 0; k < x.size(); ++k) x[k] += alpha * p[k];
      for (size_t k = 0; k < r.size(); ++k) r[k] -= alpha * q[k];
      multiply_transposed(s, r, g, so.threads);
      for (size_t c = 0; c < g.size(); ++c) g[c] *= movable[c];
      const glm::dvec3 gamma_next = dot3(g, g);
      glm::dvec3 beta(0.0);
      for (int c = 0; c < 3; ++c)
        if (active[c] && gamma[c] > 0) beta[c] = gamma_next[c] / gamma[c];
      for (size_t k = 0; k < p.size(); ++k) {
        for (int c = 0; c < 3; ++c)
          if (active[c]) p[k][c] = g[k][c] + beta[c] * p[k][c];
      }
      for (int c = 0; c < 3; ++c)
        if (active[c]) gamma[c] = gamma_next[c];
    }
    if (!so.non_negative) break;
    // Radiance is never negative: hold what went below 0 at 0, refit the rest.
    size_t held = 0;
    for (size_t k = 0; k < x.size(); ++k)
      for (int c = 0; c < 3; ++c)
        if (x[k][c] < 0.0) {
          x[k][c] = 0.0;
          movable[k][c] = 0.0;
          ++held;
        }
    out.clamped += held;
    if (held == 0) break;
  }
  residual(s, x, r, so.threads);
  out.residual = total(dot3(r, r));
  return out;
}

cube::Chain filter_fit(const cube::Level& level0, int levels, const FilterOptions& o) {
  // Every level takes part in the blends around it, so the fit ignores the
  // level mask: masked-in levels are the same as in a full chain, and
  // filter_chain then replaces the others with placeholders.
  FilterOptions all = o;
  all.level_mask.clear();
  cube::Chain chain = fit_start(level0, levels, all);
  if (levels < 2) return chain;
  std::vector<FitSample> samples = fit_samples(level0, levels, all);
  balance_fit_weights(samples, chain, o.threads);
  const FitSystem s = fit_system(level0, levels, samples);
  FitSolveOptions so;
  so.threads = o.threads;
  fit_store(s, solve_fit(s, fit_unknowns(s, chain), so).x, chain);
  return chain;
}

}  // namespace glint::bake
