// The compiled Vulkan modules of a set of variants, built in-process through
// the compiler's cache: what the capture pass and the probes report draw
// with. Only SPIR-V is produced (no cross-compiled targets are needed here).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/compiler/cache.hpp"
#include "glint/base/features.hpp"
#include "glint/compiler/shader_tools.hpp"

namespace glint::probes {

struct CompiledVariant {
  Features features;
  SpirvWords vertex, fragment;
  nlohmann::json reflection;
  size_t fragment_instructions = 0;  // instructions inside the fragment module's functions
};

class VariantSet {
 public:
  // Compiles every distinct feature set (on `threads` workers, through the
  // cache when given). Errors (a glint bug) go to `error`.
  bool build(const std::vector<Features>& features, const std::optional<std::filesystem::path>& cache, int threads,
             std::string& error);
  // Adds a variant compiled elsewhere (build_variants' artifacts with a
  // SPIR-V target), so a build that compiles every target compiles once.
  void adopt(const Features& f, const Blobs& blobs);
  const CompiledVariant& at(const Features& f) const;  // throws if it was not built
  size_t size() const { return variants_.size(); }
  size_t compiled() const { return compiled_; }  // variants that were not cache hits

 private:
  std::map<uint64_t, CompiledVariant> variants_;
  size_t compiled_ = 0;
};

// Instructions between OpFunction and OpFunctionEnd of a SPIR-V module: the
// code a shader runs, without its declarations.
size_t function_instruction_count(const SpirvWords& words);

}  // namespace glint::probes
