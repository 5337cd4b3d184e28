// Stage 6 (--compare-full): the whole sample library, every material and
// every axis, compiled through the same cache into a throw-away package, so
// the report can set the scene's package beside it.
#include <set>

#include "glint/compiler/package.hpp"
#include "stages.hpp"

namespace fs = std::filesystem;

namespace glint::scene_build::stages {
namespace {

// The library's files: as given, else every .glint beside the scene's materials.
std::vector<std::string> library_files(const Run& run, const LoadedScene& scene) {
  if (!run.rq.library.empty()) return run.rq.library;
  std::set<std::string> dirs, found;
  for (const auto& d : scene.rs.draws) dirs.insert(d.instance->material.file.parent_path().string());
  std::error_code ec;
  for (const auto& dir : dirs)
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".glint") found.insert(e.path().string());
  return {found.begin(), found.end()};
}

}  // namespace

std::optional<std::optional<FullLibrary>> full_library(Run& run, const LoadedScene& scene,
                                                        const CompiledScene& compiled, const fs::path& scratch) {
  if (!run.rq.compare_full) return std::optional<FullLibrary>{};
  const auto t0 = Clock::now();
  const AnalyzedSources lib = load_and_analyze(library_files(run, scene));
  if (!lib.ok()) {
    run.fail_all(lib.formatted_errors());
    return std::nullopt;
  }
  std::vector<const Material*> all;
  for (const auto& m : lib.library.materials)
    if (!m.is_abstract) all.push_back(&m);
  const Plan fplan = plan_variants(all, SceneFilter{}, compiled.plan_options);
  FullLibrary f;
  for (const auto& m : fplan.materials) f.space += m.space;
  BuildOptions fbo = compiled.build_options;
  fbo.progress = [&](size_t done, size_t total, const Variant&) { run.progress("full library", done, total); };
  BuildStats stats;
  DiagnosticSink sink;
  const std::vector<VariantArtifacts> artifacts = build_variants(fplan, fbo, stats, sink);
  PackageInput in;
  in.library = &lib.library;
  in.plan = &fplan;
  in.artifacts = &artifacts;
  in.options = fbo.compile;
  in.max_lights = compiled.plan_options.max_lights;
  if (sink.has_errors() || !write_package(scratch, in, sink)) {
    for (const auto& d : sink.all()) run.fail(format_diagnostic(d, nullptr));
    return std::nullopt;
  }
  f.figures = package_figures(scratch, fplan.variants.size(), artifacts);
  std::error_code ec;
  fs::remove_all(scratch, ec);
  f.seconds = since(t0);
  return std::optional<FullLibrary>{f};
}

}  // namespace glint::scene_build::stages
