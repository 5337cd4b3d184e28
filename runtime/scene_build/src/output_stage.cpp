// Stage 7: OUT assembled in a staging sibling — the package with the scene
// section, probes/, views/, report/ previews, report.json (deterministic
// figures), report.html and timings.json — and swapped into place.
#include <algorithm>

#include <fmt/format.h>

#include "glint/base/atomic_file.hpp"
#include "glint/base/files.hpp"
#include "glint/base/hash.hpp"
#include "glint/compiler/package.hpp"
#include "glint/scene_build/report.hpp"
#include "out_paths.hpp"
#include "stages.hpp"

namespace fs = std::filesystem;

namespace glint::scene_build::stages {
namespace {

using Files = std::vector<std::pair<std::string, std::string>>;  // relative path, bytes

uint64_t chain_texels(int size, int levels, const std::vector<bool>* mask) {
  uint64_t n = 0;
  for (int l = 1; l < levels; ++l)
    if (!mask || (*mask)[size_t(l)]) n += 6ull * uint64_t(cube::level_size(size, l)) * uint64_t(cube::level_size(size, l));
  return n;
}

json figures_json(const PackageFigures& f) {
  return json{{"variants", f.variants}, {"modules", f.modules}, {"package_bytes", f.bytes},
              {"spirv_instructions", f.spirv_instructions}};
}


// The probe's manifest record: its files (relative to the package), its
// gloss table and its Probe block.
manifest::ProbeRecord probe_record(const ProbeOutput& p, const PlanSettings& settings, const std::string& environment) {
  const ProbePlan& pp = *p.plan;
  manifest::ProbeRecord r;
  r.name = pp.name;
  r.environment = environment;
  r.file = pp.probe ? probe_file(pp.name) : environment_file();
  r.file_hash = content_hash(p.env_bytes);
  if (pp.distance) {
    r.distance_file = distance_file(pp.name);
    r.distance_hash = content_hash(p.distance_bytes);
  }
  r.format = p.format;
  r.face_size = pp.face_size;
  r.levels = pp.levels;
  r.levels_baked = pp.baked;
  r.gloss = settings.gloss;
  r.exponents = pp.layout.exponents;  // the texel layout (probe_layout); the record carries its table
  r.lod = pp.layout.lod;
  if (pp.probe) r.block = probes::probe_values(*pp.probe);
  return r;
}

// A draw's record: its variant and probe, its parameter values and the glTF
// textures it samples (shipped under their content hash).
manifest::DrawRecord draw_record(const DrawPlan& d, PackageScene& ps) {
  manifest::DrawRecord rec{d.label(), d.material, d.key, d.features.lights, d.features.precision, d.probe,
                           d.environment, d.params, {}};
  for (const auto& [term, tex] : d.gltf_textures) {
    manifest::TextureRecord t;
    t.term = term_name(term);
    t.name = "gltf:" + std::string(term == Term::emissive ? "emissive" : "base_color");
    t.sampler = std::string(term_name(term)) + "_texture";
    t.file = "textures/" + content_hash(tex->bytes) + tex->extension;
    t.hash = content_hash(tex->bytes);
    t.color_space = "srgb";
    t.width = tex->image.width;
    t.height = tex->image.height;
    ps.files[t.file] = tex->bytes;
    rec.textures.push_back(std::move(t));
  }
  return rec;
}

// The package's scene section, and every file besides the package.
PackageScene package_scene(const Results& r, const PlanSettings& settings, Files& files) {
  PackageScene ps;
  ps.scene = r.scene.rs.scene.file.filename().string();
  for (const auto& [name, t] : r.scene.rs.scene.textures)
    ps.textures.push_back({name, t.file, t.srgb ? "srgb" : "linear", t.image.width, t.image.height});
  for (const auto& p : r.probes.probes) {
    const ProbePlan& pp = *p.plan;
    ps.files[probe_file(pp.name)] = p.env_bytes;
    if (pp.distance) ps.files[distance_file(pp.name)] = p.distance_bytes;
    ps.probes.push_back(probe_record(p, settings, r.probes.environment_hash));
    for (int l = 0; l < pp.levels; ++l) files.emplace_back(preview_file(pp.name, l), p.previews[size_t(l)]);
  }
  if (const auto& e = r.probes.environment) {
    ps.files[environment_file()] = e->env_bytes;
    ps.environment = probe_record(*e, settings, r.probes.environment_hash);
    for (int l = 0; l < e->plan->levels; ++l) files.emplace_back(environment_preview(l), e->previews[size_t(l)]);
  }
  for (const auto& d : r.plan.draws) ps.draws.push_back(draw_record(d, ps));
  for (const auto& v : r.views.views) {
    files.emplace_back(view_file(v.plan->name, ".exr"), v.exr);
    files.emplace_back(view_file(v.plan->name, ".png"), v.png);
  }
  return ps;
}

json probes_json(const Results& r, const PlanSettings& settings, json& scene) {
  uint64_t texels_baked = 0, texels_full = 0;
  size_t levels_baked = 0, levels_total = 0, levels_full = 0;
  json probes = json::array();
  for (const auto& p : r.probes.probes) {
    const ProbePlan& pp = *p.plan;
    const uint64_t tb = chain_texels(pp.face_size, pp.levels, &pp.mask);
    const int full_levels = probe_layout(p.full_face_size, settings).levels();
    const uint64_t tf = chain_texels(p.full_face_size, full_levels, nullptr);
    texels_baked += tb;
    texels_full += tf;
    levels_baked += pp.baked.size();
    levels_total += size_t(pp.levels);
    levels_full += size_t(full_levels);
    json previews = json::array();
    for (int l = 0; l < pp.levels; ++l) previews.push_back(preview_file(pp.name, l));
    probes.push_back(json{{"name", pp.name},
                          {"file", in_package(probe_file(pp.name))},
                          {"distance_file", pp.distance ? in_package(distance_file(pp.name)) : ""},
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
  scene["probes"] = r.probes.probes.size();
  scene["levels_baked"] = levels_baked;
  scene["levels_total"] = levels_total;
  scene["levels_full"] = levels_full;
  scene["texels_baked"] = texels_baked;
  scene["texels_full"] = texels_full;
  return probes;
}

json gltf_textures_json(const DrawPlan& d) {
  json out = json::object();
  for (const auto& [term, tex] : d.gltf_textures)
    out[term_name(term)] = json{{"hash", content_hash(tex->bytes)}, {"width", tex->image.width},
                                {"height", tex->image.height}};
  return out;
}

// The report: deterministic figures only (timings go to timings.json).
json report_json(const Run& run, const Results& r, const PackageFigures& scene_figures) {
  const BuildRequest& rq = run.rq;
  json report;
  report["glint_build"] = 1;
  report["scene"] = r.scene.rs.scene.file.filename().string();
  report["inputs"] = inputs_record(r.scene.key, fs::absolute(rq.scene).lexically_normal().parent_path());
  report["options"] = json{{"probe_quality", rq.settings.probe_quality},
                           {"max_probe_size", rq.settings.max_probe_size},
                           {"view_scale", rq.settings.view_scale},
                           {"method", rq.method},
                           {"compare_full", rq.compare_full}};
  json funnel = json::array();
  uint64_t space = 0, valid = 0;
  for (const auto& m : r.compiled.plan.materials) {
    funnel.push_back(json{{"material", m.material}, {"space", m.space}, {"valid", m.valid},
                          {"needed", r.compiled.needed.at(m.material).size()}});
    space += m.space;
    valid += m.valid;
  }
  report["funnel"] = funnel;
  report["totals"] = json{{"materials", r.compiled.plan.materials.size()}, {"space", space}, {"valid", valid},
                          {"needed", r.plan.keys.size()},
                          {"space_per_needed", r.plan.keys.empty() ? 0.0 : double(space) / double(r.plan.keys.size())}};
  json scene = figures_json(scene_figures);
  const json probes = probes_json(r, rq.settings, scene);
  report["scene_build"] = scene;
  if (r.full) {
    json f = figures_json(r.full->figures);
    f["space"] = r.full->space;
    f["texels"] = scene["texels_full"];
    report["full_library"] = f;
  }
  json draws = json::array();
  for (const auto& d : r.plan.draws)
    draws.push_back(json{{"name", d.label()},
                         {"material", d.material},
                         {"key", key_hex(d.key)},
                         {"variant", d.features.name()},
                         {"lights", d.features.lights},
                         {"precision", precision_name(d.features.precision)},
                         {"probe", d.probe},
                         {"environment", d.environment},
                         {"levels", d.levels},
                         {"params", d.params},
                         {"gltf_textures", gltf_textures_json(d)}});
  report["draws"] = draws;
  report["probes"] = probes;
  json views = json::array();
  for (const auto& v : r.views.views)
    views.push_back(json{{"name", v.plan->name},
                         {"width", v.plan->width},
                         {"height", v.plan->height},
                         {"exr", view_file(v.plan->name, ".exr")},
                         {"png", view_file(v.plan->name, ".png")},
                         {"pixels", v.pixels}});
  report["views"] = views;
  if (const auto& env = r.scene.rs.scene.environment)
    report["environment"] = json{{"file", env->label}, {"hash", r.probes.environment_hash},
                                 {"file_in_package", in_package(environment_file())}};
  report["warnings"] = run.out.warnings;
  return report;
}

json timings_json(const Run& run, const Results& r) {
  json t;
  t["note"] = "wall-clock seconds of the run that produced this directory; the only file of a build "
              "that is not deterministic";
  t["compile_seconds"] = r.compiled.seconds;
  t["capture_seconds"] = r.probes.capture_seconds;
  t["bake_seconds"] = r.probes.bake_seconds;
  if (run.rq.compare_full) t["bake_full_seconds"] = r.probes.bake_full_seconds;
  t["render_seconds"] = r.views.seconds;
  if (r.full) t["full_library_seconds"] = r.full->seconds;
  if (run.context()) t["device"] = run.context()->device_name();
  const Work& w = run.out.work;
  t["work"] = json{{"variants_compiled", w.variants_compiled},
                   {"probes_captured", w.probes_captured},
                   {"levels_baked", w.levels_baked},
                   {"views_rendered", w.views_rendered}};
  return t;
}

// Every file the up-to-date check verifies (all but report.json and
// timings.json), sorted, with its size and hash.
json outputs_json(const fs::path& staging, const Files& files) {
  Files listed;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(staging / "package", ec))
    if (e.is_regular_file()) listed.emplace_back(fs::relative(e.path(), staging).generic_string(), *read_file_bytes(e.path()));
  listed.insert(listed.end(), files.begin(), files.end());
  std::sort(listed.begin(), listed.end());
  json outputs = json::array();
  for (const auto& [rel, bytes] : listed)
    outputs.push_back(json{{"path", rel}, {"bytes", bytes.size()}, {"hash", content_hash(bytes)}});
  return outputs;
}

// Removes the staging directory unless the build swapped it in.
struct Staging {
  fs::path path;
  ~Staging() {
    std::error_code e;
    if (!path.empty()) fs::remove_all(path, e);
  }
};

}  // namespace

PackageFigures package_figures(const fs::path& package, size_t variants, const std::vector<VariantArtifacts>& artifacts) {
  PackageFigures f;
  f.variants = variants;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(package, ec))
    if (e.is_regular_file()) {
      f.bytes += e.file_size();
      if (e.path().parent_path().filename() == "modules") ++f.modules;
    }
  for (const auto& a : artifacts)
    for (const char* s : {"spv.vert", "spv.frag"})
      if (auto it = a.blobs.find(s); it != a.blobs.end())
        f.spirv_instructions += probes::function_instruction_count(bytes_to_words(it->second));
  return f;
}

bool write_outputs(Run& run, const Results& r) {
  std::error_code ec;
  fs::create_directories(run.target.parent_path(), ec);
  remove_stale_temporaries(run.target.parent_path(), run.target.filename().string());
  Staging staging{temporary_sibling(run.target)};
  Files files;
  const PackageScene ps = package_scene(r, run.rq.settings, files);
  PackageInput pin;
  pin.library = &r.scene.rs.library;
  pin.plan = &r.compiled.plan;
  pin.artifacts = &r.compiled.artifacts;
  pin.options = r.compiled.build_options.compile;
  pin.max_lights = r.compiled.plan_options.max_lights;
  pin.scene = &ps;
  DiagnosticSink sink;
  fs::create_directories(staging.path, ec);
  if (!write_package(staging.path / "package", pin, sink)) {
    for (const auto& d : sink.all()) run.fail(format_diagnostic(d, nullptr));
    return false;
  }
  json report = report_json(run, r, package_figures(staging.path / "package", r.compiled.plan.variants.size(),
                                                    r.compiled.artifacts));
  json timings = timings_json(run, r);
  files.emplace_back("report.html", report_html(report));
  report["outputs"] = outputs_json(staging.path, files);
  files.emplace_back("report.json", report.dump(2) + "\n");
  timings["total_seconds"] = since(run.started);
  files.emplace_back("timings.json", timings.dump(2) + "\n");
  std::string error;
  for (const auto& [rel, bytes] : files) {
    const fs::path p = under(staging.path, rel);
    fs::create_directories(p.parent_path(), ec);
    if (!write_file_atomic(p, bytes, error, WriteOptions{run.rq.out / rel, false})) return run.fail(error), false;
  }
  if (!swap_directory_into_place(staging.path, run.target, error, run.rq.out)) return run.fail(error), false;
  staging.path.clear();
  run.out.report = std::move(report);
  run.out.timings = std::move(timings);
  return true;
}

}  // namespace glint::scene_build::stages
