// Pieces every CPU filter shares: the per-texel driver (threads, progress,
// deterministic output) and the footprint subdivision rule.
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/baker/filter.hpp"
#include "glint/base/thread_pool.hpp"

namespace glint::bake {

// Rec. 709 luminance: what "brightest" means wherever the baker ranks texels.
inline double luminance(const glm::dvec3& v) { return 0.2126 * v.x + 0.7152 * v.y + 0.0722 * v.z; }

// The indices of the `count` largest of lum(0..n−1), largest first, ties by
// index (deterministic on every platform).
template <class Lum>
std::vector<size_t> brightest(size_t n, size_t count, const Lum& lum) {
  std::vector<size_t> order(n);
  for (size_t k = 0; k < n; ++k) order[k] = k;
  const size_t top = std::min(count, n);
  std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(top), order.end(), [&](size_t a, size_t b) {
    const double la = lum(a), lb = lum(b);
    return la != lb ? la > lb : a < b;
  });
  order.resize(top);
  return order;
}

// k for a k×k subdivision of an output texel of an n² face, so that
// sub-texels are at most 1/per_width of the lobe's width 1/sqrt(e) (a lobe
// much narrower than its texel would otherwise be point-sampled and lose or
// gain energy). The mirror needs no subdivision.
inline int footprint_subdivisions(const Lobe& lobe, int n, double per_width) {
  if (lobe.is_mirror()) return 1;
  return std::clamp(int(std::ceil(per_width * std::sqrt(lobe.phong_equivalent()) / n)), 1, 24);
}

// `fast`'s convolution at single directions (no footprint): the cut-off
// cone over its centroid pyramid, each lobe reading the level whose texels
// are at most 1/quality of its width (filter_fast.cpp). About the same cost
// per query whatever the lobe; the fit's targets for wide lobes.
struct PointQuery {
  glm::dvec3 direction{0.0, 0.0, -1.0};
  Lobe lobe;
};
// Which compiled tap loop runs: the widest this CPU has (8 lanes with FMA on
// x86-64 machines with AVX2 and FMA), or the 4-lane SSE2 one every x86-64
// runs, which such machines never reach otherwise (tests compare the two).
enum class TapLanes { widest, four };
std::vector<glm::dvec3> fast_point_values(const cube::Level& level0, const std::vector<PointQuery>& queries,
                                          double quality, int threads, TapLanes lanes = TapLanes::widest);

// Runs value(lobe, level, n, f, i, j) for every texel (f, i, j) of the n²
// faces of levels 1..levels-1 on o.threads workers, a row at a time. Each texel is computed independently, so
// the chain is bit-identical for any thread count.
template <class Value>
cube::Chain filter_per_texel(const cube::Level& level0, int levels, const FilterOptions& o, const Value& value) {
  const int n0 = level0.size;
  cube::Chain chain = cube::make_chain(n0, levels);
  chain.levels[0] = level0;
  size_t total = 0;
  for (int l = 1; l < levels; ++l)
    if (o.filters(l)) total += size_t(6) * size_t(cube::level_size(n0, l)) * size_t(cube::level_size(n0, l));
  std::atomic<size_t> done{0};
  std::mutex progress_mutex;
  for (int l = 1; l < levels; ++l) {
    if (!o.filters(l)) continue;  // a placeholder: filter_chain fills it
    cube::Level& out = chain.levels[size_t(l)];
    const int n = out.size;
    const Lobe lobe = level_lobe(l, levels, o);
    // Rows, not texels, are the work items: one shared counter per row
    // instead of two per texel.
    parallel_for(size_t(6) * size_t(n), o.threads, [&](size_t row) {
      const int f = int(row / size_t(n)), j = int(row % size_t(n));
      for (int i = 0; i < n; ++i) out.at(f, i, j) = glm::vec4(glm::vec3(value(lobe, l, n, f, i, j)), 1.0f);
      if (o.progress) {
        const size_t d = done += size_t(n);
        // About every 256 texels, and at the end.
        if (d / 256 != (d - size_t(n)) / 256 || d == total) {
          std::lock_guard lock(progress_mutex);
          o.progress(d, total);
        }
      }
    });
  }
  return chain;
}

}  // namespace glint::bake
