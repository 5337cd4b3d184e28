// Layout figures (docs/baking.md "Layouts"): per map, the end-to-end error
// (baker/end_to_end.hpp) of the linear and texel layouts' floors (exact
// chains) and of a method baked in each, with texel memory and bake time,
// measured in one run.
//
//   build/bench/bench_layout [--size 128] [--lookups 4000] [--method fast|fit|...] [--texels 1]
//                            [--threads 2] [--linear-levels 0] [--min-face 2] [--quality 0]
//                            [--layout both|linear|texel] map.exr ...
// A map is a lat-long file or a built-in name (synthetic:sun-centre,
// synthetic:sun-edge, synthetic:sun-corner; baker/synthetic.hpp).
// Prints one block per map and, at the end, the worst map per layout and band.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "glint/baker/baker.hpp"
#include "glint/baker/end_to_end.hpp"

using namespace glint;
using namespace glint::bake;

namespace {
size_t texel_count(const Layout& l, int size) {
  size_t t = 0;
  for (int i = 0; i < l.levels(); ++i) t += 6 * size_t(cube::level_size(size, i)) * size_t(cube::level_size(size, i));
  return t;
}
double worst(const BandError& a, const BandError& b) { return std::max(a.rel_rmse, b.rel_rmse); }
}  // namespace

int main(int argc, char** argv) {
  int size = 128, threads = 2, linear_levels = 0;
  size_t lookups = 4000;
  double texels = kLayoutTexels;
  int min_face = kLayoutMinFace;
  std::string method = "fast", only = "both";
  double quality = 0.0;
  std::vector<std::string> maps;
  for (int i = 1; i < argc; ++i) {
    auto next = [&] { return std::string(i + 1 < argc ? argv[++i] : ""); };
    if (!std::strcmp(argv[i], "--size")) size = std::atoi(next().c_str());
    else if (!std::strcmp(argv[i], "--lookups")) lookups = size_t(std::atol(next().c_str()));
    else if (!std::strcmp(argv[i], "--method")) method = next();
    else if (!std::strcmp(argv[i], "--texels")) texels = std::atof(next().c_str());
    else if (!std::strcmp(argv[i], "--min-face")) min_face = std::atoi(next().c_str());
    else if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(next().c_str());
    else if (!std::strcmp(argv[i], "--linear-levels")) linear_levels = std::atoi(next().c_str());
    else if (!std::strcmp(argv[i], "--quality")) quality = std::atof(next().c_str());
    else if (!std::strcmp(argv[i], "--layout")) only = next();
    else maps.emplace_back(argv[i]);
  }
  const Layout layouts[2] = {linear_layout(linear_levels ? linear_levels : cube::max_levels(size), GlossMapping{}),
                             texel_layout(size, GlossMapping{}, LobeKind::phong, texels, 0, min_face)};
  for (const Layout& l : layouts) {
    fmt::print("layout {}: {} levels, {} texels, exponents", layout_name(l.kind), l.levels(), texel_count(l, size));
    for (double e : l.exponents) fmt::print(" {:.4g}", e);
    fmt::print("; lod ({:.4g}, {:.4g}, {:.4g}, {})\n", l.lod.mirror_slope, l.lod.gloss1, l.lod.slope, l.levels() - 1);
  }
  // worst[layout][band]: (floor, method) worst over maps of max(uniform, peaks)
  double worst_floor[2][kGlossBands] = {}, worst_method[2][kGlossBands] = {};
  std::string worst_floor_map[2][kGlossBands];
  // The map where the method is furthest above (or least below) the floor,
  // per set: max over maps and sets of method / floor.
  double worst_ratio[2][kGlossBands] = {};
  std::string worst_ratio_map[2][kGlossBands];
  for (const auto& path : maps) {
    LatLong src;
    std::string error;
    if (!load_latlong(path, NegativeRule::clamp, src, error)) {
      fmt::print(stderr, "{}\n", error);
      return 1;
    }
    FilterOptions base;
    base.threads = threads;
    // The exact lookups once per map, for both layouts.
    const LookupTruth truth = lookup_truth(src, make_lookups(src, lookups, 1), base);
    fmt::print("\n{} ({}x{}), {}², {} lookups per set, {}:\n", path, src.width, src.height, size, lookups, method);
    for (int k = 0; k < 2; ++k) {
      if (only != "both" && only != layout_name(layouts[k].kind)) continue;
      FilterOptions o = base;
      o.method = *parse_method(method);
      o.quality = quality;
      o.layout = layouts[k];
      // fit: sharp lobes' targets from the source map itself, as in glint bake.
      o.source_convolution = [&src](const glm::dvec3& d, const Lobe& lobe) { return convolve_source(src, d, lobe); };
      const auto t0 = std::chrono::steady_clock::now();
      const cube::Level level0 = latlong_to_cube(src, size);
      const FilterResult r = filter_chain(level0, layouts[k].levels(), o);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const EndToEnd e = judge_against(r.chain, truth, layout_floor(src, truth, size, o));
      fmt::print("  {:<7} bake {:.3f} s   band: uniform floor | peaks floor (rel RMSE)\n", layout_name(layouts[k].kind), secs);
      for (size_t b = 0; b < kGlossBands; ++b) {
        fmt::print("    [{:.2f},{:.2f})  {:7.4f} {:7.4f} | {:7.4f} {:7.4f}\n", kGlossBandEdges[b], kGlossBandEdges[b + 1],
                   e.uniform[b].rel_rmse, e.floor_uniform[b].rel_rmse, e.near_peak[b].rel_rmse,
                   e.floor_near_peak[b].rel_rmse);
        const double f = worst(e.floor_uniform[b], e.floor_near_peak[b]);
        if (f > worst_floor[k][b]) worst_floor[k][b] = f, worst_floor_map[k][b] = path;
        worst_method[k][b] = std::max(worst_method[k][b], worst(e.uniform[b], e.near_peak[b]));
        const double ratio = std::max(e.uniform[b].rel_rmse / std::max(e.floor_uniform[b].rel_rmse, 1e-12),
                                      e.near_peak[b].rel_rmse / std::max(e.floor_near_peak[b].rel_rmse, 1e-12));
        if (ratio > worst_ratio[k][b]) worst_ratio[k][b] = ratio, worst_ratio_map[k][b] = path;
      }
    }
  }
  fmt::print("\nworst over maps, max(uniform, peaks) rel RMSE: floor linear, floor texel (ratio), {} linear, {} texel\n",
             method, method);
  for (size_t b = 0; b < kGlossBands; ++b)
    fmt::print("  [{:.2f},{:.2f})  {:7.4f} ({}) {:7.4f} ({}) ({:.2f}x)   {:7.4f} {:7.4f}\n", kGlossBandEdges[b],
               kGlossBandEdges[b + 1], worst_floor[0][b], worst_floor_map[0][b], worst_floor[1][b],
               worst_floor_map[1][b], worst_floor[0][b] / std::max(worst_floor[1][b], 1e-12), worst_method[0][b],
               worst_method[1][b]);
  fmt::print("\nworst over maps and sets of {} / floor (below 1: under the floor on every map):\n", method);
  for (size_t b = 0; b < kGlossBands; ++b)
    fmt::print("  [{:.2f},{:.2f})  linear {:6.3f} ({})   texel {:6.3f} ({})\n", kGlossBandEdges[b], kGlossBandEdges[b + 1],
               worst_ratio[0][b], worst_ratio_map[0][b], worst_ratio[1][b], worst_ratio_map[1][b]);
  return 0;
}
