#include "scene_common.hpp"

#include <cstdio>

#include <fmt/format.h>

namespace glint::cli {

std::optional<probes::ResolvedScene> load_resolved_scene(const std::string& file) {
  std::vector<std::string> errors;
  std::optional<probes::ResolvedScene> rs;
  if (auto s = scene::load_scene(file, errors)) rs = probes::resolve_scene(std::move(*s), errors);
  for (const auto& e : errors) {
    // Material diagnostics arrive formatted with their source quote.
    if (!e.empty() && e.back() == '\n') std::fputs(e.c_str(), stderr);
    else fmt::print(stderr, "glint: error: {}\n", e);
  }
  if (!errors.empty()) return std::nullopt;
  return rs;
}

}  // namespace glint::cli
