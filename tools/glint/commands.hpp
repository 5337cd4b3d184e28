// Subcommands of the glint CLI. Each registers its options on the app and
// returns the function that runs it (exit code).
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace glint::cli {

using Runner = std::function<int()>;

Runner add_compile_command(CLI::App& app);
Runner add_render_command(CLI::App& app);
Runner add_verify_command(CLI::App& app);
Runner add_bake_command(CLI::App& app);
Runner add_capture_command(CLI::App& app);
Runner add_probes_command(CLI::App& app);
Runner add_check_command(CLI::App& app);
Runner add_build_command(CLI::App& app);

// Exit codes, documented in docs/cli.md.
inline constexpr int kExitOk = 0;
inline constexpr int kExitUserError = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInternal = 3;

}  // namespace glint::cli
