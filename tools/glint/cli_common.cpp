#include "cli_common.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include <fmt/format.h>

#include "console.hpp"

namespace glint::cli {

std::optional<Library> load_library(const std::vector<std::string>& files, SourceFiles* texts) {
  DiagnosticSink sink;
  LoadOptions load;
  SourceSet set = load_sources(files, load, sink);
  Library lib = analyze(set, sink);
  print_diagnostics(sink, &set.texts);
  if (texts) *texts = set.texts;
  if (sink.has_errors()) return std::nullopt;
  return lib;
}

bool parse_numbers(const std::string& s, std::vector<double>& out) {
  out.clear();
  std::stringstream ss(s);
  std::string part;
  while (std::getline(ss, part, ',')) {
    char* end = nullptr;
    double v = std::strtod(part.c_str(), &end);
    // Values go into fp32 uniforms: beyond ±1e30 they would overflow there.
    if (part.empty() || *end != '\0' || !std::isfinite(v) || std::abs(v) > 1e30) return false;
    out.push_back(v);
  }
  return true;
}

bool parse_vec3(const std::string& s, glm::dvec3& out) {
  std::vector<double> v;
  if (!parse_numbers(s, v) || v.size() != 3) return false;
  out = {v[0], v[1], v[2]};
  return true;
}

std::unique_ptr<vk::Context> open_vulkan(const std::string& device, bool validation) {
  std::string error;
  vk::ContextOptions o;
  o.device = device;
  o.validation = validation;
  auto ctx = vk::Context::create(o, error);
  if (!ctx) fmt::print(stderr, "glint: error: {}\n", error);
  return ctx;
}

}  // namespace glint::cli
