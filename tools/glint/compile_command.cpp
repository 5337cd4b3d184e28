// `glint compile`: parse → plan → emit → compile → cross-compile → package.
#include <algorithm>
#include <charconv>
#include <chrono>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "console.hpp"
#include "glint/base/atomic_file.hpp"
#include "glint/base/depfile.hpp"
#include "glint/compiler/loader.hpp"
#include "glint/compiler/package.hpp"
#include "glint/compiler/planner.hpp"
#include "glint/compiler/sema.hpp"
#include "glint/base/thread_pool.hpp"
#include "glint/compiler/variant_compiler.hpp"

namespace glint::cli {
namespace {

struct CompileArgs {
  std::vector<std::string> inputs;
  std::string output;
  std::string root;
  bool list = false;
  bool quiet = false;
  int jobs = 0;
  std::string opt = "perf";
  std::string cache_dir;
  std::string depfile;
  std::string depfile_target;  // default: OUT/manifest.json
  bool no_cache = false;
  int max_lights = kDefaultMaxLights;
  std::vector<std::string> lights;  // parsed in run_compile, so '' and 'x' are named
  std::vector<std::string> precisions;
  std::vector<std::string> targets;
  std::vector<std::string> materials;
};

void print_funnel(const Plan& plan) {
  fmt::print("{:<24} {:>8} {:>7} {:>9}\n", "material", "space", "valid", "selected");
  for (const auto& m : plan.materials)
    fmt::print("{:<24} {:>8} {:>7} {:>9}\n", m.material, m.space, m.valid, m.variants.size());
  fmt::print("{} unique variants\n", plan.variants.size());
}

// --lights, --precision, --material: the scene filter; nothing on a usage error.
std::optional<SceneFilter> scene_filter(const CompileArgs& a) {
  SceneFilter filter;
  // Split here, not by CLI11, which drops the empty entry of '1,,2'.
  std::vector<std::string> light_entries;
  for (const std::string& arg : a.lights)
    for (size_t at = 0;;) {
      const size_t comma = arg.find(',', at);
      light_entries.push_back(arg.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
      if (comma == std::string::npos) break;
      at = comma + 1;
    }
  std::vector<int> lights;
  for (const std::string& s : light_entries) {
    int n = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
    if (s.empty() || ec != std::errc{} || end != s.data() + s.size()) {
      fmt::print(stderr, "glint: error: --lights '{}': expected a light count, a whole number in 1..{} (as in --lights 1,2)\n",
                 s, a.max_lights);
      return std::nullopt;
    }
    if (n < 1 || n > a.max_lights) {
      fmt::print(stderr, "glint: error: --lights {} is outside 1..{} (--max-lights)\n", n, a.max_lights);
      return std::nullopt;
    }
    lights.push_back(n);
  }
  if (!lights.empty()) filter.light_counts = std::set<int>(lights.begin(), lights.end());
  if (!a.precisions.empty()) {
    filter.precisions.emplace();
    for (const auto& p : a.precisions) {
      if (p == "full") filter.precisions->insert(Precision::full);
      else if (p == "relaxed") filter.precisions->insert(Precision::relaxed);
      else {
        fmt::print(stderr, "glint: error: unknown precision '{}': expected full or relaxed\n", p);
        return std::nullopt;
      }
    }
  }
  if (!a.materials.empty()) filter.materials = std::set<std::string>(a.materials.begin(), a.materials.end());
  return filter;
}

// -j, -O, --targets and the cache; nothing on a usage error.
std::optional<BuildOptions> build_options(const CompileArgs& a) {
  BuildOptions build;
  build.threads = a.jobs;
  build.compile.opt = a.opt == "0" ? OptLevel::none : a.opt == "s" ? OptLevel::size : OptLevel::performance;
  if (!a.targets.empty()) {
    build.compile.targets.clear();
    for (const auto& id : a.targets) {
      Target t;
      if (!parse_target(id, t)) {
        fmt::print(stderr, "glint: error: unknown target '{}': expected {}\n", id, target_ids(", ", " or "));
        return std::nullopt;
      }
      // A target named twice is built and recorded once.
      if (std::find(build.compile.targets.begin(), build.compile.targets.end(), t) == build.compile.targets.end())
        build.compile.targets.push_back(t);
    }
  }
  if (!a.no_cache) build.cache = a.cache_dir.empty() ? Cache::default_dir() : std::filesystem::path(a.cache_dir);
  return build;
}

// The paths given: --root a directory, -o not a file, --depfile with -o.
int check_paths(const CompileArgs& a) {
  if (std::error_code ec; !a.root.empty() && !std::filesystem::is_directory(a.root, ec)) {
    fmt::print(stderr, "glint: error: --root {}: {}\n", a.root,
               std::filesystem::exists(a.root, ec) ? "is not a directory" : "no such directory");
    return kExitUserError;
  }
  if (std::error_code ec; !a.output.empty() && std::filesystem::exists(a.output, ec) &&
                          !std::filesystem::is_directory(a.output, ec)) {
    fmt::print(stderr, "glint: error: -o {}: exists and is not a directory\n", a.output);
    return kExitUserError;
  }
  if (!a.depfile.empty() && a.output.empty()) {
    fmt::print(stderr, "glint: error: --depfile needs -o OUT: the depfile names OUT/manifest.json as its target\n");
    return kExitUsage;
  }
  if (a.output.empty() && !a.list) {
    fmt::print(stderr, "glint: error: no output directory: pass -o OUT (or --list to only plan)\n");
    return kExitUsage;
  }
  return kExitOk;
}

// --material names that are never built are errors at the material.
void check_material_filter(const SceneFilter& filter, const Library& library, DiagnosticSink& sink) {
  if (!filter.materials) return;
  for (const auto& name : *filter.materials) {
    const auto& names = library.build_names;
    if (std::find(names.begin(), names.end(), name) != names.end()) continue;
    const Material* m = library.find(name);
    sink.error(DiagCode::unknown_material, m ? m->loc : SourceLocation{},
               m ? fmt::format("--material '{}' is {}; it is never built", name,
                               m->is_abstract ? "abstract" : "only imported, not named as an input")
                 : fmt::format("--material '{}' is not defined in the inputs", name));
  }
}

// Materials that draw nothing are warnings.
void warn_empty_materials(const Plan& plan, const Library& library, const SourceSet& sources) {
  DiagnosticSink sink;
  for (const auto& mp : plan.materials)
    if (mp.valid == 0)
      if (const Material* m = library.find(mp.material))
        sink.warning(DiagCode::draws_nothing, m->loc,
                     fmt::format("material '{}' draws nothing: every term folds away, so no variant is built", m->name));
  print_diagnostics(sink, &sources.texts);
}

// The depfile: every file the package was made from, the inputs and all
// they import (a package built without a scene ships no texture files, so
// none is a dependency). Written after the package, so it is never newer
// than a package it does not describe.
int write_depfile(const CompileArgs& a, const SourceSet& sources) {
  if (a.depfile.empty()) return kExitOk;
  std::error_code ec;
  const std::filesystem::path target = a.depfile_target.empty()
                                           ? std::filesystem::absolute(a.output, ec) / "manifest.json"
                                           : std::filesystem::path(a.depfile_target);
  std::string error;
  if (!write_file_atomic(a.depfile, make_depfile(target.lexically_normal(), sources.paths), error)) {
    fmt::print(stderr, "glint: error: --depfile: {}\n", error);
    return kExitUserError;
  }
  return kExitOk;
}

int run_compile(const CompileArgs& a) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  // Options → filter and build settings; bad values are usage errors.
  const std::optional<SceneFilter> filter = scene_filter(a);
  std::optional<BuildOptions> build = build_options(a);
  if (!filter || !build) return kExitUsage;
  if (int rc = check_paths(a)) return rc;

  // parse
  DiagnosticSink sink;
  LoadOptions load;
  load.root = a.root;
  SourceSet sources = load_sources(a.inputs, load, sink);
  Library library = analyze(sources, sink);
  check_material_filter(*filter, library, sink);
  print_diagnostics(sink, &sources.texts);
  if (sink.has_errors()) {
    fmt::print(stderr, "glint: {} error{}; nothing was written\n", sink.error_count(), sink.error_count() == 1 ? "" : "s");
    return kExitUserError;
  }

  // plan
  Plan plan = plan_variants(library.buildable(), *filter, PlanOptions{a.max_lights});
  warn_empty_materials(plan, library, sources);
  if (a.list) print_funnel(plan);
  if (a.output.empty()) return kExitOk;

  // emit → compile → cross-compile
  BuildStats stats;
  Progress progress("compiling", a.quiet);
  build->progress = [&](size_t done, size_t total, const Variant& v) { progress.update(done, total, v.name); };
  DiagnosticSink build_sink;
  std::vector<VariantArtifacts> artifacts = build_variants(plan, *build, stats, build_sink);
  progress.finish();
  print_diagnostics(build_sink, nullptr);
  if (build_sink.has_errors()) {
    fmt::print(stderr, "glint: internal errors; nothing was written\n");
    return kExitInternal;
  }

  // package
  PackageInput pkg{&library, &plan, &artifacts, build->compile, a.max_lights};
  DiagnosticSink out_sink;
  if (!write_package(a.output, pkg, out_sink)) {
    print_diagnostics(out_sink, nullptr);
    return kExitUserError;
  }
  if (int rc = write_depfile(a, sources)) return rc;
  if (!a.quiet) {
    size_t modules = 0;
    for (const auto& art : artifacts) modules += art.blobs.size() - 1;
    double secs = std::chrono::duration<double>(clock::now() - start).count();
    fmt::print("glint: {} materials, {} unique variants, {} targets, {} modules -> {} ({:.2f} s; cache {} hit, {} miss{})\n",
               plan.materials.size(), plan.variants.size(), build->compile.targets.size(), modules, a.output, secs,
               stats.cache_hits.load(), stats.cache_misses.load(),
               stats.cache_corrupt ? fmt::format(", {} corrupt entries rebuilt", stats.cache_corrupt.load()) : "");
  }
  return kExitOk;
}


}  // namespace

Runner add_compile_command(CLI::App& app) {
  auto args = std::make_shared<CompileArgs>();
  CLI::App* c = app.add_subcommand("compile", "Compile .glint materials into a shader package");
  c->add_option("inputs", args->inputs, "Material files (.glint)")->required();
  c->add_option("-o,--output", args->output, "Output package directory");
  c->add_flag("--list", args->list, "Print the permutation funnel per material (space -> valid -> selected)");
  add_jobs_option(c, args->jobs);
  c->add_option("-O", args->opt, "spirv-opt level: perf (default), s (size) or 0 (none)")
      ->check(CLI::IsMember({"perf", "s", "0"}));
  c->add_option("--cache", args->cache_dir, "Cache directory (default: $GLINT_CACHE_DIR or ~/.cache/glint)");
  c->add_option("--depfile", args->depfile,
                 "Write a Make-format depfile: OUT/manifest.json depends on every input and imported file");
  c->add_option("--depfile-target", args->depfile_target,
                 "The rule's target in the depfile, as the build system names the output (default: OUT/manifest.json)");
  c->add_flag("--no-cache", args->no_cache, "Compile everything; neither read nor write the cache");
  c->add_option("--root", args->root, "Directory tree that imports must stay inside (default: the inputs' common directory)");
  c->add_option("--max-lights", args->max_lights, "Largest point-light count to plan for")->check(CLI::Range(1, 16));
  c->add_option("--lights", args->lights, "Scene filter: light counts to build (e.g. 1,2)");
  c->add_option("--precision", args->precisions, "Scene filter: full and/or relaxed")->delimiter(',');
  c->add_option("--targets", args->targets, "Targets: " + target_ids(",") + " (default: all)")->delimiter(',');
  c->add_option("--material", args->materials, "Scene filter: only these materials")->delimiter(',');
  c->add_flag("-q,--quiet", args->quiet, "No progress or summary output");
  return [args] { return run_compile(*args); };
}

}  // namespace glint::cli
