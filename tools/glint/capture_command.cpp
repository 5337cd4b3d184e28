// `glint capture`: one probe of a scene rendered into a cube on Vulkan from
// its centre, its gloss chain baked, written as KTX2 (and the captured
// inverse distance for depth corrections).
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "cli_common.hpp"
#include "glint/base/budget.hpp"
#include "commands.hpp"
#include "console.hpp"
#include "layout_option.hpp"
#include "glint/baker/cube_io.hpp"
#include "glint/baker_vulkan/filter_vulkan.hpp"
#include "glint/base/atomic_file.hpp"
#include "glint/compiler/cache.hpp"
#include "glint/cubemap/ktx2.hpp"
#include "glint/probes/capture.hpp"
#include "glint/probes/environment.hpp"
#include "scene_common.hpp"

namespace fs = std::filesystem;

namespace glint::cli {
namespace {

struct CaptureArgs {
  std::string scene, probe, output, distance, preview;
  int size = 0, levels = 0, bounces = 0, threads = 0;
  uint64_t memory_budget = 0;
  std::string format = "auto";
  std::string method = "fast";
  std::string layout = "texel";
  std::string device;
  bool quiet = false;
};

int fail(const std::string& m) { return fmt::print(stderr, "glint: error: {}\n", m), kExitUserError; }

int run_capture(const CaptureArgs& a) {
  if (fs::path(a.output).extension() != ".ktx2") return fail(fmt::format("-o {}: expected a .ktx2 file", a.output));
  if (!a.distance.empty() && fs::path(a.distance).extension() != ".ktx2")
    return fail(fmt::format("--distance {}: expected a .ktx2 file", a.distance));
  if (a.size < 0 || a.size > 4096 || (a.size & (a.size - 1)))
    return fail(fmt::format("--size {}: expected a power of two up to 4096", a.size));
  if (a.bounces < 0 || a.bounces > 8) return fail(fmt::format("--bounces {} is outside 0..8", a.bounces));
  auto rs = load_resolved_scene(a.scene);
  if (!rs) return kExitUserError;
  const scene::Probe* probe = rs->scene.find_probe(a.probe);
  if (!probe) {
    std::string names;
    for (const auto& p : rs->scene.probes) names += (names.empty() ? "" : ", ") + p.name;
    return fail(fmt::format("{}: no probe named '{}' (the scene has: {})", a.scene, a.probe,
                            names.empty() ? "none" : names));
  }
  probes::CaptureOptions o;
  o.face_size = a.size;
  o.levels = a.levels;
  o.bounces = a.bounces;
  o.filter.method = *bake::parse_method(a.method);
  o.filter.vulkan = bake::filter_vulkan;
  o.filter.threads = a.threads;
  const int size = a.size ? a.size : probe->face_size;
  if (const std::string over = over_budget(fmt::format("probe '{}' ({}² faces, captured and baked)", probe->name, size),
                                           probes::capture_bytes(size), a.memory_budget);
      !over.empty())
    return fail(over);
  if (o.levels < 0 || o.levels > cube::max_levels(size))
    return fail(fmt::format("--levels {} is outside 1..{} (log2({}) + 1)", o.levels, cube::max_levels(size), size));
  o.filter.layout = choose_layout(a.layout, size, a.levels, o.filter.gloss, o.filter.lobe);
  o.levels = o.filter.layout->levels();
  Progress progress("capture", a.quiet);
  o.progress = [&](const std::string& stage, size_t done, size_t total) { progress.update(done, total, stage); };

  probes::VariantSet variants;
  std::string error;
  if (!variants.build(probes::capture_variants(*rs, a.bounces), Cache::default_dir(), a.threads, error))
    return fmt::print(stderr, "glint: internal error: {}\n", error), kExitInternal;
  auto ctx = open_vulkan(a.device, false);
  if (!ctx) return kExitUserError;
  std::optional<probes::BakedEnvironment> environment;  // behind the room, as glint build captures
  if (!probes::background_of(rs->scene, environment, error)) return fail(error);
  o.background = environment ? &environment->chain : nullptr;
  std::string environment_hash;  // what the cube records it saw, as glint build's do
  if (environment) {
    const auto h = probes::environment_hash(*rs->scene.environment, error);
    if (!h) return fail(error);
    environment_hash = *h;
  }
  probes::FrameRenderer renderer(*ctx);
  probes::Capture cap = probes::capture_probe(renderer, *rs, variants, *probe, o);
  progress.finish();

  cube::Ktx2Options k;
  k.format = choose_cube_format(a.format, cap.environment, a.output, a.quiet);
  k.key_values = probes::capture_key_values(*probe, o, false, environment_hash);
  // Every output as one set (OutputSet): all or none.
  OutputSet outputs;
  if (!outputs.add(a.output, cube::encode_ktx2(cap.environment, k), error)) return fail(error);
  if (!a.distance.empty()) {
    cube::Ktx2Options kd;
    kd.format = cube::Ktx2Format::rgba32f;  // inverse distances need fp32's precision
    kd.key_values = probes::capture_key_values(*probe, o, true, environment_hash);
    if (!outputs.add(a.distance, cube::encode_ktx2(cap.inverse_distance, kd), error)) return fail(error);
  }
  if (!a.preview.empty() && !bake::add_previews(a.preview, cap.environment, 0.0, outputs, error)) return fail(error);
  if (!outputs.commit(error)) return fail(error);
  if (!a.quiet)
    fmt::print("glint: probe '{}' at ({}, {}, {}) -> {} ({}², {} levels; capture {:.2f} s, bake {:.2f} s){}\n",
               probe->name, probe->center.x, probe->center.y, probe->center.z, a.output, cap.environment.size(),
               cap.environment.level_count(), cap.capture_seconds, cap.bake_seconds,
               a.distance.empty() ? "" : ", distance -> " + a.distance);
  return kExitOk;
}

}  // namespace

Runner add_capture_command(CLI::App& app) {
  auto a = std::make_shared<CaptureArgs>();
  CLI::App* c = app.add_subcommand("capture", "Capture a scene's reflection probe into a gloss-blurred KTX2 cube chain");
  c->add_option("scene", a->scene, "Scene file (.scene.json, docs/scene.md)")->required();
  c->add_option("--probe", a->probe, "Probe name")->required();
  c->add_option("-o,--output", a->output, "Output .ktx2")->required();
  c->add_option("--distance", a->distance, "Also write the inverse distance 1/|X - C| per texel (.ktx2, RGBA32F)");
  c->add_option("--size", a->size, "Face size of level 0 (default: the probe's)");
  c->add_option("--levels", a->levels,
                "Mip levels (linear: default log2(size) + 1; texel: at most this many, default down to gloss 0)");
  c->add_option("--layout", a->layout, kLayoutHelp)->check(CLI::IsMember({"texel", "linear"}));
  c->add_option("--bounces", a->bounces,
                "0 (default): reflective surfaces show their local colour; N: they show the previous bounce's capture");
  c->add_option("--method", a->method, "Baker method: fast (default), cone, importance, vulkan, fit, exact")
      ->check(CLI::IsMember(kBakeMethods));
  c->add_option("--format", a->format, kCubeFormatHelp)->check(CLI::IsMember({"auto", "rgba16f", "rgba32f"}));
  c->add_option("--preview", a->preview, "Also write sRGB PNG previews of every level to DIR");
  add_jobs_option(c, a->threads);
  add_budget_option(c, a->memory_budget);
  c->add_option("--device", a->device, "Vulkan device: index or name substring");
  c->add_flag("-q,--quiet", a->quiet, "No progress or summary");
  return [a] { return run_capture(*a); };
}

}  // namespace glint::cli
