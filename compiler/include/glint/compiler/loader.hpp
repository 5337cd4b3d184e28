// Loader: reads the .glint files named on the command line and, transitively,
// the files they import. Imports resolve relative to the importing file and
// may not leave the root directory; cycles and missing files are errors at the
// `import` that caused them.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "glint/compiler/ast.hpp"
#include "glint/base/diagnostics.hpp"
#include "glint/base/files.hpp"

namespace glint {

// Resource limits on what one load may read (docs/language.md, Limits):
// imports nested deeper than this below an input file are E405, and more
// source than this in all loaded files together is E406.
inline constexpr size_t kMaxImportDepth = 64;
inline constexpr size_t kMaxSourceBytes = size_t(64) << 20;

struct LoadOptions {
  // Directory tree that imports must stay inside. Empty: the deepest common
  // directory of the input files.
  std::filesystem::path root;
  // Reads a file; nullopt when it cannot be read. Tests replace it to load
  // from memory.
  std::function<std::optional<std::string>(const std::filesystem::path&)> read_file;
};

struct SourceSet {
  std::vector<ast::File> files;                // in load order
  std::vector<std::filesystem::path> paths;    // canonical path per file
  std::vector<std::vector<size_t>> imports;    // direct imports per file
  std::vector<bool> is_input;                  // named on the command line
  SourceFiles texts;                           // for quoting in diagnostics
  std::filesystem::path root;                  // canonical source-tree root
};

SourceSet load_sources(const std::vector<std::string>& inputs, const LoadOptions& options,
                       DiagnosticSink& sink);

}  // namespace glint
