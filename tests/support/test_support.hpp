// Shared helpers for glint's tests: temporary directories, in-memory
// analysis, running the CLI, and reading files.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "glint/base/diagnostics.hpp"
#include "glint/base/features.hpp"
#include "glint/compiler/sema.hpp"
#include "glint/compiler/variant_compiler.hpp"

#include <map>

#include <nlohmann/json.hpp>

namespace glint::test {

// A fresh directory under the system temp dir, removed on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& rel, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

// Analyses one in-memory file; diagnostics land in `sink`.
Library analyze_text(const std::string& text, DiagnosticSink& sink, const std::string& name = "test.glint");

// True when some diagnostic has this code, contains `substring`, and (when
// line > 0) sits at line:column.
bool has_diagnostic(const DiagnosticSink& sink, DiagCode code, const std::string& substring, uint32_t line = 0,
                    uint32_t column = 0);
std::string dump(const DiagnosticSink& sink);

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};
CommandResult run(const std::string& command);
std::string glint_exe();
std::filesystem::path source_dir();
std::vector<std::string> sample_files();  // materials/*.glint, sorted
std::string read_text(const std::filesystem::path& p);
std::string shell_quote(const std::string& s);

// The sample library analysed, planned (with `filter`) and compiled, plus
// the material that supplies each variant's values.
struct SampleBuild {
  Library library;
  Plan plan;
  std::vector<VariantArtifacts> artifacts;  // per plan.variants
  std::map<uint64_t, const Material*> owner;
};
// Fails the calling test (ADD_FAILURE) on any diagnostic.
SampleBuild build_samples(const SceneFilter& filter = {}, const BuildOptions& options = {});

// A structured sweep over the feature space: every term subset, textured or
// not, four reflection set-ups, with the specular model, light count and
// precision rotating. ~100 consistent variants, every axis value covered.
std::vector<Features> feature_sweep();

// A copy of the bathroom scene (scenes/bathroom.scene.json) in `dir` whose
// paths are absolute, so it can live anywhere, with `edit` applied to its
// JSON. Returns the new scene file.
std::filesystem::path bathroom_copy(const std::filesystem::path& dir,
                                    const std::function<void(nlohmann::json&)>& edit);

// Deletes a material's only variant from the package in `dir` (its manifest
// entries and its fragment modules), as a broken or stale package would
// lack it. Returns the deleted key ("" when the material has not exactly one).
std::string delete_variant(const std::filesystem::path& dir, const std::string& material);

}  // namespace glint::test
