// Compiles planned variants: emit GLSL → glslang → spirv-val → spirv-opt →
// spirv-val → SPIRV-Cross per target → reflection, on a thread pool and
// through the on-disk cache. A tool failure here is a glint bug and becomes
// an internal-error diagnostic that names the variant.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "glint/compiler/cache.hpp"
#include "glint/compiler/cross_compile.hpp"
#include "glint/base/diagnostics.hpp"
#include "glint/compiler/planner.hpp"

namespace glint {

struct CompileOptions {
  OptLevel opt = OptLevel::performance;
  std::vector<Target> targets = all_targets();
};

// Everything one variant produces. Blob names: "<target>.<stage>" for
// modules (SPIR-V as little-endian words), "reflection.json".
struct VariantArtifacts {
  bool ok = false;
  Blobs blobs;
};

// Work actually done, so tests can prove a warm rebuild ran no tool.
struct BuildStats {
  std::atomic<size_t> glslang_runs{0};
  std::atomic<size_t> spirv_opt_runs{0};
  std::atomic<size_t> spirv_cross_runs{0};
  std::atomic<size_t> cache_hits{0};
  std::atomic<size_t> cache_misses{0};
  std::atomic<size_t> cache_corrupt{0};
};

struct BuildOptions {
  CompileOptions compile;
  int threads = 0;                             // 0: core count
  std::optional<std::filesystem::path> cache;  // none: no cache
  std::function<void(size_t done, size_t total, const Variant&)> progress;
};

// Compiles one variant with no cache; errors go to `log`.
VariantArtifacts compile_variant(const Variant& v, const CompileOptions& options, BuildStats& stats,
                                 std::string& log);

// Compiles every variant of the plan; result i belongs to plan.variants[i].
std::vector<VariantArtifacts> build_variants(const Plan& plan, const BuildOptions& options, BuildStats& stats,
                                             DiagnosticSink& sink);

// Helpers for SPIR-V stored as bytes.
std::string words_to_bytes(const SpirvWords& words);
SpirvWords bytes_to_words(std::string_view bytes);

// The cache key of a variant under the given options.
std::string variant_cache_key(const Variant& v, const CompileOptions& options);

}  // namespace glint
