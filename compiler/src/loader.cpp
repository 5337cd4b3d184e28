#include "glint/compiler/loader.hpp"

#include <map>
#include <set>
#include <unordered_map>

#include <fmt/format.h>

#include "glint/compiler/parser.hpp"

namespace fs = std::filesystem;

namespace glint {

namespace {

fs::path canonical_of(const fs::path& p) {
  std::error_code ec;
  fs::path abs = fs::absolute(p, ec);
  fs::path c = fs::weakly_canonical(abs, ec);
  return ec ? abs.lexically_normal() : c;
}

bool is_within(const fs::path& root, const fs::path& p) {
  auto q = p.begin();
  for (auto r = root.begin(); r != root.end(); ++r) {
    if (r->empty()) continue;  // trailing separator: nothing to match
    if (q == p.end() || *r != *q) return false;
    ++q;
  }
  return true;
}

fs::path common_directory(const std::vector<fs::path>& files) {
  if (files.empty()) return fs::current_path();
  fs::path common = files[0].parent_path();
  for (const auto& f : files) {
    fs::path dir = f.parent_path();
    while (!is_within(common, dir)) common = common.parent_path();
  }
  return common;
}

class Loader {
 public:
  Loader(const LoadOptions& opts, DiagnosticSink& sink) : opts_(opts), sink_(sink) {}

  SourceSet run(const std::vector<std::string>& inputs) {
    std::vector<fs::path> canon;
    for (const auto& in : inputs) canon.push_back(canonical_of(in));
    root_ = opts_.root.empty() ? common_directory(canon) : canonical_of(opts_.root);
    for (size_t i = 0; i < inputs.size(); ++i) {
      std::optional<size_t> idx = load(canon[i], inputs[i], SourceLocation{});
      if (idx) set_.is_input[*idx] = true;
    }
    set_.root = root_;
    return std::move(set_);
  }

 private:
  // Depth-first load. `from` is the import statement (empty for inputs).
  std::optional<size_t> load(const fs::path& path, const std::string& display,
                             const SourceLocation& from) {
    if (auto it = index_.find(path.native()); it != index_.end()) {
      if (on_stack_.count(it->second)) {
        std::string chain;
        bool in_cycle = false;
        for (size_t f : stack_) {
          if (f == it->second) in_cycle = true;
          if (in_cycle) chain += set_.files[f].name + " -> ";
        }
        chain += set_.files[it->second].name;
        sink_.error(DiagCode::cyclic_import, from, fmt::format("cyclic import: {}", chain));
        return std::nullopt;
      }
      return it->second;
    }
    const SourceLocation where = from.file.empty() ? SourceLocation{display, 0, 0} : from;
    if (stack_.size() > kMaxImportDepth) {
      // Reported once, at the import one level past the limit; the levels
      // below it are never read.
      sink_.error(DiagCode::import_too_deep, where,
                  fmt::format("imports nested more than {} levels deep below '{}' (the import depth limit)",
                              kMaxImportDepth, set_.files[stack_.front()].name));
      return std::nullopt;
    }
    if (over_budget_) return std::nullopt;
    // A file that would take the load past the source budget is not read.
    std::error_code size_ec;
    const auto on_disk = opts_.read_file ? 0 : fs::file_size(path, size_ec);
    if (!size_ec && on_disk > kMaxSourceBytes - total_bytes_) return source_too_large(where, display);
    auto text = opts_.read_file ? opts_.read_file(path) : read_file_bytes(path);
    if (text && text->size() > kMaxSourceBytes - total_bytes_) return source_too_large(where, display);
    if (text) total_bytes_ += text->size();
    std::error_code exists_ec;
    if (!text && fs::exists(path, exists_ec)) {
      sink_.error(DiagCode::file_read, from.file.empty() ? SourceLocation{display, 0, 0} : from,
                  fmt::format("cannot read '{}': not a readable regular file", display));
      return std::nullopt;
    }
    if (!text) {
      if (from.file.empty())
        sink_.error(DiagCode::file_not_found, {display, 0, 0}, "cannot read material file: no such file");
      else
        sink_.error(DiagCode::file_not_found, from,
                    fmt::format("imported file '{}' not found", display));
      return std::nullopt;
    }
    size_t idx = set_.files.size();
    index_[path.native()] = idx;
    set_.texts.add(display, *text);
    set_.files.push_back(parse_file(display, *text, sink_));
    set_.paths.push_back(path);
    set_.imports.emplace_back();
    set_.is_input.push_back(false);

    stack_.push_back(idx);
    on_stack_.insert(idx);
    // Copy: the recursive loads below grow set_.files.
    std::vector<ast::Import> imports = set_.files[idx].imports;
    for (const auto& imp : imports) {
      fs::path target = canonical_of(path.parent_path() / imp.path);
      if (!is_within(root_, target)) {
        sink_.error(DiagCode::import_escapes_root, imp.loc,
                    fmt::format("import '{}' leaves the source tree '{}'", imp.path, root_.string()));
        continue;
      }
      fs::path shown = (fs::path(display).parent_path() / imp.path).lexically_normal();
      if (auto child = load(target, shown.string(), imp.loc)) set_.imports[idx].push_back(*child);
    }
    on_stack_.erase(idx);
    stack_.pop_back();
    return idx;
  }

  std::optional<size_t> source_too_large(const SourceLocation& where, const std::string& display) {
    over_budget_ = true;
    sink_.error(DiagCode::source_too_large, where,
                fmt::format("'{}' takes the loaded source past {} MiB in total (the source size limit)", display,
                            kMaxSourceBytes >> 20));
    return std::nullopt;
  }

  const LoadOptions& opts_;
  DiagnosticSink& sink_;
  size_t total_bytes_ = 0;
  bool over_budget_ = false;
  fs::path root_;
  SourceSet set_;
  // By the canonical path's text: hashing a string is far cheaper than
  // fs::path's component-wise ordering, and it is looked up once per import.
  std::unordered_map<std::string, size_t> index_;
  std::vector<size_t> stack_;
  std::set<size_t> on_stack_;
};

}  // namespace

SourceSet load_sources(const std::vector<std::string>& inputs, const LoadOptions& options,
                       DiagnosticSink& sink) {
  return Loader(options, sink).run(inputs);
}

}  // namespace glint
