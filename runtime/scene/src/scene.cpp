// load_scene: the scene file's top level and the cross-references between
// its sections; the sections are read by loader_bindings.cpp (glTF files,
// placements, bindings) and loader_sections.cpp (the rest).
#include "glint/scene/scene.hpp"

#include <algorithm>
#include <set>

#include <fmt/format.h>
#include <glm/vector_relational.hpp>

#include "glint/base/files.hpp"
#include "glint/base/names.hpp"
#include "glint/base/suggest.hpp"
#include "loader.hpp"

namespace glint::scene {

const Probe* Scene::find_probe(const std::string& name) const {
  for (const auto& p : probes)
    if (p.name == name) return &p;
  return nullptr;
}

const View* Scene::find_view(const std::string& name) const {
  for (const auto& v : views)
    if (v.name == name) return &v;
  return nullptr;
}

double default_offset_distance(const glm::dvec3& box_min, const glm::dvec3& box_max) {
  const glm::dvec3 size = box_max - box_min;
  return (size.x + size.y + size.z) / 6.0;
}

bool Probe::influences(const glm::dvec3& p) const {
  return glm::all(glm::greaterThanEqual(p, influence_min)) && glm::all(glm::lessThanEqual(p, influence_max));
}

namespace detail {
namespace fs = std::filesystem;

// A name that becomes part of file names (views, probes): required, and
// checked against the one rule (glint/base/names.hpp) at its field.
void Loader::file_name(Object& o, std::string& out) {
  if (!o.string("name", out, true)) return;
  if (const std::string problem = name_problem(out); !problem.empty()) o.error(o.field("name"), problem);
}

const json* Loader::array(Object& o, const std::string& key) {
  const json* v = o.get(key);
  if (v && !v->is_array()) {
    o.error(o.field(key), "expected an array");
    return nullptr;
  }
  return v;
}

void Loader::colour(Object& o, const std::string& key, glm::dvec3& out) {
  if (o.vec3(key, out) && glm::any(glm::lessThan(out, glm::dvec3(0.0))))
    o.error(o.field(key), "colour components must be non-negative");
}

// "asset_root": where the glTF files' external buffers and images may
// come from (relative to the scene file); the scene's own folder unless given.
void Loader::read_asset_root(Object& root) {
  std::error_code ec;
  scene.asset_root = fs::absolute(dir.empty() ? fs::path(".") : dir, ec).lexically_normal();
  std::string given;
  if (!root.string("asset_root", given)) return;
  const fs::path p = (dir / given).lexically_normal();
  if (!fs::is_directory(p, ec)) {
    root.error("asset_root", fmt::format("{} is not a directory", path_label(given)));
    return;
  }
  scene.asset_root = fs::absolute(p, ec).lexically_normal();
}

// Lights, probes and views: each name once in its section.
void Loader::check_names() {
  auto unique = [&](const std::string& section, const std::string& name, size_t i, std::set<std::string>& seen) {
    if (name.empty()) return;  // already reported as missing
    if (!seen.insert(name).second)
      errors.add(label, key_path(index_path(section, i), "name"), fmt::format("duplicate name \"{}\"", name));
  };
  std::set<std::string> lights, probes, views;
  // Lights from the glTF files come first, then those listed in the scene file.
  const size_t glb_lights = scene.lights.size() - count_listed_lights;
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const std::string& n = scene.lights[i].name;
    if (i >= glb_lights) {
      unique("lights", n, i - glb_lights, lights);
    } else if (!lights.insert(n).second) {
      errors.add(label, sources.placements.size() == 1 ? "geometry" : "placements",
                 fmt::format("two KHR_lights_punctual lights are named \"{}\"", n));
    }
  }
  for (size_t i = 0; i < scene.probes.size(); ++i) unique("probes", scene.probes[i].name, i, probes);
  for (size_t i = 0; i < scene.views.size(); ++i) unique("views", scene.views[i].name, i, views);
}

// A view's subjects name instances, placements (all their instances) or
// the view's own objects; objects take names of their own.
void Loader::check_subjects() {
  std::set<std::string> instance_names, placement_names;
  for (const auto& inst : scene.instances) instance_names.insert(inst.name);
  for (const auto& p : sources.placements)
    if (!p.name.empty()) placement_names.insert(p.name);
  for (size_t i = 0; i < scene.views.size(); ++i) {
    const View& v = scene.views[i];
    const std::string field = index_path("views", i);
    std::set<std::string> objects;
    for (size_t k = 0; k < v.objects.size(); ++k) {
      const std::string& n = v.objects[k].name;
      if (n.empty()) continue;
      if (instance_names.count(n) || placement_names.count(n) || !objects.insert(n).second)
        errors.add(label, key_path(index_path(key_path(field, "objects"), k), "name"),
                   fmt::format("duplicate name \"{}\" (object names must differ from each other and from the "
                               "scene's instances and placements)",
                               n));
    }
    for (size_t k = 0; k < v.subjects.size(); ++k) {
      const std::string& s = v.subjects[k];
      // Without geometry, every instance name would look unknown.
      if (geometry_ok && !instance_names.count(s) && !placement_names.count(s) && !objects.count(s))
        errors.add(label, index_path(key_path(field, "subjects"), k),
                   fmt::format("no instance, placement or object is named \"{}\"", s));
    }
  }
}

// Every explicit probe assignment names a probe the scene defines.
void Loader::check_assignments() {
  if (!probes_ok) return;  // a broken probe is reported already
  std::vector<std::string> names;
  for (const auto& p : scene.probes) names.push_back(p.name);
  for (const auto& a : assignments)
    if (!scene.find_probe(a.probe))
      errors.add(label, a.field,
                 fmt::format("no probe is named \"{}\" (the scene's probes: {})", a.probe,
                             names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "))));
}

// An object probe's "at" names a placement or an instance.
void Loader::check_object_probes() {
  if (!probes_ok || !geometry_ok) return;
  std::vector<std::string> names;
  for (const auto& p : sources.placements)
    if (!p.name.empty()) names.push_back(p.name);
  for (const auto& in : scene.instances) names.push_back(in.name);
  for (size_t i = 0; i < scene.probes.size(); ++i) {
    const Probe& p = scene.probes[i];
    if (p.at.empty() || std::find(names.begin(), names.end(), p.at) != names.end()) continue;
    errors.add(label, key_path(index_path("probes", i), "at"),
               fmt::format("no placement or instance is named \"{}\"{}", p.at,
                           did_you_mean(p.at, names)));
  }
}

void Loader::check_references() {
  check_names();
  check_subjects();
  check_assignments();
  check_object_probes();
  for (const auto& need : texture_needs)
    if (!scene.textures.count(need.what) && !listed_textures.count(need.what))
      errors.add(label, need.field,
                 fmt::format("material \"{}\" samples texture(\"{}\"), which the scene's \"textures\" does not provide",
                             need.material, need.what));
}

}  // namespace detail

std::optional<Scene> load_scene(const std::filesystem::path& file, std::vector<std::string>& errors) {
  namespace fs = std::filesystem;
  const size_t before = errors.size();
  detail::Loader l{};
  l.label = file.string();
  l.dir = file.parent_path();
  l.errors = detail::Errors{&errors};
  auto text = read_file_bytes(file);
  std::error_code ec;
  if (!text || fs::is_directory(file, ec)) {
    l.errors.add(l.label, "", "cannot read the scene file");
    return std::nullopt;
  }
  auto j = detail::parse_json(*text, l.label, l.errors);
  if (!j) return std::nullopt;
  detail::Object root(*j, "", l.label, l.errors);
  if (!root.ok()) return std::nullopt;
  int version = 0;
  if (root.integer("glint_scene", version, true) && version != 1)
    root.error("glint_scene", fmt::format("version {} is not supported (this glint reads version 1)", version));
  l.scene.file = fs::absolute(file, ec).lexically_normal();

  l.read_asset_root(root);
  l.place_and_bind(root);
  l.read_textures(root);
  const size_t glb_lights = l.scene.lights.size();
  l.read_lights(root);
  l.count_listed_lights = l.scene.lights.size() - glb_lights;
  l.read_probes(root);
  l.read_environment(root);
  l.read_views(root);
  l.read_assignments(root);
  l.read_policy(root);
  root.finish();
  l.check_references();
  if (errors.size() != before) return std::nullopt;
  return std::move(l.scene);
}

}  // namespace glint::scene
