// `glint verify`: renders every selected variant on Vulkan (validation layer
// on), compares its pixels with the CPU reference, prints the error metrics
// per variant and target, writes diff heat maps, and fails on any excess.
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "console.hpp"
#include "glint/compiler/planner.hpp"
#include "glint/compiler/reflection.hpp"
#include "glint/compiler/variant_compiler.hpp"
#include "glint/gl/gl_renderer.hpp"
#include "glint/image/rgba_file.hpp"
#include "glint/runtime/verify.hpp"
#include "glint/runtime/verify_scene.hpp"

namespace fs = std::filesystem;

namespace glint::cli {
namespace {

struct VerifyArgs {
  std::vector<std::string> inputs;
  std::vector<std::string> variants;
  std::vector<std::string> targets{"spv"};
  std::string heatmaps = "glint-verify";
  std::string device;
  bool quiet = false;
};

// The modules of one target, as Vulkan SPIR-V (round-tripped for HLSL/GLSL).
bool modules_for(const std::string& target, const Blobs& b, SpirvWords& vs, SpirvWords& fs, std::string& log) {
  if (target == "spv") {
    vs = bytes_to_words(b.at("spv.vert"));
    fs = bytes_to_words(b.at("spv.frag"));
    return true;
  }
  ProgramSpirv p = target == "glsl330" ? glsl330_program_to_spirv(b.at("glsl330.vert"), b.at("glsl330.frag"))
                                       : hlsl_program_to_spirv(b.at(target + ".vert"), b.at(target + ".frag"));
  log = p.log;
  vs = p.vertex;
  fs = p.fragment;
  return p.ok;
}

int run_verify(const VerifyArgs& a) {
  std::vector<std::string> targets;
  for (const auto& t : a.targets) {
    if (t == "spv") targets.push_back("spv");
    else if (t == "hlsl") targets.insert(targets.end(), {"hlsl50", "hlsl60"});
    else if (t == "glsl") targets.push_back("glsl330");
    else if (t == "gl") targets.insert(targets.end(), {"gl-essl300", "gl-glsl330"});
    else if (t == "all") targets.insert(targets.end(), {"spv", "hlsl50", "hlsl60", "glsl330", "gl-essl300", "gl-glsl330"});
    else return fmt::print(stderr, "glint: error: unknown --target '{}': expected spv, hlsl, glsl, gl or all\n", t), kExitUsage;
  }
  auto lib = load_library(a.inputs);
  if (!lib) return kExitUserError;
  SceneFilter filter;
  if (!a.variants.empty()) {
    filter.keys.emplace();
    for (const auto& k : a.variants) filter.keys->insert(std::strtoull(k.c_str(), nullptr, 16));
  }
  Plan plan = plan_variants(lib->buildable(), filter);
  if (plan.variants.empty()) return fmt::print(stderr, "glint: error: no variant selected\n"), kExitUserError;
  std::map<uint64_t, const Material*> owner;
  for (const auto& [key, name] : first_material_per_variant(plan)) owner[key] = lib->find(name);

  DiagnosticSink sink;
  BuildStats stats;
  BuildOptions build;
  build.cache = Cache::default_dir();
  auto artifacts = build_variants(plan, build, stats, sink);
  print_diagnostics(sink, nullptr);
  if (sink.has_errors()) return kExitInternal;

  auto ctx = open_vulkan(a.device, true);
  if (!ctx) return kExitUserError;
  if (std::error_code ec; !fs::create_directories(a.heatmaps, ec) && ec)
    return fmt::print(stderr, "glint: error: --heatmaps {}: {}\n", a.heatmaps, ec.message()), kExitUserError;
  vk::VerificationScene scene;
  std::unique_ptr<gl::Context> gl_es, gl_core;  // opened on first use
  size_t failed = 0, checked = 0;
  fmt::print("{:<16} {:<44} {:<8} {:>9} {:>9} {:>9} {:>7} {:>10}  result\n", "key", "variant", "target", "max abs",
             "max rel", "RMSE", "PSNR", "over/px");
  for (size_t i = 0; i < plan.variants.size(); ++i) {
    const Variant& v = plan.variants[i];
    for (const auto& target : targets) {
      SpirvWords vs, fs;
      std::string log;
      ++checked;
      // GL targets draw the GL source on a GL driver; the AOVs come from the
      // SPIR-V draw of the same variant.
      const bool on_gl = target.rfind("gl-", 0) == 0;
      if (!modules_for(on_gl ? "spv" : target, artifacts[i].blobs, vs, fs, log)) {
        fmt::print("{:<16} {:<44} {:<8} round trip failed: {}\n", key_hex(v.key), v.name, target, log);
        ++failed;
        continue;
      }
      vk::Draw d = scene.draw(vs, fs, reflect_variant(vs, fs), vk::material_values(*owner[v.key]));
      vk::Comparison c;
      ImageRGBA heat;
      try {
        vk::Frame frame = vk::render(*ctx, d);
        if (on_gl) {
          const bool es = target == "gl-essl300";
          auto& gl_ctx = es ? gl_es : gl_core;
          if (!gl_ctx) {
            std::string error;
            gl_ctx = gl::Context::create(es, error);
            if (!gl_ctx) throw std::runtime_error(error);
          }
          const std::string id = es ? "essl300" : "glsl330";
          frame.color = gl::render(*gl_ctx, d, artifacts[i].blobs.at(id + ".vert"), artifacts[i].blobs.at(id + ".frag"));
        }
        c = vk::compare(frame, d, v.features, vk::tolerance_for(v.features.precision), &heat);
      } catch (const std::exception& e) {
        fmt::print("{:<16} {:<44} {:<8} render failed: {}\n", key_hex(v.key), v.name, target, e.what());
        ++failed;
        continue;
      }
      failed += !c.passed();
      fmt::print("{:<16} {:<44} {:<8} {:>9.3g} {:>9.3g} {:>9.3g} {:>7.1f} {:>4}/{:<5}  {}\n", key_hex(v.key), v.name,
                 target, c.max_abs, c.max_rel, c.rmse, c.psnr, c.over, c.pixels, c.passed() ? "ok" : "FAIL");
      // Heat map: the error in units of the absolute tolerance, so 1.0
      // (white in the PNG) is the limit.
      const double tol = vk::tolerance_for(v.features.precision).abs;
      for (auto& p : heat.pixels) p = glm::vec4(glm::vec3(float(p.x / tol)), 1.0f);
      std::string error, base = fmt::format("{}/{}.{}", a.heatmaps, v.name, target);
      if (!image::write_image(base + ".heat.exr", heat, error) || !image::write_image(base + ".heat.png", heat, error))
        fmt::print(stderr, "glint: warning: {}\n", error);
    }
  }
  for (const auto& msg : ctx->validation_messages()) fmt::print(stderr, "glint: {}\n", msg);
  if (!ctx->validation_messages().empty()) ++failed;
  fmt::print("glint verify on {}: {} of {} checks passed; heat maps in {}\n", ctx->device_name(), checked - failed,
             checked, a.heatmaps);
  return failed ? kExitUserError : kExitOk;
}

}  // namespace

Runner add_verify_command(CLI::App& app) {
  auto a = std::make_shared<VerifyArgs>();
  CLI::App* c = app.add_subcommand("verify", "Render every variant on Vulkan and compare with the CPU reference");
  c->add_option("inputs", a->inputs, "Material files (.glint)")->required();
  c->add_option("--variant", a->variants, "Only these variant keys (hex)")->delimiter(',');
  c->add_option("--target", a->targets,
                "spv; hlsl (5.0 + 6.0 via glslang); glsl (330 via glslang); gl (ES 300 + 330 on a GL driver); all")
      ->delimiter(',');
  c->add_option("--heatmaps", a->heatmaps, "Directory for diff heat maps (default ./glint-verify)");
  c->add_option("--device", a->device, "Vulkan device: index or name substring");
  return [a] { return run_verify(*a); };
}

}  // namespace glint::cli
