// Semantic analysis: resolves inheritance across the loaded files, checks
// names, types and constant ranges, and produces the resolved Material model.
#pragma once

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

// Convenience for tests and tools: one in-memory file, no imports.
Library analyze_source(std::string_view file, std::string_view text, DiagnosticSink& sink);

}  // namespace glint
