#include "cli_common.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "console.hpp"
#include "glint/base/budget.hpp"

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

bool parse_numbers(const std::string& s, std::vector<double>& out, std::string* why) {
  out.clear();
  auto bad = [&](std::string reason) {
    if (why) *why = std::move(reason);
    return false;
  };
  if (s.empty()) return bad("no value: expected numbers separated by ','");
  size_t at = 0;
  for (;;) {
    const size_t comma = s.find(',', at);
    const std::string part = s.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(part.c_str(), &end);
    if (part.empty()) return bad(fmt::format("'{}' has an empty component", s));
    if (end == part.c_str() || *end != '\0') return bad(fmt::format("'{}' is not a number", part));
    if (!std::isfinite(v) && errno != ERANGE) return bad(fmt::format("'{}' is not a finite number", part));
    // Values go into fp32 uniforms: beyond ±1e30 they would overflow there.
    if (!std::isfinite(v) || std::abs(v) > 1e30)
      return bad(fmt::format("'{}' is out of the fp32 range glint uses (magnitude at most 1e30)", part));
    out.push_back(v);
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return true;
}

bool parse_vec3(const std::string& s, glm::dvec3& out, std::string* why) {
  std::vector<double> v;
  if (!parse_numbers(s, v, why)) return false;
  if (v.size() != 3) {
    if (why) *why = fmt::format("expected x,y,z, got {} value{}", v.size(), v.size() == 1 ? "" : "s");
    return false;
  }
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

cube::Ktx2Format choose_cube_format(const std::string& option, const cube::Chain& chain, const std::string& what,
                                    bool quiet) {
  if (option == "rgba32f") return cube::Ktx2Format::rgba32f;
  const cube::RangeCheck range = cube::check_range(chain);
  if (option == "auto") return cube::smallest_format(range);
  if (range.clipped && !quiet)
    fmt::print(stderr,
               "glint: warning: {}: {} channel values are beyond fp16's ±{} (largest {:.6g}) and were clipped by "
               "--format rgba16f; --format auto or rgba32f keeps them\n",
               what, range.clipped, cube::kHalfMax, range.max_abs);
  return cube::Ktx2Format::rgba16f;
}

namespace {

// -j N: a whole number of threads in 0..256 (0: core count). CLI11's range
// check alone calls 'abc' out of range.
CLI::Validator jobs_validator() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        int n = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
        if (s.empty() || ec == std::errc::invalid_argument || end != s.data() + s.size())
          return fmt::format("'{}' is not a whole number of worker threads", s);
        if (ec != std::errc{} || n < 0 || n > 256)
          return fmt::format("{} worker threads is outside 0..256 (0: one per core)", s);
        return "";
      },
      "0..256");
}

}  // namespace

CLI::Option* add_budget_option(CLI::App* command, uint64_t& budget) {
  budget = default_memory_budget();
  return command
      ->add_option_function<std::string>(
          "--memory-budget",
          [&budget](const std::string& text) {
            const auto b = parse_bytes(text);
            if (!b) throw CLI::ValidationError("--memory-budget", "'" + text + "' is not a size (16G, 512M, 1000000)");
            budget = *b;
          },
          "The most one capture, bake or render may need, e.g. 16G (default: $GLINT_MEMORY_BUDGET, else 8G)")
      ->type_name("BYTES");
}

CLI::Option* add_jobs_option(CLI::App* command, int& jobs) {
  return command->add_option("-j,--jobs,--threads", jobs, "Worker threads (0: one per core); output does not depend on it")
      ->check(jobs_validator());
}

}  // namespace glint::cli
