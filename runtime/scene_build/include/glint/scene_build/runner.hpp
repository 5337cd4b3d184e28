// The scene build (`glint build SCENE -o OUT`): plans the scene
// (plan.hpp), compiles exactly its variants for every target through the
// cache, captures and bakes exactly the probes its reflective draws sample
// (only the levels they can read), renders every view, and writes OUT —
// package/, probes/, views/, report.json, report.html, timings.json —
// assembled in a temporary sibling and swapped in. Incremental on two
// levels: an OUT whose recorded inputs still hash to its recorded key is
// left alone before any material is parsed, any Vulkan context exists or
// the image module loads; otherwise captures and views are looked up in a
// stage cache keyed by their inputs (the variants' SPIR-V included). Never
// prints: progress goes to a callback, problems into the outcome.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/base/budget.hpp"
#include "glint/scene_build/plan.hpp"

namespace glint::scene_build {

struct BuildRequest {
  std::filesystem::path scene;
  std::filesystem::path out;
  PlanSettings settings;
  std::optional<std::filesystem::path> cache;  // compile and stage cache; none: no cache
  int threads = 0;
  std::string device;                 // Vulkan device, as --device
  std::string method = "fast";        // baker method
  // The most one capture or one view may need (budget.hpp); the build is
  // refused before any work when one would need more.
  uint64_t memory_budget = default_memory_budget();
  // Also a full-library build (every material of `library`, every axis, into
  // a temporary directory) and full chains, measured in the same run.
  bool compare_full = false;
  std::vector<std::string> library;   // .glint files; empty: every .glint beside the scene's materials
  std::function<void(const std::string& stage, size_t done, size_t total)> progress;
};

// Work this run did (all zero for an up-to-date OUT).
struct Work {
  size_t variants_compiled = 0, probes_captured = 0, levels_baked = 0, views_rendered = 0;
};

struct BuildOutcome {
  bool ok = false;
  bool up_to_date = false;            // OUT matched its inputs: nothing was written
  Work work;
  std::vector<std::filesystem::path> inputs;  // every file the build read (the depfile's dependencies)
  std::vector<std::string> errors;    // formatted ("file:line:col: error: ..." for materials)
  // What the build noticed but did not refuse (glTF data no material takes,
  // a probe face that sees nothing): report.json's "warnings", so an
  // up-to-date build still says them.
  std::vector<std::string> warnings;
  nlohmann::ordered_json report;      // OUT/report.json
  nlohmann::ordered_json timings;     // OUT/timings.json (of the run that produced OUT)
};

BuildOutcome run_build(const BuildRequest& request);

// The option text the input key covers (everything that changes outputs).
std::string options_text(const BuildRequest& request);

}  // namespace glint::scene_build
