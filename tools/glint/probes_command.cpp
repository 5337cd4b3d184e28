// `glint probes SCENE --report DIR`: every view rendered with every
// correction kind against ray-traced truth; JSON, CSV, pictures, and
// optionally the marked section of docs/probes.md.
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "cli_common.hpp"
#include "glint/probes/capture.hpp"
#include "glint/runtime/scene_renderer.hpp"
#include "glint/base/budget.hpp"
#include "commands.hpp"
#include "console.hpp"
#include "glint/baker/report.hpp"
#include "glint/compiler/cache.hpp"
#include "glint/probes/report.hpp"
#include "scene_common.hpp"

namespace fs = std::filesystem;

namespace glint::cli {
namespace {

constexpr const char* kBeginMarker = "<!-- probes-report:begin -->";
constexpr const char* kEndMarker = "<!-- probes-report:end -->";

struct ProbesArgs {
  std::string scene, report, update_doc, device;
  std::vector<std::string> views;
  int samples = 256, repeats = 5, depth_steps = 4, size = 0, threads = 0;
  uint64_t memory_budget = 0;
  bool quiet = false;
};

int fail(const std::string& m) { return fmt::print(stderr, "glint: error: {}\n", m), kExitUserError; }

int run_probes(const ProbesArgs& a) {
  if (a.samples < 1 || a.samples > 65536) return fail(fmt::format("--samples {} is outside 1..65536", a.samples));
  if (a.repeats < 1 || a.repeats > 100) return fail(fmt::format("--repeats {} is outside 1..100", a.repeats));
  if (a.depth_steps < 0 || a.depth_steps > 16) return fail(fmt::format("--depth-steps {} is outside 0..16", a.depth_steps));
  if (a.size < 0 || a.size > 4096 || (a.size & (a.size - 1)))
    return fail(fmt::format("--size {}: expected a power of two up to 4096", a.size));
  auto rs = load_resolved_scene(a.scene);
  if (!rs) return kExitUserError;
  for (const auto& p : rs->scene.probes) {
    const int size = a.size ? a.size : p.face_size;
    if (const std::string over = over_budget(fmt::format("probe '{}' ({}² faces, captured and baked)", p.name, size),
                                             probes::capture_bytes(size), a.memory_budget);
        !over.empty())
      return fail(over);
  }
  for (const auto& v : rs->scene.views)
    if (const std::string over = over_budget(fmt::format("view '{}' ({}×{})", v.name, v.width, v.height),
                                             vk::frame_bytes(v.width, v.height), a.memory_budget);
        !over.empty())
      return fail(over);
  auto ctx = open_vulkan(a.device, false);
  if (!ctx) return kExitUserError;
  probes::ReportOptions o;
  o.views = a.views;
  o.truth.samples = a.samples;
  o.truth.threads = a.threads;
  o.timing_repeats = a.repeats;
  o.depth_steps = a.depth_steps;
  o.cache = Cache::default_dir();
  o.threads = a.threads;
  o.capture.face_size = a.size;
  o.capture.filter.threads = a.threads;
  Progress progress("probes", a.quiet);
  o.progress = [&](const std::string& stage, size_t done, size_t total) { progress.update(done, total, stage); };
  probes::ProbeReport report;
  std::string error;
  if (!probes::run_probe_report(*ctx, *rs, o, report, error)) return fail(error);
  progress.finish();
  std::string command = fmt::format("glint probes {} --report {} --samples {} --repeats {}", a.scene, a.report,
                                    a.samples, a.repeats);
  if (a.size) command += fmt::format(" --size {}", a.size);
  if (!a.views.empty()) command += fmt::format(" --view {}", fmt::join(a.views, ","));
  if (!a.update_doc.empty()) command += " --update-doc " + a.update_doc;
  if (!probes::write_probe_report(a.report, report, command, error)) return fail(error);
  if (!a.update_doc.empty()) {
    const fs::path doc(a.update_doc);
    const std::string images = fs::relative(fs::absolute(a.report), fs::absolute(doc).parent_path()).generic_string();
    if (!bake::update_marked_section(doc, probes::probes_markdown(report, images, command), kBeginMarker, kEndMarker,
                                     error))
      return fail(error);
  }
  if (!a.quiet) {
    fmt::print("{:<14} {:<11} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8} {:>6}\n", "view", "kind", "RMSE", "p99", "on proxy",
               "off proxy", "vs exact", "ms", "instr");
    for (const auto& v : report.views)
      for (const auto& k : v.kinds)
        fmt::print("{:<14} {:<11} {:>9.4g} {:>9.4g} {:>9.4g} {:>9.4g} {:>9.4g} {:>8.2f} {:>6}\n", v.view, k.spec.label,
                   k.error.rmse, k.error.p99, k.on_proxy.rmse, k.off_proxy.rmse, k.floor_on_proxy.rmse, k.frame_ms,
                   k.fragment_instructions);
    for (const auto& t : probes::check_targets(report))
      fmt::print("{} {}: {}\n", t.passed ? "met    " : "NOT MET", t.name, t.detail);
    fmt::print("glint probes on {}: report in {}\n", report.device, a.report);
  }
  return kExitOk;
}

}  // namespace

Runner add_probes_command(CLI::App& app) {
  auto a = std::make_shared<ProbesArgs>();
  CLI::App* c = app.add_subcommand("probes", "Measure every correction kind of a scene's probes against ray-traced truth");
  c->add_option("scene", a->scene, "Scene file (.scene.json, docs/scene.md)")->required();
  c->add_option("--report", a->report, "Directory for probes.json, probes.csv and the pictures")->required();
  c->add_option("--view", a->views, "Only these views")->delimiter(',');
  c->add_option("--samples", a->samples, "Monte Carlo lobe samples per blurred truth pixel (default 256)");
  c->add_option("--repeats", a->repeats, "Frames timed per view and kind; the median is reported (default 5)");
  c->add_option("--depth-steps", a->depth_steps, "Secant steps of the depth correction (default 4)");
  c->add_option("--size", a->size, "Probe face size (default: each probe's)");
  add_jobs_option(c, a->threads);
  add_budget_option(c, a->memory_budget);
  c->add_option("--update-doc", a->update_doc, "Also replace the marked section of this markdown file");
  c->add_option("--device", a->device, "Vulkan device: index or name substring");
  c->add_flag("-q,--quiet", a->quiet, "No progress or table");
  return [a] { return run_probes(*a); };
}

}  // namespace glint::cli
