// `glint build SCENE -o OUT`: the scene-driven build (runtime/scene_build). This
// file parses options and prints the funnel, the savings and where the
// outputs are; the work is glint::scene_build::run_build.
#include <cstdio>
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <unistd.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "glint/scene_build/runner.hpp"
#include "glint/base/atomic_file.hpp"
#include "glint/base/depfile.hpp"
#include "glint/compiler/cache.hpp"

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace glint::cli {
namespace {

struct BuildArgs {
  std::string scene, output, device, method = "fast";
  std::string depfile, depfile_target;  // default target: OUT/package/manifest.json
  std::vector<std::string> library;
  double probe_quality = 2.0, view_scale = 1.0;
  int max_probe_size = 0, threads = 0;
  bool compare_full = false, quiet = false, no_cache = false;
  uint64_t memory_budget = 0;
};

std::string bytes_text(double b) {
  if (b >= 1e6) return fmt::format("{:.2f} MB", b / 1e6);
  if (b >= 1e3) return fmt::format("{:.1f} kB", b / 1e3);
  return fmt::format("{} B", b);
}

std::string ratio(double a, double b) { return b > 0 ? fmt::format("{:.1f}×", a / b) : "n/a"; }

void print_summary(const BuildArgs& a, const scene_build::BuildOutcome& o) {
  const json& r = o.report;
  const json& t = r["totals"];
  const json& s = r["scene_build"];
  fmt::print("{:<24} {:>8} {:>7} {:>7}\n", "material", "space", "valid", "needed");
  for (const auto& m : r["funnel"])
    fmt::print("{:<24} {:>8} {:>7} {:>7}\n", m["material"].get<std::string>(), m["space"].get<uint64_t>(),
               m["valid"].get<uint64_t>(), m["needed"].get<uint64_t>());
  const double space = t["space"].get<double>(), needed = t["needed"].get<double>();
  fmt::print("scene: {} variants needed of {} in the space of its {} materials ({} fewer)\n", t["needed"].get<uint64_t>(),
             t["space"].get<uint64_t>(), t["materials"].get<uint64_t>(), ratio(space, needed));
  fmt::print("package: {} variants, {} modules, {}, {} SPIR-V instructions\n", s["variants"].get<uint64_t>(),
             s["modules"].get<uint64_t>(), bytes_text(s["package_bytes"].get<double>()),
             s["spirv_instructions"].get<uint64_t>());
  for (const auto& p : r["probes"]) {
    std::string levels;
    for (int l : p["levels_baked"]) levels += (levels.empty() ? "" : " ") + std::to_string(l);
    const uint64_t baked = p["texels_baked"].get<uint64_t>(), full = p["texels_full"].get<uint64_t>();
    fmt::print("probe {}: {}² (probe asks {}²), {} levels, keeps {}; {}\n", p["name"].get<std::string>(),
               p["face_size"].get<int>(), p["full_face_size"].get<int>(), p["levels"].get<int>(), levels,
               baked == 0 ? fmt::format("nothing filtered (its draws read the captured level 0 only; the full chain "
                                        "filters {} texels)",
                                        full)
                          : fmt::format("texels filtered {} of {} in the full chain ({})", baked, full,
                                        ratio(double(full), double(baked))));
  }
  const json& tm = o.timings;
  if (r.contains("environment"))
    fmt::print("environment: {} (draws without a probe reflect it, uncorrected)\n",
               r["environment"]["file"].get<std::string>());
  if (s["texels_full"].get<uint64_t>() == 0) {
    fmt::print("savings: no probe chains to filter\n");
  } else {
    fmt::print("savings: levels {}/{} filtered, texels {} of {} ({} fewer)", s["levels_baked"].get<uint64_t>(),
               s["levels_full"].get<uint64_t>(), s["texels_baked"].get<uint64_t>(), s["texels_full"].get<uint64_t>(),
               ratio(s["texels_full"].get<double>(), std::max(1.0, s["texels_baked"].get<double>())));
    if (tm.contains("bake_seconds")) {
      fmt::print(", bake {:.2f} s", tm["bake_seconds"].get<double>());
      if (tm.contains("bake_full_seconds"))
        fmt::print(" against {:.2f} s for the full chains ({})", tm["bake_full_seconds"].get<double>(),
                   ratio(tm["bake_full_seconds"].get<double>(), tm["bake_seconds"].get<double>()));
    }
    fmt::print("\n");
  }
  if (r.contains("full_library")) {
    const json& f = r["full_library"];
    fmt::print("full library: {} variants ({}), {} modules ({}), {} ({}), {} SPIR-V instructions ({})\n",
               f["variants"].get<uint64_t>(), ratio(f["variants"].get<double>(), s["variants"].get<double>()),
               f["modules"].get<uint64_t>(), ratio(f["modules"].get<double>(), s["modules"].get<double>()),
               bytes_text(f["package_bytes"].get<double>()),
               ratio(f["package_bytes"].get<double>(), s["package_bytes"].get<double>()),
               f["spirv_instructions"].get<uint64_t>(),
               ratio(f["spirv_instructions"].get<double>(), s["spirv_instructions"].get<double>()));
  }
  for (const auto& v : r["views"]) {
    std::string pixels;
    for (const auto& [name, n] : v["pixels"].items())
      pixels += fmt::format("{}{} {}", pixels.empty() ? "" : ", ", name, n.get<uint64_t>());
    fmt::print("view {}: {}x{}, pixels per subject: {}\n", v["name"].get<std::string>(), v["width"].get<int>(),
               v["height"].get<int>(), pixels);
  }
  const std::string out = a.output;
  fmt::print("pictures: {}/report.html, views in {}/views/ (.png, .exr), package in {}/package/ (its probes in {}/package/probes/)\n",
             out, out, out, out);
}

int run_build_command(const BuildArgs& a) {
  if (!(a.probe_quality > 0.0 && a.probe_quality <= 64.0))
    return fmt::print(stderr, "glint: error: --probe-quality {} is outside (0, 64]\n", a.probe_quality), kExitUsage;
  if (!(a.view_scale > 0.0 && a.view_scale <= 8.0))
    return fmt::print(stderr, "glint: error: --view-scale {} is outside (0, 8]\n", a.view_scale), kExitUsage;
  if (a.max_probe_size < 0 || a.max_probe_size > 4096 || (a.max_probe_size & (a.max_probe_size - 1)))
    return fmt::print(stderr, "glint: error: --max-probe-size {}: expected a power of two up to 4096\n",
                      a.max_probe_size),
           kExitUsage;
  scene_build::BuildRequest rq;
  rq.scene = a.scene;
  rq.out = a.output;
  rq.settings.probe_quality = a.probe_quality;
  rq.settings.view_scale = a.view_scale;
  rq.settings.max_probe_size = a.max_probe_size;
  if (!a.no_cache) rq.cache = Cache::default_dir();
  rq.threads = a.threads;
  rq.device = a.device;
  rq.method = a.method;
  rq.compare_full = a.compare_full;
  rq.memory_budget = a.memory_budget;
  rq.library = a.library;
  const bool tty = isatty(STDERR_FILENO) != 0;
  std::string last_stage;
  size_t last_quarter = 0;
  bool drawn = false;
  rq.progress = [&](const std::string& stage, size_t done, size_t total) {
    if (a.quiet || total == 0) return;
    if (tty) {
      fmt::print(stderr, "\r\033[Kbuild: {} [{}/{}]", stage, done, total);
      drawn = true;
    } else {
      const size_t q = done * 4 / total;
      if (stage != last_stage || q > last_quarter || done == total) {
        if (stage == last_stage && q == last_quarter) return;
        fmt::print(stderr, "build: {} [{}/{}]\n", stage, done, total);
      }
      last_stage = stage;
      last_quarter = q;
    }
    std::fflush(stderr);
  };
  const scene_build::BuildOutcome o = scene_build::run_build(rq);
  if (drawn) fmt::print(stderr, "\r\033[K");
  if (!o.ok) {
    for (const auto& e : o.errors) {
      if (!e.empty() && e.back() == '\n') std::fputs(e.c_str(), stderr);
      else fmt::print(stderr, "glint: error: {}\n", e);
    }
    fmt::print(stderr, "glint: build failed; nothing was written to {}\n", a.output);
    return kExitUserError;
  }
  // The depfile: every file the build read (the scene, its geometry and
  // textures, the materials and all they import), as the input key covers
  // them; written after the outputs, also when they were up to date.
  if (!a.depfile.empty()) {
    std::string error;
    const fs::path target = a.depfile_target.empty()
                                ? (fs::absolute(a.output) / "package" / "manifest.json").lexically_normal()
                                : fs::path(a.depfile_target);
    if (!write_file_atomic(a.depfile, make_depfile(target, o.inputs), error)) {
      fmt::print(stderr, "glint: error: --depfile: {}\n", error);
      return kExitUserError;
    }
  }
  // Warnings are said every time, up to date or not, --quiet or not.
  if (o.report.contains("warnings"))
    for (const auto& w : o.report["warnings"]) fmt::print(stderr, "glint: {}\n", w.get<std::string>());
  if (a.quiet) return kExitOk;
  fmt::print("glint build: {} -> {}\n", a.scene, a.output);
  print_summary(a, o);
  const scene_build::Work& w = o.work;
  if (o.up_to_date) {
    fmt::print("up to date: {} variants compiled, {} probes captured, {} levels baked, {} views rendered\n",
               w.variants_compiled, w.probes_captured, w.levels_baked, w.views_rendered);
  } else {
    fmt::print("work: {} variants compiled, {} probes captured, {} levels baked, {} views rendered ({:.2f} s)\n",
               w.variants_compiled, w.probes_captured, w.levels_baked, w.views_rendered,
               o.timings.value("total_seconds", 0.0));
  }
  return kExitOk;
}

}  // namespace

Runner add_build_command(CLI::App& app) {
  auto a = std::make_shared<BuildArgs>();
  CLI::App* c = app.add_subcommand(
      "build", "Build exactly what a scene needs: its variants (package), probes, views and a report");
  c->add_option("scene", a->scene, "Scene file (.scene.json, docs/scene.md)")->required();
  c->add_option("-o,--output", a->output, "Output directory")->required();
  c->add_option("--probe-quality", a->probe_quality,
                "Probe texels per width of the sharpest lobe it serves (default 2; docs/scene.md)");
  c->add_option("--max-probe-size", a->max_probe_size, "Cap every probe's face size (a power of two; tests)");
  c->add_option("--view-scale", a->view_scale, "Multiply every view's size (default 1)");
  c->add_option("--method", a->method, "Baker method: fast (default), cone, importance, vulkan, fit, exact")
      ->check(CLI::IsMember(kBakeMethods));
  c->add_flag("--compare-full", a->compare_full,
              "Also build the whole material library and the full chains in the same run, and print the ratios");
  c->add_option("--library", a->library,
                "The .glint files of the full library (--compare-full; default: every .glint beside the scene's "
                "materials)");
  add_jobs_option(c, a->threads);
  add_budget_option(c, a->memory_budget);
  c->add_option("--device", a->device, "Vulkan device: index or name substring");
  c->add_flag("--no-cache", a->no_cache, "Neither read nor write the cache");
  c->add_option("--depfile", a->depfile,
                "Write a Make-format depfile: the outputs depend on the scene and every file it reads");
  c->add_option("--depfile-target", a->depfile_target,
                "The rule's target in the depfile (default: OUT/package/manifest.json)");
  c->add_flag("-q,--quiet", a->quiet, "No progress or summary");
  return [a] { return run_build_command(*a); };
}

}  // namespace glint::cli
