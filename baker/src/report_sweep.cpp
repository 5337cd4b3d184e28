#include <chrono>

#include <fmt/format.h>

#include "glint/baker/cube_io.hpp"
#include "glint/baker/report.hpp"

namespace glint::bake {

std::vector<SweepSetting> sweep_settings(bool vulkan) {
  std::vector<SweepSetting> s = {
      {Method::exact, 0, 0},       {Method::cone, 2, 0},        {Method::cone, 3, 0},
      {Method::cone, 4, 0},        {Method::fast, 0.5, 0},      {Method::fast, 1, 0},
      {Method::fast, 1.5, 0},      {Method::fast, 2, 0},        {Method::importance, 0, 16},
      {Method::importance, 0, 64}, {Method::importance, 0, 256}, {Method::importance, 0, 1024},
  };
  if (vulkan)
    for (int n : {64, 256, 1024}) s.push_back({Method::vulkan, 0, n});
  return s;
}

bool run_sweep(const SweepOptions& so, std::vector<ReportRun>& runs, std::string& error) {
  const auto settings = sweep_settings(so.vulkan);
  size_t total = 0, done = 0;
  for (size_t m = 0; m < so.maps.size(); ++m) total += 2 * settings.size() + 1;
  auto step = [&](const std::string& what) {
    if (so.progress) so.progress(what, done++, total);
  };
  for (const auto& map : so.maps) {
    for (const int size : {so.small_size, so.size}) {
      const bool full_reference = size == so.small_size;
      const int levels = cube::max_levels(size);
      cube::Level level0;
      size_t negatives = 0;
      if (!load_environment(map.string(), NegativeRule::clamp, size, level0, negatives, error)) return false;
      FilterOptions base;
      base.threads = so.threads;
      // The reference: the full exact chain, or exact on a texel subset.
      cube::Chain exact;
      std::vector<TexelRef> where;
      std::vector<glm::dvec3> ref;
      double exact_seconds = 0;
      step(fmt::format("{} {}²: exact reference", map.filename().string(), size));
      const auto t0 = std::chrono::steady_clock::now();
      if (full_reference) {
        exact = filter_exact(level0, levels, base);
      } else {
        where = reference_subset(size, levels, so.subset_per_level, 1);
        ref = exact_texels(level0, levels, where, base);
      }
      exact_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      for (const SweepSetting& s : settings) {
        if (s.method == Method::exact && !full_reference) continue;
        step(fmt::format("{} {}²: {} {}", map.filename().string(), size, method_name(s.method),
                         quality_label(s.method, s.quality, s.samples)));
        FilterOptions o = base;
        o.method = s.method;
        o.quality = s.quality;
        o.samples = s.samples;
        ReportRun run;
        run.map = map.filename().string();
        run.method = method_name(s.method);
        run.quality = quality_label(s.method, s.quality, s.samples);
        run.size = size;
        run.levels = levels;
        run.threads = so.threads;
        cube::Chain chain;
        if (s.method == Method::exact) {
          chain = exact;
          run.seconds = exact_seconds;
        } else {
          const auto t1 = std::chrono::steady_clock::now();
          FilterResult r = filter_chain(level0, levels, o);
          run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
          if (!r.error.empty()) {
            if (s.method == Method::vulkan) continue;  // no device: the CPU runs still report
            error = r.error;
            return false;
          }
          chain = std::move(r.chain);
        }
        for (int l = 0; l < levels; ++l)
          run.per_level.push_back(full_reference ? compare_level(chain.levels[size_t(l)], exact.levels[size_t(l)])
                                                 : compare_texels(chain, where, ref, l));
        run.overall = combine(run.per_level);
        run.reference = full_reference ? "exact" : fmt::format("exact subset ({} texels)", where.size());
        runs.push_back(std::move(run));
      }
    }
  }
  step("done");
  return true;
}

}  // namespace glint::bake
