// The scene build's stages (runner.cpp reads as their sequence) and the
// state they share. Each stage returns its result, or nothing after putting
// its errors into the run's outcome; none prints.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/compiler/cache.hpp"
#include "glint/compiler/planner.hpp"
#include "glint/compiler/variant_compiler.hpp"
#include "glint/cubemap/cube.hpp"
#include "glint/probes/frame.hpp"
#include "glint/probes/variants.hpp"
#include "glint/runtime/context.hpp"
#include "glint/scene_build/inputs.hpp"
#include "glint/scene_build/runner.hpp"

namespace glint::scene_build::stages {

using json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// What every stage reads and adds to: the request, the outcome, the cache,
// OUT's resolved path, and the Vulkan renderer (created on first use, so a
// build that finds everything cached never opens a device).
class Run {
 public:
  Run(const BuildRequest& request, BuildOutcome& outcome);
  const BuildRequest& rq;
  BuildOutcome& out;
  std::filesystem::path target;  // OUT, absolute, without a trailing separator
  Clock::time_point started = Clock::now();

  void progress(const std::string& stage, size_t done, size_t total) const;
  // Records an error; returns nothing, so a stage can `return run.fail(...)`.
  std::nullopt_t fail(const std::string& message);
  void fail_all(const std::vector<std::string>& messages);
  probes::FrameRenderer& gpu();
  const vk::Context* context() const { return ctx_.get(); }
  bool load_stage(const std::string& key, Blobs& blobs) const;
  void store_stage(const std::string& key, const Blobs& blobs) const;

 private:
  std::optional<Cache> cache_;
  std::unique_ptr<vk::Context> ctx_;
  std::unique_ptr<probes::FrameRenderer> renderer_;
};

// 1. Up to date: OUT holds this build already (its recorded inputs hash to
// the recorded key and its outputs are intact). Reads files only.
std::optional<BuildOutcome> up_to_date(Run& run);
// Whether OUT may be written: empty, missing or an earlier build.
bool may_write_out(Run& run);

// 2. The scene, its materials analysed once, resolved; the input key over
// every file it read.
struct LoadedScene {
  probes::ResolvedScene rs;
  InputKey key;
};
std::optional<LoadedScene> load(Run& run);

// The plan against the memory budget: every probe's capture and bake and
// every view's frame, estimated from their sizes; false (each one over
// named, with its bytes) before any work.
bool fits_budget(Run& run, const BuildPlan& plan);

// 3. Exactly the scene's variants for every target, through the cache, and
// the capture pass's SPIR-V.
struct CompiledScene {
  Plan plan;
  PlanOptions plan_options;
  BuildOptions build_options;
  std::vector<VariantArtifacts> artifacts;  // per plan.variants
  probes::VariantSet variants;              // SPIR-V of every draw and capture variant
  std::vector<Features> capture_features;
  std::map<std::string, std::set<uint64_t>> needed;  // per material: the keys its draws use
  double seconds = 0.0;
};
std::optional<CompiledScene> compile(Run& run, const LoadedScene& scene, const BuildPlan& plan);

// 4. The scene's environment baked, then each probe captured (the
// environment behind it) and baked (only the levels its draws sample), or
// taken from the stage cache. A face that sees nothing but the environment
// is a warning naming the probe.
struct ProbeOutput {
  const ProbePlan* plan = nullptr;
  std::string env_bytes, distance_bytes;      // the KTX2 files
  cube::Chain environment, inverse_distance;  // as the files decode
  std::vector<std::string> previews;          // PNG bytes per level
  double capture_seconds = 0, bake_seconds = 0, bake_full_seconds = -1;
  int full_face_size = 0;
  std::string format;  // "rgba16f", or "rgba32f" when a value lies beyond fp16's range
  std::vector<std::string> warnings;  // faces that see no surface
};
struct BakedProbes {
  std::vector<ProbeOutput> probes;
  // The scene's environment map baked (no distance cube), and its content
  // hash: what each probe's record says it saw.
  std::optional<ProbeOutput> environment;
  std::string environment_hash;
  double capture_seconds = 0, bake_seconds = 0, bake_full_seconds = 0;
};
std::optional<BakedProbes> bake_probes(Run& run, const LoadedScene& scene, const BuildPlan& plan,
                                       const CompiledScene& compiled);

// 5. Every view rendered with the chains as the files hold them, or taken
// from the stage cache.
struct ViewOutput {
  const ViewPlan* plan = nullptr;
  std::string exr, png;
  std::map<std::string, uint64_t> pixels;  // per subject (per draw when the view names none)
};
struct RenderedViews {
  std::vector<ViewOutput> views;
  double seconds = 0.0;
};
std::optional<RenderedViews> render_views(Run& run, const LoadedScene& scene, const BuildPlan& plan,
                                          const CompiledScene& compiled, const BakedProbes& probes);

// A package's figures: variants, module files, bytes, SPIR-V instructions.
struct PackageFigures {
  size_t variants = 0, modules = 0;
  uint64_t bytes = 0, spirv_instructions = 0;
};

// 6. The full sample library compiled into a throw-away package, for the
// report's comparison (--compare-full). Nothing without it.
struct FullLibrary {
  PackageFigures figures;
  uint64_t space = 0;
  double seconds = 0.0;
};
std::optional<std::optional<FullLibrary>> full_library(Run& run, const LoadedScene& scene,
                                                        const CompiledScene& compiled,
                                                        const std::filesystem::path& scratch);

// 7. OUT assembled in a staging sibling (package, probes, views, report)
// and swapped into place.
struct Results {
  const LoadedScene& scene;
  const BuildPlan& plan;
  const CompiledScene& compiled;
  const BakedProbes& probes;
  const RenderedViews& views;
  const std::optional<FullLibrary>& full;
};
bool write_outputs(Run& run, const Results& r);

// Shared by the stages: the SPIR-V bytes a stage key covers, and a
// package's figures.
std::string spirv_of(const probes::CompiledVariant& v);
PackageFigures package_figures(const std::filesystem::path& package, size_t variants,
                               const std::vector<VariantArtifacts>& artifacts);

}  // namespace glint::scene_build::stages
