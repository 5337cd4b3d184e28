// Helpers shared by the CLI subcommands: loading materials, Vulkan start-up
// and small value parsers. Every failure prints one message and yields an
// exit code.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/vec3.hpp>

#include "glint/compiler/sema.hpp"
#include "glint/cubemap/ktx2.hpp"
#include "glint/runtime/context.hpp"

namespace glint::cli {

// Loads and analyses the files; prints diagnostics. nullopt on any error.
std::optional<Library> load_library(const std::vector<std::string>& files, SourceFiles* texts = nullptr);

// "x,y,z" → vector; false on anything else, with `why` (when given) saying
// what is wrong with the value: not a number, not finite (nan, inf), out of
// the fp32 range (magnitude above 1e30), an empty component, or for
// parse_vec3 the wrong count.
bool parse_vec3(const std::string& s, glm::dvec3& out, std::string* why = nullptr);

// -j/--jobs N (and its older spelling --threads): worker threads, a whole
// number in 0..256, 0 for one per core. Every command that runs threads
// takes it the same way; no output depends on it.
CLI::Option* add_jobs_option(CLI::App* command, int& jobs);

// --memory-budget BYTES ("16G", "512M"): the most one capture, bake or
// render may need (glint/base/budget.hpp); default $GLINT_MEMORY_BUDGET, else 8 GiB.
CLI::Option* add_budget_option(CLI::App* command, uint64_t& budget);
bool parse_numbers(const std::string& s, std::vector<double>& out, std::string* why = nullptr);

// Vulkan context or a printed error (naming the package to install).
std::unique_ptr<vk::Context> open_vulkan(const std::string& device, bool validation);

// The --format of a cube output: "auto" picks the smallest float format
// that holds `chain` (docs/baking.md, "Output range"); an explicit rgba16f
// that clips values prints a warning with their count and the largest
// value (unless quiet). `what` names the output in the message.
cube::Ktx2Format choose_cube_format(const std::string& option, const cube::Chain& chain, const std::string& what,
                                    bool quiet);
// The baker's methods, as --method accepts them (bake, capture, build).
inline const std::vector<std::string> kBakeMethods = {"exact", "cone", "fast", "importance", "vulkan", "fit"};

inline constexpr const char* kCubeFormatHelp =
    "auto (default: rgba16f unless a value is past fp16's 65504, then rgba32f), rgba16f or rgba32f";

}  // namespace glint::cli
