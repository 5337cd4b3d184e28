// Semantic analysis: resolves inheritance across the loaded files, checks
// names, types and constant ranges, and produces the resolved Material model.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "glint/compiler/loader.hpp"
#include "glint/compiler/material.hpp"

namespace glint {

// Bases above one material at most (E315): docs/language.md, Limits.
inline constexpr size_t kMaxInheritanceDepth = 64;

struct Library {
  std::vector<Material> materials;  // every well-formed material, sorted by name
  // Materials to build: concrete (not abstract) ones defined in input files.
  std::vector<const Material*> buildable() const;
  const Material* find(std::string_view name) const;
  std::vector<std::string> build_names;
  std::filesystem::path root;  // the source tree; the manifest names files relative to it
};

Library analyze(const SourceSet& sources, DiagnosticSink& sink);

// Material files loaded (with their imports) and analysed together, once,
// with everything the front end said about them: what a scene build hands
// to its input key, its binding checks and its resolver, so no file is
// parsed twice.
struct AnalyzedSources {
  SourceSet sources;
  Library library;
  std::vector<Diagnostic> diagnostics;  // errors and warnings, in the order reported
  bool ok() const;
  // Each error as format_diagnostic writes it (`file:line:col: error: ...`
  // with the line quoted).
  std::vector<std::string> formatted_errors() const;
  // The index in sources.paths of a canonical path, or -1.
  int file_index(const std::filesystem::path& canonical) const;
  // The files `index` reads: itself and everything it imports, transitively.
  std::vector<size_t> closure(size_t index) const;
  // The bytes the loader read for each file, by canonical path: what an
  // input key hashes, so no file is read twice.
  std::map<std::filesystem::path, std::string_view> texts_by_path() const;
};
AnalyzedSources load_and_analyze(const std::vector<std::string>& files, const LoadOptions& options = {});

// Convenience for tests and tools: one in-memory file, no imports.
Library analyze_source(std::string_view file, std::string_view text, DiagnosticSink& sink);

}  // namespace glint
