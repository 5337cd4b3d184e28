// Stage 4: the scene's environment baked, then every probe a reflective draw
// samples, captured from C with the environment behind it and baked (only
// the levels its draws can read), or taken from the stage cache; with
// --compare-full, also the probe's full chain, measured in the same run.
#include <fmt/format.h>

#include "glint/baker/cube_io.hpp"
#include "glint/baker_vulkan/filter_vulkan.hpp"
#include "glint/base/files.hpp"
#include "glint/base/hash.hpp"
#include "glint/image/image_file.hpp"
#include "glint/probes/environment.hpp"
#include "glint/cubemap/ktx2.hpp"
#include "glint/image/rgba_file.hpp"
#include "glint/probes/capture.hpp"
#include "out_paths.hpp"
#include "stages.hpp"

namespace glint::scene_build::stages {
namespace {

std::string levels_text(const std::vector<int>& levels) {
  std::string s;
  for (int l : levels) s += (s.empty() ? "" : " ") + std::to_string(l);
  return s;
}

// The stage key of a probe's capture: the scene's inputs, the probe, its
// chain's shape, the method and the SPIR-V of every capture variant.
std::string capture_key(const LoadedScene& scene, const ProbePlan& pp, const std::string& method,
                        const std::string& capture_spirv, const std::string& environment) {
  return Hasher{}
      .add("glint-build-capture-v4")
      .add(environment)
      .add(scene.key.content)
      .add(pp.name)
      .add(fmt::format("{} {} {}", pp.face_size, pp.levels, levels_text(pp.baked)))
      .add(method)
      .add(capture_spirv)
      .hex();
}

bool from_cache(const Blobs& blobs, const ProbePlan& pp, ProbeOutput& po) {
  if (!blobs.count("environment.ktx2") || !blobs.count("distance.ktx2") || !blobs.count("meta.json")) return false;
  po.env_bytes = blobs.at("environment.ktx2");
  po.distance_bytes = blobs.at("distance.ktx2");
  const nlohmann::json meta = nlohmann::json::parse(blobs.at("meta.json"));
  po.capture_seconds = meta["capture_seconds"];
  po.bake_seconds = meta["bake_seconds"];
  po.format = meta["format"];
  po.warnings = meta.value("warnings", std::vector<std::string>{});
  for (int l = 0; l < pp.levels; ++l) po.previews.push_back(blobs.at(fmt::format("level{}.png", l)));
  return true;
}

// Captures and bakes the probe and encodes its files.
void capture(Run& run, const LoadedScene& scene, const CompiledScene& compiled, const ProbePlan& pp,
             const probes::CaptureOptions& co, const std::string& environment, ProbeOutput& po) {
  probes::CaptureOptions cop = co;
  cop.progress = [&](const std::string& stage, size_t done, size_t total) {
    run.progress(stage + " " + pp.name, done, total);
  };
  probes::Capture cap = probes::capture_probe(run.gpu(), scene.rs, compiled.variants, *pp.probe, cop);
  static const char* kFaces[] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  for (int f = 0; f < 6; ++f)
    if (cap.covered[size_t(f)] == 0)
      po.warnings.push_back(fmt::format("{}: probe '{}': warning: its {} face sees no surface, only {}",
                                        run.rq.scene.string(), pp.name, kFaces[f],
                                        co.background ? "the environment" : "black (the scene has no environment)"));
  cube::Ktx2Options k;
  k.format = cube::smallest_format(cube::check_range(cap.environment));
  po.format = k.format == cube::Ktx2Format::rgba16f ? "rgba16f" : "rgba32f";
  k.key_values = probes::capture_key_values(*pp.probe, co, false, environment);
  po.env_bytes = cube::encode_ktx2(cap.environment, k);
  cube::Ktx2Options kd;
  kd.format = cube::Ktx2Format::rgba32f;
  kd.key_values = probes::capture_key_values(*pp.probe, co, true, environment);
  po.distance_bytes = cube::encode_ktx2(cap.inverse_distance, kd);
  po.capture_seconds = cap.capture_seconds;
  po.bake_seconds = cap.bake_seconds;
  ++run.out.work.probes_captured;
  run.out.work.levels_baked += pp.baked.size() - 1;
}

// The PNG preview of every level, from the chain as the file decodes.
bool encode_previews(Run& run, const ProbePlan& pp, ProbeOutput& po) {
  for (int l = 0; l < pp.levels; ++l) {
    std::string png, error;
    const std::filesystem::path shown = pp.probe ? preview_file(pp.name, l) : environment_preview(l);
    if (!image::encode_image(shown, bake::cross_image(po.environment.levels[size_t(l)], bake::CrossLayout::horizontal),
                             png, error))
      return run.fail(error), false;
    po.previews.push_back(std::move(png));
  }
  return true;
}

Blobs cache_entry(const ProbePlan& pp, const ProbeOutput& po) {
  Blobs b{{"environment.ktx2", po.env_bytes},
          {"distance.ktx2", po.distance_bytes},
          {"meta.json", nlohmann::json{{"capture_seconds", po.capture_seconds},
                                       {"bake_seconds", po.bake_seconds},
                                       {"format", po.format},
                                       {"warnings", po.warnings}}
                            .dump()}};
  for (int l = 0; l < pp.levels; ++l) b[fmt::format("level{}.png", l)] = po.previews[size_t(l)];
  return b;
}

// The environment's chain, read and filtered (only the levels its draws
// read, level 0 always: the captures' and views' background).
bool bake_environment(Run& run, const scene::Environment& env, const ProbePlan& pp, const bake::FilterOptions& base,
                      const std::string& hash, ProbeOutput& po) {
  bake::FilterOptions fo = base;
  fo.level_mask = pp.mask;
  fo.layout = pp.layout;
  fo.progress = [&](size_t done, size_t total) { run.progress("bake environment", done, total); };
  std::string error;
  auto baked = probes::bake_environment(env, pp.face_size, pp.levels, fo, error);
  if (!baked) return run.fail(fmt::format("{}: environment: {}", run.rq.scene.string(), error)), false;
  if (baked->negatives)
    po.warnings.push_back(fmt::format("{}: environment: warning: {} texels with negative values clamped to 0",
                                      env.label, baked->negatives));
  cube::Ktx2Options k;
  k.format = cube::smallest_format(cube::check_range(baked->chain));
  po.format = k.format == cube::Ktx2Format::rgba16f ? "rgba16f" : "rgba32f";
  std::string levels;
  for (int l : bake::baked_levels(fo, pp.levels)) levels += (levels.empty() ? "" : " ") + std::to_string(l);
  k.key_values = {{"KTXwriter", "glint"},
                  {"glint.content", "radiance"},
                  {"glint.environment", env.label},
                  {"glint.environment.hash", hash},
                  {"glint.levels_baked", levels}};
  k.key_values.merge(bake::chain_key_values(fo, bake::chain_layout(fo, pp.levels)));
  po.env_bytes = cube::encode_ktx2(baked->chain, k);
  po.bake_seconds = baked->seconds;
  run.out.work.levels_baked += pp.baked.size() - 1;
  return true;
}

// The environment from the stage cache or baked, decoded as its file holds it.
std::optional<ProbeOutput> environment_output(Run& run, const LoadedScene& scene, const ProbePlan& pp,
                                              const bake::FilterOptions& base, std::string& hash) {
  const scene::Environment& env = *scene.rs.scene.environment;
  std::string error;
  const auto h = probes::environment_hash(env, error);
  if (!h) return run.fail(fmt::format("{}: environment: {}", run.rq.scene.string(), error));
  hash = *h;
  ProbeOutput po;
  po.plan = &pp;
  po.full_face_size = pp.face_size;
  const std::string key = Hasher{}
                              .add("glint-build-environment-v1")
                              .add(hash)
                              .add(fmt::format("{} {} {}", pp.face_size, pp.levels, levels_text(pp.baked)))
                              .add(run.rq.method)
                              .hex();
  Blobs blobs;
  const bool hit = run.load_stage(key, blobs) && from_cache(blobs, pp, po);
  if (!hit && !bake_environment(run, env, pp, base, hash, po)) return std::nullopt;
  std::map<std::string, std::string> kv;
  if (!cube::decode_ktx2(po.env_bytes, po.environment, kv, error))
    return run.fail("internal error: the environment's chain does not decode: " + error);
  if (!hit) {
    if (!encode_previews(run, pp, po)) return std::nullopt;
    run.store_stage(key, cache_entry(pp, po));
  }
  return po;
}

}  // namespace

std::optional<BakedProbes> bake_probes(Run& run, const LoadedScene& scene, const BuildPlan& plan,
                                       const CompiledScene& compiled) {
  const BuildRequest& rq = run.rq;
  bake::FilterOptions base_filter;
  base_filter.method = *bake::parse_method(rq.method);
  base_filter.vulkan = bake::filter_vulkan;
  base_filter.threads = rq.threads;
  base_filter.gloss = rq.settings.gloss;
  std::string capture_spirv;
  {
    std::map<uint64_t, const probes::CompiledVariant*> by_key;
    for (const auto& f : compiled.capture_features) by_key.emplace(f.key(), &compiled.variants.at(f));
    for (const auto& [k, v] : by_key) capture_spirv += spirv_of(*v);
  }
  BakedProbes out;
  if (plan.environment) {
    out.environment = environment_output(run, scene, *plan.environment, base_filter, out.environment_hash);
    if (!out.environment) return std::nullopt;
    out.bake_seconds += out.environment->bake_seconds;
    const auto& w = out.environment->warnings;
    run.out.warnings.insert(run.out.warnings.end(), w.begin(), w.end());
  }
  const cube::Chain* background = out.environment ? &out.environment->environment : nullptr;
  for (size_t pi = 0; pi < plan.probes.size(); ++pi) {
    const ProbePlan& pp = plan.probes[pi];
    ProbeOutput po;
    po.plan = &pp;
    po.full_face_size = rq.settings.max_probe_size > 0 ? std::min(pp.probe->face_size, rq.settings.max_probe_size)
                                                       : pp.probe->face_size;
    probes::CaptureOptions co;
    co.face_size = pp.face_size;
    co.levels = pp.levels;
    co.filter = base_filter;
    co.filter.level_mask = pp.mask;
    co.filter.layout = pp.layout;
    co.background = background;
    const std::string stage_key = capture_key(scene, pp, rq.method, capture_spirv, out.environment_hash);
    Blobs blobs;
    const bool hit = run.load_stage(stage_key, blobs) && from_cache(blobs, pp, po);
    // A failure inside the capture (a device allocation) names the probe.
    if (!hit) try {
        capture(run, scene, compiled, pp, co, out.environment_hash, po);
      } catch (const std::exception& e) {
        return run.fail(fmt::format("{}: probe '{}': {}", rq.scene.string(), pp.name, e.what()));
      }
    std::map<std::string, std::string> kv;
    std::string error;
    if (!cube::decode_ktx2(po.env_bytes, po.environment, kv, error) ||
        !cube::decode_ktx2(po.distance_bytes, po.inverse_distance, kv, error))
      return run.fail("internal error: a probe's chain does not decode: " + error);
    if (!hit) {
      if (!encode_previews(run, pp, po)) return std::nullopt;
      run.store_stage(stage_key, cache_entry(pp, po));
    }
    if (rq.compare_full) {
      // The full chain, measured now: the probe's own face size, every level filtered.
      probes::CaptureOptions full;
      full.face_size = po.full_face_size;
      full.filter = base_filter;
      full.filter.layout = probe_layout(po.full_face_size, rq.settings);
      full.background = background;
      full.progress = [&](const std::string& stage, size_t done, size_t total) {
        run.progress(stage + " " + pp.name + " (full chain)", done, total);
      };
      const probes::Capture cap = probes::capture_probe(run.gpu(), scene.rs, compiled.variants, *pp.probe, full);
      po.bake_full_seconds = cap.bake_seconds;
      out.bake_full_seconds += cap.bake_seconds;
    }
    out.capture_seconds += po.capture_seconds;
    out.bake_seconds += po.bake_seconds;
    run.out.warnings.insert(run.out.warnings.end(), po.warnings.begin(), po.warnings.end());
    out.probes.push_back(std::move(po));
    run.progress("probes", pi + 1, plan.probes.size());
  }
  return out;
}

}  // namespace glint::scene_build::stages
