#include <chrono>

#include <fmt/format.h>

#include "glint/baker/end_to_end.hpp"
#include "glint/baker/report.hpp"
#include "glint/baker/source.hpp"

namespace glint::bake {

std::vector<SweepSetting> sweep_settings(bool vulkan) {
  std::vector<SweepSetting> s;
  for (const Method m : kMethods) {
    switch (m) {
      case Method::cone:
        for (double q : {2.0, 3.0, 4.0}) s.push_back({m, q, 0});
        break;
      case Method::fast:
        for (double q : {0.5, 1.0, 1.5, 2.0}) s.push_back({m, q, 0});
        break;
      case Method::importance:
        for (int n : {16, 64, 256}) s.push_back({m, 0, n});
        break;
      case Method::vulkan:
        if (vulkan)
          for (int n : {64, 256, 1024}) s.push_back({m, 0, n});
        break;
      default: s.push_back({m, 0, 0}); break;  // exact, and methods without a quality list
    }
  }
  return s;
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

bool run_sweep(const SweepOptions& so, std::vector<ReportRun>& runs, std::string& error) {
  const std::vector<SweepSetting> settings = so.settings.empty() ? sweep_settings(bool(so.vulkan)) : so.settings;
  constexpr LayoutKind kLayouts[] = {LayoutKind::texel, LayoutKind::linear};
  size_t total = 0, done = 0;
  for (size_t m = 0; m < so.maps.size(); ++m) {
    ++total;  // the truth
    for (const int size : so.sizes)
      for (size_t k = 0; k < std::size(kLayouts); ++k) {
        ++total;  // the floor
        for (const SweepSetting& s : settings) total += s.method != Method::exact || size <= so.exact_max_size;
      }
  }
  auto step = [&](const std::string& what) {
    if (so.progress) so.progress(what, done++, total);
  };
  FilterOptions base;
  base.threads = so.threads;
  base.vulkan = so.vulkan;
  for (const auto& map : so.maps) {
    const std::string name = map.filename().string();
    LatLong source;
    if (!load_latlong(map, NegativeRule::clamp, source, error)) return false;
    step(fmt::format("{}: exact lookups", name));
    const LookupTruth truth = lookup_truth(source, make_lookups(source, so.lookups, 1), base);
    for (const int size : so.sizes) {
      // Level 0 as `glint bake` makes it, from the map read once above.
      const cube::Level level0 = latlong_to_cube(source, size, 0, so.threads);
      for (const LayoutKind kind : kLayouts) {
        FilterOptions lo = base;
        lo.layout = kind == LayoutKind::texel ? texel_layout(size, base.gloss, base.lobe)
                                              : linear_layout(cube::max_levels(size), base.gloss);
        const int levels = lo.layout->levels();
        // The detail cube as `glint bake` makes it for this layout (it
        // depends on the layout's sharpest lobe).
        lo.detail = latlong_detail(source, size, finest_useful_texel(*lo.layout, lo.lobe), so.threads);
        step(fmt::format("{} {}² {}: floor", name, size, layout_name(kind)));
        const LayoutFloor floor = layout_floor(source, truth, size, lo);
        for (const SweepSetting& s : settings) {
          if (s.method == Method::exact && size > so.exact_max_size) continue;
          const std::string quality = quality_label(s.method, s.quality, s.samples);
          step(fmt::format("{} {}² {}: {} {}", name, size, layout_name(kind), method_name(s.method), quality));
          FilterOptions o = lo;
          o.method = s.method;
          o.quality = s.quality;
          o.samples = s.samples;
          // As `glint bake` does for a lat-long input: fit's sharp targets
          // convolve the map itself.
          if (s.method == Method::fit)
            o.source_convolution = source_convolution_of(source);
          const auto t0 = std::chrono::steady_clock::now();
          FilterResult r = filter_chain(level0, levels, o);
          const double seconds = seconds_since(t0);
          if (!r.error.empty()) {
            if (s.method == Method::vulkan) continue;  // no device: the CPU runs still report
            error = fmt::format("{} {}: {}", name, method_name(s.method), r.error);
            return false;
          }
          ReportRun run;
          run.map = name;
          run.method = method_name(s.method);
          run.quality = quality;
          run.layout = layout_name(kind);
          run.size = size;
          run.levels = levels;
          run.threads = so.threads;
          run.seconds = seconds;
          run.end_to_end = judge_against(r.chain, truth, floor);
          for (int l = 0; l < levels; ++l)
            run.per_level.push_back(compare_level(r.chain.levels[size_t(l)], floor.chain.levels[size_t(l)]));
          run.overall = combine(run.per_level);
          runs.push_back(std::move(run));
        }
      }
    }
  }
  step("done");
  return true;
}

}  // namespace glint::bake
