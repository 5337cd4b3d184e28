// glint: the material-pipeline CLI. Subcommands are registered here; each
// lives in its own file.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "commands.hpp"
#include "heap.hpp"
#include "glint/compiler/version.hpp"

int main(int argc, char** argv) {
  glint::cli::prepare_heap();
  CLI::App app{"glint: compiles materials into shader permutations for every target"};
  app.require_subcommand(1);
  app.set_version_flag("--version", fmt::format("glint {}", glint::version()));
  glint::cli::Runner compile = glint::cli::add_compile_command(app);
  glint::cli::Runner render = glint::cli::add_render_command(app);
  glint::cli::Runner verify = glint::cli::add_verify_command(app);
  glint::cli::Runner bake = glint::cli::add_bake_command(app);
  glint::cli::Runner capture = glint::cli::add_capture_command(app);
  glint::cli::Runner probes = glint::cli::add_probes_command(app);
  glint::cli::Runner build = glint::cli::add_build_command(app);
  glint::cli::Runner check = glint::cli::add_check_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : glint::cli::kExitUsage;
  }
  // A library exception reaching here is a glint bug; say so, never abort.
  try {
    if (app.got_subcommand("compile")) return compile();
    if (app.got_subcommand("render")) return render();
    if (app.got_subcommand("verify")) return verify();
    if (app.got_subcommand("bake")) return bake();
    if (app.got_subcommand("capture")) return capture();
    if (app.got_subcommand("probes")) return probes();
    if (app.got_subcommand("build")) return build();
    if (app.got_subcommand("check")) return check();
  } catch (const std::exception& e) {
    fmt::print(stderr, "glint: internal error: {}\n", e.what());
    return glint::cli::kExitInternal;
  }
  return glint::cli::kExitUsage;
}
