// run_build: the scene build as its stages (stages.hpp), each returning its
// result or nothing with its errors in the outcome.
#include "glint/scene_build/runner.hpp"

#include <fmt/format.h>

#include "glint/base/atomic_file.hpp"
#include "stages.hpp"

namespace glint::scene_build {

std::string options_text(const BuildRequest& r) {
  return fmt::format("quality={} max_probe={} view_scale={} method={} compare_full={} library={}",
                     r.settings.probe_quality, r.settings.max_probe_size, r.settings.view_scale, r.method,
                     r.compare_full, fmt::join(r.library, ","));
}

BuildOutcome run_build(const BuildRequest& rq) {
  BuildOutcome out;
  stages::Run run(rq, out);
  if (!stages::may_write_out(run)) return out;
  if (std::optional<BuildOutcome> current = stages::up_to_date(run)) return std::move(*current);
  try {
    const auto scene = stages::load(run);
    if (!scene) return out;
    const BuildPlan plan = plan_build(scene->rs, rq.settings);
    if (!stages::fits_budget(run, plan)) return out;
    const auto compiled = stages::compile(run, *scene, plan);
    if (!compiled) return out;
    const auto probes = stages::bake_probes(run, *scene, plan, *compiled);
    if (!probes) return out;
    const auto views = stages::render_views(run, *scene, plan, *compiled, *probes);
    if (!views) return out;
    const auto full = stages::full_library(run, *scene, *compiled, temporary_sibling(run.target));
    if (!full) return out;
    out.ok = stages::write_outputs(run, {*scene, plan, *compiled, *probes, *views, *full});
  } catch (const std::exception& e) {
    out.errors.push_back(fmt::format("{}: build failed: {}", rq.scene.string(), e.what()));
    out.ok = false;
  }
  return out;
}

}  // namespace glint::scene_build
