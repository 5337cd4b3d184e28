// `glint check SCENE --package DIR`: is the package complete for the scene?
// Every draw (the scene's instances and the views' own objects) is resolved,
// its variant key derived from its features, and the package is asked,
// through the consumer library (glint::package) alone, for the material, that
// variant, a module per listed target, its reflection, its textures and its
// probe's files (hash-checked). One error line per missing thing.
#include <filesystem>
#include <memory>
#include <map>
#include <set>

#include <fmt/format.h>

#include "commands.hpp"
#include "glint/base/gltf_values.hpp"
#include "glint/base/features.hpp"
#include "glint/package/package.hpp"
#include "scene_common.hpp"

namespace fs = std::filesystem;

namespace glint::cli {
namespace {

struct CheckArgs {
  std::string scene;
  std::string package;
};

struct Tally {
  std::set<std::string> materials, variants, textures, probes;
  // Each file and each variant's modules are read and hash-checked once,
  // however many draws share them; the problems are reported per draw.
  std::map<std::string, std::string> file_problems;                // file → "" or why it fails
  std::map<std::string, std::vector<std::string>> module_problems;  // variant key → why its modules fail
};

// "" when the package's file `relative` holds bytes of hash `hash`.
const std::string& file_problem(const package::Package& pkg, const std::string& relative, const std::string& hash,
                                Tally& tally) {
  auto [it, fresh] = tally.file_problems.try_emplace(relative);
  if (fresh && !pkg.read_file(relative, hash, it->second) && it->second.empty()) it->second = "cannot be read";
  return it->second;
}

// The draw record's own texture for `term` (a glTF texture), or null.
const package::TextureDescriptor* draw_texture(const package::Package& pkg, const std::string& draw,
                                               const char* term) {
  for (const auto& r : pkg.draws())
    if (r.name == draw)
      for (const auto& t : r.textures)
        if (t.term == term) return &t;
  return nullptr;
}

// The problems of one draw, each a full line.
std::vector<std::string> check_draw(const package::Package& pkg, const probes::SceneDraw& d, const std::string& name,
                                    Tally& tally) {
  std::vector<std::string> out;
  const Features& f = d.features;
  const std::string material = d.material ? d.material->name : "?";
  const std::string key = key_hex(f.key());
  const std::string wanted =
      package::describe_variant(key, f.lights, precision_name(f.precision), correction_name(f.correction));
  const std::string who = fmt::format("draw '{}', material '{}', variant {}", name, material, wanted);
  if (!pkg.find_material(material)) {
    out.push_back(fmt::format("draw '{}': the package has no material '{}' (needs variant {})", name, material, wanted));
    return out;
  }
  std::string error;
  package::Query query{f.lights, precision_name(f.precision), std::nullopt};
  if (d.reflective()) query.probe = d.probe ? d.probe->name : "";
  auto s = pkg.select(material, query, error);
  if (!s) {
    out.push_back(fmt::format("draw '{}': {}", name, error));
    return out;
  }
  if (key_hex(s->variant->key) != key) {
    out.push_back(fmt::format("{}: the package selects variant {} instead (its features disagree)", who,
                              key_hex(s->variant->key)));
    return out;
  }
  tally.materials.insert(material);
  tally.variants.insert(key);
  auto [modules, fresh] = tally.module_problems.try_emplace(key);
  if (fresh) {
    for (const std::string& target : pkg.targets())
      for (const char* stage : {"vert", "frag"})
        if (!pkg.read_module(*s->variant, target, stage, error)) modules->second.push_back(error);
    if (!pkg.read_reflection(*s->variant, error)) modules->second.push_back("reflection: " + error);
  }
  for (const std::string& problem : modules->second) out.push_back(fmt::format("{}: {}", who, problem));
  // Textures of the terms the variant samples.
  for (Term t : kAllTerms) {
    if (!f.is_textured(t)) continue;
    const package::TextureDescriptor* td = nullptr;
    for (const auto& x : s->material->textures)
      if (x.term == term_name(t)) td = &x;
    // A glTF texture is the draw's own, shipped with its draw record; a
    // glTF material without that image samples white (nothing shipped).
    if (td && is_gltf_texture(td->name)) {
      td = draw_texture(pkg, name, term_name(t));
      if (!td) continue;
    }
    if (!td) {
      out.push_back(fmt::format("{}: the manifest names no {} texture", who, term_name(t)));
    } else if (td->file.empty()) {
      out.push_back(fmt::format("{}: texture '{}' ({}) is not shipped (file null)", who, td->name, term_name(t)));
    } else if (const std::string& problem = file_problem(pkg, td->file, td->hash, tally); !problem.empty()) {
      out.push_back(fmt::format("{}: texture '{}': {}", who, td->name, problem));
    } else {
      tally.textures.insert(td->file);
    }
  }
  // The probe a reflective draw samples (select found it), or the scene's environment.
  if (d.reflective()) {
    const std::string probe = d.probe ? d.probe->name : "environment";
    if (const auto& env = s->environment) {
      const std::string problem = env->file.empty() ? "no file" : file_problem(pkg, env->file, env->file_hash, tally);
      if (!problem.empty()) out.push_back(fmt::format("{}: probe '{}': {}", who, probe, problem));
      if (f.correction == CorrectionKind::depth) {
        const std::string distance = env->distance_file.empty()
                                         ? "not in the package"
                                         : file_problem(pkg, env->distance_file, env->distance_hash, tally);
        if (!distance.empty()) out.push_back(fmt::format("{}: probe '{}' distance cube: {}", who, probe, distance));
      }
      tally.probes.insert(probe);
    }
  }
  return out;
}

int run_check(const CheckArgs& a) {
  auto rs = load_resolved_scene(a.scene);
  if (!rs) return kExitUserError;
  std::string error;
  auto pkg = package::Package::open(a.package, error);
  if (!pkg) {
    fmt::print(stderr, "glint: error: {}\n", error);
    return kExitUserError;
  }
  // The scene's instances, then each view's own objects, named VIEW/OBJECT
  // as the package's scene section names them.
  std::vector<std::pair<std::string, probes::SceneDraw>> draws;
  for (const auto& d : rs->draws) draws.emplace_back(d.instance ? d.instance->name : "?", d);
  for (const auto& view : rs->scene.views)
    for (auto& d : probes::view_draws(*rs, view))
      if (d.is_view_object) draws.emplace_back(view.name + "/" + d.instance->name, d);
  Tally tally;
  size_t problems = 0;
  for (const auto& [name, d] : draws)
    for (const auto& line : check_draw(*pkg, d, name, tally)) {
      fmt::print(stderr, "glint: error: {}\n", line);
      ++problems;
    }
  const std::string scene = fs::path(a.scene).filename().string();
  if (problems) {
    fmt::print(stderr, "glint: check: {}: the package {} lacks {} thing{} the scene needs\n", scene, a.package, problems,
               problems == 1 ? "" : "s");
    return kExitUserError;
  }
  fmt::print("glint: check: {}: package complete: {} draws, {} materials, {} variants x {} targets, {} textures, "
             "{} probes\n",
             scene, draws.size(), tally.materials.size(), tally.variants.size(), pkg->targets().size(),
             tally.textures.size(), tally.probes.size());
  return kExitOk;
}

}  // namespace

Runner add_check_command(CLI::App& app) {
  auto a = std::make_shared<CheckArgs>();
  CLI::App* c = app.add_subcommand("check", "Check that a package holds everything a scene's draws need");
  c->add_option("scene", a->scene, "Scene file (docs/scene.md)")->required();
  c->add_option("--package", a->package, "Package directory (its manifest.json)")->required();
  return [a] { return run_check(*a); };
}

}  // namespace glint::cli
