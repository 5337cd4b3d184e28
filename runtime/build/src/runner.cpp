#include "glint/build/runner.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <set>

#include <fmt/format.h>

#include "glint/baker/cube_io.hpp"
#include "glint/baker/lobe.hpp"
#include "glint/build/inputs.hpp"
#include "glint/build/report.hpp"
#include "glint/compiler/atomic_file.hpp"
#include "glint/compiler/cache.hpp"
#include "glint/compiler/hash.hpp"
#include "glint/compiler/loader.hpp"
#include "glint/compiler/package.hpp"
#include "glint/compiler/variant_compiler.hpp"
#include "glint/cubemap/ktx2.hpp"
#include "glint/probes/capture.hpp"
#include "glint/probes/frame.hpp"
#include "glint/runtime/image_io.hpp"
#include "glint/runtime/renderer.hpp"

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace glint::build {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

uint64_t chain_texels(int size, int levels, const std::vector<bool>* mask) {
  uint64_t n = 0;
  for (int l = 1; l < levels; ++l)
    if (!mask || (*mask)[size_t(l)]) n += 6ull * uint64_t(cube::level_size(size, l)) * uint64_t(cube::level_size(size, l));
  return n;
}

std::string mask_text(const std::vector<int>& levels) {
  std::string s;
  for (int l : levels) s += (s.empty() ? "" : " ") + std::to_string(l);
  return s;
}

std::string spirv_of(const probes::CompiledVariant& v) {
  return words_to_bytes(v.vertex) + words_to_bytes(v.fragment);
}

// The recorded outputs of an earlier build, all present with their bytes.
bool outputs_intact(const fs::path& out, const json& report) {
  if (!report.contains("outputs")) return false;
  for (const auto& o : report["outputs"]) {
    const auto bytes = read_file_bytes(out / o["path"].get<std::string>());
    if (!bytes || bytes->size() != o["bytes"].get<size_t>() || content_hash(*bytes) != o["hash"].get<std::string>())
      return false;
  }
  return true;
}

std::optional<json> read_json(const fs::path& p) {
  const auto bytes = read_file_bytes(p);
  if (!bytes) return std::nullopt;
  json j = json::parse(*bytes, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

uint64_t directory_bytes(const fs::path& dir, size_t* files_under_modules = nullptr) {
  uint64_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.is_regular_file()) {
      n += e.file_size();
      if (files_under_modules && e.path().parent_path().filename() == "modules") ++*files_under_modules;
    }
  return n;
}

// A package's figures: variants, module files, bytes, SPIR-V instructions.
struct PackageFigures {
  size_t variants = 0, modules = 0;
  uint64_t bytes = 0, spirv_instructions = 0;
};

uint64_t spirv_instructions(const std::vector<VariantArtifacts>& artifacts) {
  uint64_t n = 0;
  for (const auto& a : artifacts)
    for (const char* s : {"spv.vert", "spv.frag"})
      if (auto it = a.blobs.find(s); it != a.blobs.end())
        n += probes::function_instruction_count(bytes_to_words(it->second));
  return n;
}

json figures_json(const PackageFigures& f) {
  return json{{"variants", f.variants}, {"modules", f.modules}, {"package_bytes", f.bytes},
              {"spirv_instructions", f.spirv_instructions}};
}

struct Run {
  const BuildRequest& rq;
  BuildOutcome& out;
  std::optional<Cache> cache;
  std::unique_ptr<vk::Context> ctx;
  std::unique_ptr<probes::FrameRenderer> renderer;

  void progress(const std::string& stage, size_t done, size_t total) const {
    if (rq.progress) rq.progress(stage, done, total);
  }
  bool fail(const std::string& m) {
    out.errors.push_back(m);
    return false;
  }
  probes::FrameRenderer* gpu() {
    if (renderer) return renderer.get();
    std::string error;
    ctx = vk::Context::create({false, rq.device}, error);
    if (!ctx) throw std::runtime_error("cannot create a Vulkan context: " + error);
    renderer = std::make_unique<probes::FrameRenderer>(*ctx);
    return renderer.get();
  }
  bool load_stage(const std::string& key, Blobs& blobs) const {
    return cache && cache->load(key, blobs) == Cache::Lookup::hit;
  }
  void store_stage(const std::string& key, const Blobs& blobs) const {
    std::string ignore;  // a stage cache that cannot be written only costs the next build time
    if (cache) cache->store(key, blobs, ignore);
  }
};

}  // namespace

std::string options_text(const BuildRequest& r) {
  return fmt::format("quality={} max_probe={} view_scale={} method={} compare_full={} library={}",
                     r.settings.probe_quality, r.settings.max_probe_size, r.settings.view_scale, r.method,
                     r.compare_full, fmt::join(r.library, ","));
}

BuildOutcome run_build(const BuildRequest& rq) {
  BuildOutcome out;
  Run run{rq, out, {}, {}, {}};
  if (rq.cache) run.cache.emplace(*rq.cache);
  const auto t_start = Clock::now();
  fs::path target = fs::absolute(rq.out).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();

  // 1. Up to date? Only files are read: no Vulkan, no image module.
  const std::optional<InputKey> key = input_key(rq.scene, options_text(rq));
  std::error_code ec;
  const bool out_exists = fs::exists(target, ec);
  std::optional<json> previous = out_exists ? read_json(target / "report.json") : std::nullopt;
  if (out_exists && !fs::is_empty(target, ec) && !(previous && previous->contains("glint_build"))) {
    run.fail(fmt::format("{}: refusing to overwrite: the directory exists and is not a glint build output (no "
                         "report.json); choose another -o or empty it", rq.out.string()));
    return out;
  }
  if (key && previous && previous->value("/inputs/key"_json_pointer, std::string()) == key->key &&
      outputs_intact(target, *previous)) {
    out.ok = out.up_to_date = true;
    out.report = *previous;
    if (auto t = read_json(target / "timings.json")) out.timings = *t;
    return out;
  }

  try {
    // 2. The scene's materials first, so their errors read file:line:col:
    // error: with the source quoted; then the scene, resolved.
    if (key && !key->materials.empty()) {
      DiagnosticSink msink;
      SourceSet set = load_sources(key->materials, LoadOptions{}, msink);
      analyze(set, msink);
      if (msink.has_errors()) {
        for (const auto& d : msink.all())
          if (d.severity == Severity::error) out.errors.push_back(format_diagnostic(d, &set.texts));
        return out;
      }
    }
    std::vector<std::string> errors;
    std::optional<probes::ResolvedScene> rs;
    if (auto s = scene::load_scene(rq.scene, errors)) rs = probes::resolve_scene(std::move(*s), errors);
    if (!errors.empty() || !rs) {
      out.errors = errors;
      if (out.errors.empty()) out.errors.push_back(rq.scene.string() + ": cannot load the scene");
      return out;
    }
    if (!key) {
      run.fail(rq.scene.string() + ": cannot read the scene file");
      return out;
    }
    const BuildPlan plan = plan_build(*rs, rq.settings);

    // 3. Exactly the scene's variants, every target, through the cache.
    const auto t_compile = Clock::now();
    std::vector<const Material*> used;
    std::map<std::string, std::set<uint64_t>> needed;
    for (const auto& d : plan.draws) needed[d.material].insert(d.key);
    for (const auto& [name, keys] : needed) used.push_back(rs->library.find(name));
    SceneFilter filter;
    filter.keys = plan.keys;
    PlanOptions po;
    po.max_lights = std::max(kDefaultMaxLights, rs->scene.policy.max_lights);
    const Plan vplan = plan_variants(used, filter, po);
    BuildOptions bo;
    bo.cache = rq.cache;
    bo.threads = rq.threads;
    bo.progress = [&](size_t done, size_t total, const Variant&) { run.progress("compile", done, total); };
    BuildStats stats;
    DiagnosticSink sink;
    const std::vector<VariantArtifacts> artifacts = build_variants(vplan, bo, stats, sink);
    if (sink.has_errors()) {
      for (const auto& d : sink.all()) out.errors.push_back(format_diagnostic(d, nullptr));
      return out;
    }
    out.work.variants_compiled += stats.cache_misses + stats.cache_corrupt + (rq.cache ? 0 : vplan.variants.size());
    probes::VariantSet variants;
    for (size_t i = 0; i < vplan.variants.size(); ++i) variants.adopt(vplan.variants[i].features, artifacts[i].blobs);
    std::string error;
    const std::vector<Features> capture_features = probes::capture_variants(*rs, 0);
    if (!variants.build(capture_features, rq.cache, rq.threads, error)) return run.fail("internal error: " + error), out;
    out.work.variants_compiled += variants.compiled();
    const double compile_seconds = since(t_compile);

    // 4. Probes: captured and baked (only the levels draws sample), or from the stage cache.
    bake::FilterOptions base_filter;
    base_filter.method = *bake::parse_method(rq.method);
    base_filter.threads = rq.threads;
    base_filter.gloss_scale = rq.settings.gloss_scale;
    base_filter.gloss_bias = rq.settings.gloss_bias;
    std::string capture_spirv;
    {
      std::map<uint64_t, const probes::CompiledVariant*> by_key;
      for (const auto& f : capture_features) by_key.emplace(f.key(), &variants.at(f));
      for (const auto& [k, v] : by_key) capture_spirv += spirv_of(*v);
    }
    struct ProbeOut {
      const ProbePlan* plan;
      std::string env_bytes, distance_bytes;
      cube::Chain environment, inverse_distance;  // as the files decode
      std::vector<std::string> previews;          // PNG bytes per level
      double capture_seconds = 0, bake_seconds = 0, bake_full_seconds = -1;
      int full_face_size = 0;
      std::string format;  // "rgba16f", or "rgba32f" when a value lies beyond fp16's range
    };
    std::vector<ProbeOut> probe_out;
    double capture_seconds = 0, bake_seconds = 0, bake_full_seconds = 0;
    bool bake_full_measured = rq.compare_full;
    for (size_t pi = 0; pi < plan.probes.size(); ++pi) {
      const ProbePlan& pp = plan.probes[pi];
      ProbeOut po_;
      po_.plan = &pp;
      po_.full_face_size = rq.settings.max_probe_size > 0 ? std::min(pp.probe->face_size, rq.settings.max_probe_size)
                                                          : pp.probe->face_size;
      probes::CaptureOptions co;
      co.face_size = pp.face_size;
      co.levels = pp.levels;
      co.filter = base_filter;
      co.filter.level_mask = pp.mask;
      co.filter.layout = pp.layout;
      const std::string stage_key = Hasher{}
                                        .add("glint-build-capture-v3")
                                        .add(key->content)
                                        .add(pp.name)
                                        .add(fmt::format("{} {} {}", pp.face_size, pp.levels, mask_text(pp.baked)))
                                        .add(rq.method)
                                        .add(capture_spirv)
                                        .hex();
      Blobs blobs;
      const bool hit = run.load_stage(stage_key, blobs) && blobs.count("environment.ktx2") &&
                       blobs.count("distance.ktx2") && blobs.count("meta.json");
      if (hit) {
        po_.env_bytes = blobs["environment.ktx2"];
        po_.distance_bytes = blobs["distance.ktx2"];
        const json meta = json::parse(blobs["meta.json"]);
        po_.capture_seconds = meta["capture_seconds"];
        po_.bake_seconds = meta["bake_seconds"];
        po_.format = meta["format"];
        for (int l = 0; l < pp.levels; ++l) po_.previews.push_back(blobs[fmt::format("level{}.png", l)]);
      } else {
        probes::FrameRenderer* r = run.gpu();
        probes::CaptureOptions cop = co;
        cop.progress = [&](const std::string& stage, size_t done, size_t total) {
          run.progress(stage + " " + pp.name, done, total);
        };
        probes::Capture cap = probes::capture_probe(*r, *rs, variants, *pp.probe, cop);
        cube::Ktx2Options k;
        k.format = cube::smallest_format(cube::check_range(cap.environment));
        po_.format = k.format == cube::Ktx2Format::rgba16f ? "rgba16f" : "rgba32f";
        k.key_values = probes::capture_key_values(*pp.probe, co, false);
        po_.env_bytes = cube::encode_ktx2(cap.environment, k);
        cube::Ktx2Options kd;
        kd.format = cube::Ktx2Format::rgba32f;
        kd.key_values = probes::capture_key_values(*pp.probe, co, true);
        po_.distance_bytes = cube::encode_ktx2(cap.inverse_distance, kd);
        po_.capture_seconds = cap.capture_seconds;
        po_.bake_seconds = cap.bake_seconds;
        ++out.work.probes_captured;
        out.work.levels_baked += pp.baked.size() - 1;
      }
      std::map<std::string, std::string> kv;
      if (!cube::decode_ktx2(po_.env_bytes, po_.environment, kv, error) ||
          !cube::decode_ktx2(po_.distance_bytes, po_.inverse_distance, kv, error))
        return run.fail("internal error: a probe's chain does not decode: " + error), out;
      if (!hit) {
        for (int l = 0; l < pp.levels; ++l) {
          std::string png;
          const fs::path shown = fmt::format("report/probes/{}/level{}.png", pp.name, l);
          if (!vk::encode_image(shown, bake::cross_image(po_.environment.levels[size_t(l)], bake::CrossLayout::horizontal),
                                png, error))
            return run.fail(error), out;
          po_.previews.push_back(std::move(png));
        }
        Blobs b{{"environment.ktx2", po_.env_bytes},
                {"distance.ktx2", po_.distance_bytes},
                {"meta.json", json{{"capture_seconds", po_.capture_seconds}, {"bake_seconds", po_.bake_seconds},
                                   {"format", po_.format}}.dump()}};
        for (int l = 0; l < pp.levels; ++l) b[fmt::format("level{}.png", l)] = po_.previews[size_t(l)];
        run.store_stage(stage_key, b);
      }
      if (rq.compare_full) {
        // The full chain, measured now: the probe's own face size, every level filtered.
        probes::CaptureOptions full;
        full.face_size = po_.full_face_size;
        full.filter = base_filter;
        full.filter.layout = probe_layout(po_.full_face_size, rq.settings);
        full.progress = [&](const std::string& stage, size_t done, size_t total) {
          run.progress(stage + " " + pp.name + " (full chain)", done, total);
        };
        probes::Capture cap = probes::capture_probe(*run.gpu(), *rs, variants, *pp.probe, full);
        po_.bake_full_seconds = cap.bake_seconds;
        bake_full_seconds += cap.bake_seconds;
      }
      capture_seconds += po_.capture_seconds;
      bake_seconds += po_.bake_seconds;
      probe_out.push_back(std::move(po_));
      run.progress("probes", pi + 1, plan.probes.size());
    }

    // 5. Views, rendered with the chains as the files hold them.
    const auto t_render = Clock::now();
    struct ViewOut {
      const ViewPlan* plan;
      std::string exr, png;
    };
    std::vector<ViewOut> view_out;
    std::map<std::string, const ProbeOut*> probe_by_name;
    for (const auto& p : probe_out) probe_by_name[p.plan->name] = &p;
    for (size_t vi = 0; vi < plan.views.size(); ++vi) {
      const ViewPlan& vp = plan.views[vi];
      const std::vector<probes::SceneDraw> draws = probes::view_draws(*rs, *vp.view);
      Hasher h;
      h.add("glint-build-view-v2").add(key->content).add(vp.name).add(fmt::format("{}x{}", vp.width, vp.height));
      for (const auto& d : draws) {
        h.add(spirv_of(variants.at(d.features)));
        if (d.reflective() && d.probe) h.add(content_hash(probe_by_name.at(d.probe->name)->env_bytes));
      }
      const std::string stage_key = h.hex();
      ViewOut vo{&vp, {}, {}};
      Blobs blobs;
      if (run.load_stage(stage_key, blobs) && blobs.count("view.exr") && blobs.count("view.png")) {
        vo.exr = blobs["view.exr"];
        vo.png = blobs["view.png"];
      } else {
        std::vector<probes::DrawItem> items;
        for (const auto& d : draws) {
          probes::DrawItem it;
          it.draw = &d;
          it.variant = &variants.at(d.features);
          if (d.reflective() && d.probe) {
            const ProbeOut& p = *probe_by_name.at(d.probe->name);
            it.environment = &p.environment;
            it.probe = probes::probe_values(*d.probe);
            it.probe.inverse_distance = &p.inverse_distance;
          }
          items.push_back(it);
        }
        const scene::View& v = *vp.view;
        vk::Camera cam{v.eye, v.target, v.up, v.fov_degrees};
        probes::FrameView fv;
        fv.width = vp.width;
        fv.height = vp.height;
        fv.view_proj = cam.view_proj(fv.width, fv.height);
        fv.eye = v.eye;
        probes::SceneFrame frame = run.gpu()->render(items, fv);
        if (!vk::encode_image(fmt::format("views/{}.exr", vp.name), frame.color, vo.exr, error) ||
            !vk::encode_image(fmt::format("views/{}.png", vp.name), frame.color, vo.png, error))
          return run.fail(error), out;
        run.store_stage(stage_key, {{"view.exr", vo.exr}, {"view.png", vo.png}});
        ++out.work.views_rendered;
      }
      view_out.push_back(std::move(vo));
      run.progress("views", vi + 1, plan.views.size());
    }
    const double render_seconds = since(t_render);

    // 6. OUT, assembled in a temporary sibling.
    fs::create_directories(target.parent_path(), ec);
    remove_stale_temporaries(target.parent_path(), target.filename().string());
    const fs::path staging = temporary_sibling(target);
    struct Cleanup {
      fs::path p;
      ~Cleanup() {
        std::error_code e;
        if (!p.empty()) fs::remove_all(p, e);
      }
    } cleanup{staging};
    std::vector<std::pair<std::string, std::string>> files;  // relative path, bytes (besides the package)
    PackageScene ps;
    ps.scene = rs->scene.file.filename().string();
    for (const auto& [name, t] : rs->scene.textures)
      ps.textures.push_back({name, t.file, t.srgb ? "srgb" : "linear", t.image.width, t.image.height});
    for (const auto& p : probe_out) {
      const ProbePlan& pp = *p.plan;
      PackageProbe pk;
      pk.name = pp.name;
      pk.file = fmt::format("../probes/{}.ktx2", pp.name);
      pk.file_hash = content_hash(p.env_bytes);
      files.emplace_back(fmt::format("probes/{}.ktx2", pp.name), p.env_bytes);
      if (pp.distance) {
        pk.distance_file = fmt::format("../probes/{}-distance.ktx2", pp.name);
        pk.distance_hash = content_hash(p.distance_bytes);
        files.emplace_back(fmt::format("probes/{}-distance.ktx2", pp.name), p.distance_bytes);
      }
      pk.format = p.format;
      pk.face_size = pp.face_size;
      pk.levels = pp.levels;
      pk.levels_baked = pp.baked;
      pk.gloss_scale = rq.settings.gloss_scale;
      pk.gloss_bias = rq.settings.gloss_bias;
      pk.exponents = pp.layout.exponents;  // the texel layout (probe_layout); the descriptor carries its table
      pk.lod = pp.layout.lod.components();
      const reference::ProbeValues v = probes::probe_values(*pp.probe);
      pk.center = v.center;
      pk.box_min = v.box_min;
      pk.box_max = v.box_max;
      pk.radius = v.radius;
      pk.offset_distance = v.offset_distance;
      ps.probes.push_back(pk);
      for (int l = 0; l < pp.levels; ++l)
        files.emplace_back(fmt::format("report/probes/{}/level{}.png", pp.name, l), p.previews[size_t(l)]);
    }
    for (const auto& d : plan.draws)
      ps.draws.push_back({d.label(), d.material, d.key, d.features.lights,
                          precision_name(d.features.precision), d.probe});
    for (const auto& v : view_out) {
      files.emplace_back(fmt::format("views/{}.exr", v.plan->name), v.exr);
      files.emplace_back(fmt::format("views/{}.png", v.plan->name), v.png);
    }
    PackageInput pin;
    pin.library = &rs->library;
    pin.plan = &vplan;
    pin.artifacts = &artifacts;
    pin.options = bo.compile;
    pin.max_lights = po.max_lights;
    pin.scene = &ps;
    DiagnosticSink out_sink;
    fs::create_directories(staging, ec);
    if (!write_package(staging / "package", pin, out_sink)) {
      for (const auto& d : out_sink.all()) out.errors.push_back(format_diagnostic(d, nullptr));
      return out;
    }
    PackageFigures scene_fig;
    scene_fig.variants = vplan.variants.size();
    scene_fig.bytes = directory_bytes(staging / "package", &scene_fig.modules);
    scene_fig.spirv_instructions = spirv_instructions(artifacts);

    // 7. The full library, for comparison (same run, same cache).
    std::optional<PackageFigures> full_fig;
    uint64_t full_space = 0;
    double full_seconds = 0;
    if (rq.compare_full) {
      const auto t_full = Clock::now();
      std::vector<std::string> lib = rq.library;
      if (lib.empty()) {
        std::set<std::string> dirs, found;
        for (const auto& d : rs->draws) dirs.insert(d.instance->material.file.parent_path().string());
        for (const auto& dir : dirs)
          for (const auto& e : fs::directory_iterator(dir, ec))
            if (e.path().extension() == ".glint") found.insert(e.path().string());
        lib.assign(found.begin(), found.end());
      }
      DiagnosticSink lsink;
      SourceSet set = load_sources(lib, LoadOptions{}, lsink);
      Library library = analyze(set, lsink);
      if (lsink.has_errors()) {
        for (const auto& d : lsink.all())
          if (d.severity == Severity::error) out.errors.push_back(format_diagnostic(d, &set.texts));
        return out;
      }
      std::vector<const Material*> all;
      for (const auto& m : library.materials)
        if (!m.is_abstract) all.push_back(&m);
      const Plan fplan = plan_variants(all, SceneFilter{}, po);
      for (const auto& m : fplan.materials) full_space += m.space;
      BuildOptions fbo = bo;
      fbo.progress = [&](size_t done, size_t total, const Variant&) { run.progress("full library", done, total); };
      BuildStats fstats;
      DiagnosticSink fsink;
      const std::vector<VariantArtifacts> fart = build_variants(fplan, fbo, fstats, fsink);
      if (fsink.has_errors()) {
        for (const auto& d : fsink.all()) out.errors.push_back(format_diagnostic(d, nullptr));
        return out;
      }
      const fs::path tmp = temporary_sibling(staging);
      PackageInput fin;
      fin.library = &library;
      fin.plan = &fplan;
      fin.artifacts = &fart;
      fin.options = fbo.compile;
      fin.max_lights = po.max_lights;
      if (!write_package(tmp, fin, fsink)) {
        for (const auto& d : fsink.all()) out.errors.push_back(format_diagnostic(d, nullptr));
        return out;
      }
      PackageFigures f;
      f.variants = fplan.variants.size();
      f.bytes = directory_bytes(tmp, &f.modules);
      f.spirv_instructions = spirv_instructions(fart);
      fs::remove_all(tmp, ec);
      full_fig = f;
      full_seconds = since(t_full);
    }

    // 8. The report: deterministic figures only (timings go to timings.json).
    json report;
    report["glint_build"] = 1;
    report["scene"] = rs->scene.file.filename().string();
    report["inputs"] = json{{"key", key->key}, {"files", key->files.size()}};
    report["options"] = json{{"probe_quality", rq.settings.probe_quality},
                             {"max_probe_size", rq.settings.max_probe_size},
                             {"view_scale", rq.settings.view_scale},
                             {"method", rq.method},
                             {"compare_full", rq.compare_full}};
    json funnel = json::array();
    uint64_t space = 0, valid = 0;
    for (const auto& m : vplan.materials) {
      funnel.push_back(json{{"material", m.material}, {"space", m.space}, {"valid", m.valid},
                            {"needed", needed[m.material].size()}});
      space += m.space;
      valid += m.valid;
    }
    report["funnel"] = funnel;
    report["totals"] = json{{"materials", vplan.materials.size()}, {"space", space}, {"valid", valid},
                            {"needed", plan.keys.size()},
                            {"space_per_needed", plan.keys.empty() ? 0.0 : double(space) / double(plan.keys.size())}};
    json scene_j = figures_json(scene_fig);
    uint64_t texels_baked = 0, texels_full = 0;
    size_t levels_baked = 0, levels_total = 0, levels_full = 0;
    json probes_j = json::array();
    for (const auto& p : probe_out) {
      const ProbePlan& pp = *p.plan;
      const uint64_t tb = chain_texels(pp.face_size, pp.levels, &pp.mask);
      const int full_levels = probe_layout(p.full_face_size, rq.settings).levels();
      const uint64_t tf = chain_texels(p.full_face_size, full_levels, nullptr);
      texels_baked += tb;
      texels_full += tf;
      levels_baked += pp.baked.size();
      levels_total += size_t(pp.levels);
      levels_full += size_t(full_levels);
      json previews = json::array();
      for (int l = 0; l < pp.levels; ++l) previews.push_back(fmt::format("report/probes/{}/level{}.png", pp.name, l));
      probes_j.push_back(json{{"name", pp.name},
                              {"file", fmt::format("probes/{}.ktx2", pp.name)},
                              {"distance_file", pp.distance ? fmt::format("probes/{}-distance.ktx2", pp.name) : ""},
                              {"format", p.format},
                              {"face_size", pp.face_size},
                              {"full_face_size", p.full_face_size},
                              {"sharpest_gloss", pp.sharpest_gloss},
                              {"mirror", pp.mirror},
                              {"levels", pp.levels},
                              {"levels_baked", pp.baked},
                              {"texels_baked", tb},
                              {"texels_full", tf},
                              {"users", pp.users},
                              {"previews", previews}});
    }
    scene_j["probes"] = probe_out.size();
    scene_j["levels_baked"] = levels_baked;
    scene_j["levels_total"] = levels_total;
    scene_j["levels_full"] = levels_full;
    scene_j["texels_baked"] = texels_baked;
    scene_j["texels_full"] = texels_full;
    report["scene_build"] = scene_j;
    if (full_fig) {
      json f = figures_json(*full_fig);
      f["space"] = full_space;
      f["texels"] = texels_full;
      report["full_library"] = f;
    }
    json draws_j = json::array();
    for (const auto& d : plan.draws)
      draws_j.push_back(json{{"name", d.label()},
                             {"material", d.material},
                             {"key", key_hex(d.key)},
                             {"variant", d.features.name()},
                             {"lights", d.features.lights},
                             {"precision", precision_name(d.features.precision)},
                             {"probe", d.probe},
                             {"levels", d.levels}});
    report["draws"] = draws_j;
    report["probes"] = probes_j;
    json views_j = json::array();
    for (const auto& v : view_out)
      views_j.push_back(json{{"name", v.plan->name},
                             {"width", v.plan->width},
                             {"height", v.plan->height},
                             {"exr", fmt::format("views/{}.exr", v.plan->name)},
                             {"png", fmt::format("views/{}.png", v.plan->name)}});
    report["views"] = views_j;

    json timings;
    timings["note"] = "wall-clock seconds of the run that produced this directory; the only file of a build "
                      "that is not deterministic";
    timings["compile_seconds"] = compile_seconds;
    timings["capture_seconds"] = capture_seconds;
    timings["bake_seconds"] = bake_seconds;
    if (bake_full_measured) timings["bake_full_seconds"] = bake_full_seconds;
    timings["render_seconds"] = render_seconds;
    if (rq.compare_full) timings["full_library_seconds"] = full_seconds;
    if (run.ctx) timings["device"] = run.ctx->device_name();
    timings["work"] = json{{"variants_compiled", out.work.variants_compiled},
                           {"probes_captured", out.work.probes_captured},
                           {"levels_baked", out.work.levels_baked},
                           {"views_rendered", out.work.views_rendered}};

    const std::string html = report_html(report);
    files.emplace_back("report.html", html);
    // The outputs the up-to-date check verifies: every file but report.json and timings.json.
    std::vector<std::pair<std::string, std::string>> listed;
    for (const auto& e : fs::recursive_directory_iterator(staging / "package", ec))
      if (e.is_regular_file()) {
        const std::string rel = fs::relative(e.path(), staging).generic_string();
        listed.emplace_back(rel, *read_file_bytes(e.path()));
      }
    for (const auto& f : files) listed.push_back(f);
    std::sort(listed.begin(), listed.end());
    json outputs = json::array();
    for (const auto& [rel, bytes] : listed)
      outputs.push_back(json{{"path", rel}, {"bytes", bytes.size()}, {"hash", content_hash(bytes)}});
    report["outputs"] = outputs;
    files.emplace_back("report.json", report.dump(2) + "\n");
    timings["total_seconds"] = since(t_start);
    files.emplace_back("timings.json", timings.dump(2) + "\n");
    for (const auto& [rel, bytes] : files) {
      const fs::path p = staging / rel;
      fs::create_directories(p.parent_path(), ec);
      if (!write_file_atomic(p, bytes, error, WriteOptions{rq.out / rel, false})) return run.fail(error), out;
    }
    if (!swap_directory_into_place(staging, target, error, rq.out)) return run.fail(error), out;
    cleanup.p.clear();
    out.report = std::move(report);
    out.timings = std::move(timings);
    out.ok = true;
  } catch (const std::exception& e) {
    out.errors.push_back(fmt::format("{}: build failed: {}", rq.scene.string(), e.what()));
    out.ok = false;
  }
  return out;
}

}  // namespace glint::build
