// Stage 3: exactly the scene's variants, every target, through the cache;
// the capture pass's local-only variants beside them (SPIR-V only).
#include <fmt/format.h>

#include "glint/probes/capture.hpp"
#include "stages.hpp"

namespace glint::scene_build::stages {

std::optional<CompiledScene> compile(Run& run, const LoadedScene& scene, const BuildPlan& plan) {
  const auto t0 = Clock::now();
  const probes::ResolvedScene& rs = scene.rs;
  CompiledScene c;
  for (const auto& d : plan.draws) c.needed[d.material].insert(d.key);
  std::vector<const Material*> used;
  for (const auto& [name, keys] : c.needed) used.push_back(rs.library.find(name));
  SceneFilter filter;
  filter.keys = plan.keys;
  c.plan_options.max_lights = std::max(kDefaultMaxLights, rs.scene.policy.max_lights);
  // Draws without a probe reflect the environment uncorrected.
  for (const auto& d : plan.draws) c.plan_options.uncorrected = c.plan_options.uncorrected || d.environment;
  c.plan = plan_variants(used, filter, c.plan_options);
  c.build_options.cache = run.rq.cache;
  c.build_options.threads = run.rq.threads;
  c.build_options.progress = [&](size_t done, size_t total, const Variant&) { run.progress("compile", done, total); };
  BuildStats stats;
  DiagnosticSink sink;
  c.artifacts = build_variants(c.plan, c.build_options, stats, sink);
  if (sink.has_errors()) {
    for (const auto& d : sink.all()) run.fail(format_diagnostic(d, nullptr));
    return std::nullopt;
  }
  run.out.work.variants_compiled +=
      stats.cache_misses + stats.cache_corrupt + (run.rq.cache ? 0 : c.plan.variants.size());
  for (size_t i = 0; i < c.plan.variants.size(); ++i) c.variants.adopt(c.plan.variants[i].features, c.artifacts[i].blobs);
  c.capture_features = probes::capture_variants(rs, 0);
  std::string error;
  if (!c.variants.build(c.capture_features, run.rq.cache, run.rq.threads, error))
    return run.fail("internal error: " + error);
  run.out.work.variants_compiled += c.variants.compiled();
  c.seconds = since(t0);
  return c;
}

}  // namespace glint::scene_build::stages
