// `exact`: every output texel integrates the filtered environment over its
// own footprint, against every level-0 texel, in double precision.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

#include <glm/geometric.hpp>

#include "filter_common.hpp"
#include "glint/baker/filter.hpp"
#include "glint/base/thread_pool.hpp"

namespace glint::bake {
namespace {

struct SourceTexels {
  std::vector<glm::dvec3> dirs, values;
  std::vector<double> omega;
  explicit SourceTexels(const cube::Level& level0) {
    const int n0 = level0.size;
    const std::vector<double> solid_angle = cube::face_solid_angles(n0);
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < n0; ++j)
        for (int i = 0; i < n0; ++i) {
          dirs.push_back(glm::normalize(cube::texel_direction(f, n0, i, j)));
          omega.push_back(solid_angle[size_t(j) * size_t(n0) + size_t(i)]);
          values.push_back(glm::dvec3(level0.at(f, i, j)));
        }
  }
};

// The lobe-weighted mean of the source around unit direction r. Weights are
// taken relative to the best-aligned texel, exp(log w − log w_best), so huge
// (even infinite) exponents never underflow to an all-zero kernel: the
// nearest texel always keeps weight 1.
glm::dvec3 lobe_mean(const SourceTexels& src, const Lobe& lobe, const glm::dvec3& r) {
  double best = -1.0;
  for (const auto& d : src.dirs) best = std::max(best, glm::dot(r, d));
  const double log_best = lobe.log_weight(best);
  glm::dvec3 sum(0.0);
  double wsum = 0.0;
  for (size_t s = 0; s < src.dirs.size(); ++s) {
    const double c = glm::dot(r, src.dirs[s]);
    double w;
    if (lobe.is_mirror()) w = c >= best ? 1.0 : 0.0;
    else {
      const double lw = lobe.log_weight(c);
      if (lw == -INFINITY) continue;
      w = std::exp(lw - log_best);
    }
    w *= src.omega[s];
    sum += w * src.values[s];
    wsum += w;
  }
  return sum / wsum;
}

glm::dvec3 exact_value(const SourceTexels& src, const Lobe& lobe, int n, int f, int i, int j) {
  const int k = footprint_subdivisions(lobe, n, 16.0);
  glm::dvec3 texel(0.0);
  double texel_w = 0.0;
  for (int sj = 0; sj < k; ++sj)
    for (int si = 0; si < k; ++si) {
      const glm::dvec3 raw = cube::direction(f, (i + (si + 0.5) / k) / n, (j + (sj + 0.5) / k) / n);
      const double w = 1.0 / std::pow(glm::dot(raw, raw), 1.5);  // solid angle on the face plane
      texel += w * lobe_mean(src, lobe, glm::normalize(raw));
      texel_w += w;
    }
  return texel / texel_w;
}

}  // namespace

cube::Chain filter_exact(const cube::Level& level0, int levels, const FilterOptions& o) {
  const SourceTexels src(level0);
  return filter_per_texel(level0, levels, o, [&](const Lobe& lobe, int, int n, int f, int i, int j) {
    return exact_value(src, lobe, n, f, i, j);
  });
}

std::vector<glm::dvec3> exact_texels(const cube::Level& level0, int levels, const std::vector<TexelRef>& texels,
                                     const FilterOptions& o) {
  const SourceTexels src(level0);
  std::vector<glm::dvec3> out(texels.size());
  parallel_for(texels.size(), o.threads, [&](size_t k) {
    const TexelRef& t = texels[k];
    out[k] = t.level == 0 ? glm::dvec3(level0.at(t.face, t.i, t.j))
                          : exact_value(src, level_lobe(t.level, levels, o), cube::level_size(level0.size, t.level),
                                        t.face, t.i, t.j);
  });
  return out;
}

}  // namespace glint::bake
