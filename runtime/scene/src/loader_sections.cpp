// The scene file's own sections: textures, lights, probes (proxy and
// influence volume), the environment, probe assignments, views with their
// objects and clip planes, and the policy.
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/vector_relational.hpp>

#include "glint/baker/cube_io.hpp"
#include "glint/baker/synthetic.hpp"
#include "glint/base/files.hpp"
#include "loader.hpp"

namespace glint::scene::detail {
namespace fs = std::filesystem;

void Loader::read_textures(Object& root) {
  const json* t = root.get("textures");
  if (!t) return;
  Object all(*t, "textures", label, errors);
  if (!all.ok()) return;
  for (auto it = t->begin(); it != t->end(); ++it) {
    listed_textures.insert(it.key());
    Object o(it.value(), all.field(it.key()), label, errors);
    if (!o.ok()) continue;
    Texture tex;
    tex.name = it.key();
    std::string file, space = "srgb";
    const bool have_file = o.string("file", file, true);
    if (o.string("color_space", space) && space != "srgb" && space != "linear")
      o.error(o.field("color_space"), fmt::format("\"{}\" is neither \"srgb\" nor \"linear\"", space));
    tex.srgb = space != "linear";
    o.finish();
    if (!have_file) continue;
    std::error_code ec;
    const fs::path path = dir / file;
    if (!fs::is_regular_file(path, ec)) {
      const std::string kind = file_kind_problem(path);
      errors.add(label, o.field("file"),
                 fmt::format("file {} {}", path_label(file), kind.empty() ? "does not exist" : kind));
      continue;
    }
    tex.file = fs::absolute(path, ec).lexically_normal();
    std::string problem;
    if (!load_texture(path, tex.srgb, tex.image, problem)) {
      errors.add(label, o.field("file"), problem);
      continue;
    }
    scene.textures[tex.name] = std::move(tex);
  }
}

void Loader::read_lights(Object& root) {
  const json* a = array(root, "lights");
  if (!a) return;
  for (size_t i = 0; i < a->size(); ++i) {
    Object o((*a)[i], index_path("lights", i), label, errors);
    if (!o.ok()) continue;
    Light l;
    o.string("name", l.name, true);
    o.vec3("position", l.position, true);
    colour(o, "diffuse", l.diffuse);
    l.specular = l.diffuse;  // default: the diffuse intensity
    colour(o, "specular", l.specular);
    if (o.number("range", l.range) && !(l.range > 0.0))
      o.error(o.field("range"), fmt::format("{} is not a positive distance", l.range));
    o.finish();
    scene.lights.push_back(l);
  }
}

bool Loader::read_proxy(Object& o, Probe& p) {
  const json* box = o.get("box");
  const json* sphere = o.get("sphere");
  if (box && sphere) {
    o.error(o.path(), "give either \"box\" or \"sphere\", not both");
    return false;
  }
  if (!box && !sphere) {
    o.error(o.field("box"), "missing: a probe needs a proxy, \"box\" or \"sphere\"");
    return false;
  }
  if (sphere) {
    Object s(*sphere, o.field("sphere"), label, errors);
    p.shape = ProxyShape::sphere;
    bool ok = s.number("radius", p.radius, true);
    if (ok && p.radius < 1e-6) s.error(s.field("radius"), "must be at least 1e-6 (metres)"), ok = false;
    if (ok) p.offset_distance = p.radius;
    s.finish();
    return ok;
  }
  Object b(*box, o.field("box"), label, errors);
  p.shape = ProxyShape::box;
  // Both are read (and both reported when wrong) before deciding.
  const bool have_min = b.vec3("min", p.box_min, true);
  const bool have_max = b.vec3("max", p.box_max, true);
  b.finish();
  if (!have_min || !have_max) return false;
  for (int k = 0; k < 3; ++k)
    if (p.box_min[k] > p.box_max[k]) {
      o.error(o.field("box"),
              fmt::format("min.{0} = {1} is above max.{0} = {2}", "xyz"[k], p.box_min[k], p.box_max[k]));
      return false;
    }
  p.offset_distance = default_offset_distance(p.box_min, p.box_max);
  return true;
}

void Loader::read_probe(Object& o, Probe& p) {
  file_name(o, p.name);
  // An object probe takes its centre (and, unless given, its proxy) from
  // its object once the draws are resolved.
  o.string("at", p.at);
  if (!p.at.empty() && o.get("center")) o.error(o.field("center"), "an object probe (\"at\") is captured at its "
                                                                  "object's centre: give \"at\" or \"center\", not both");
  const bool have_center = p.at.empty() && o.vec3("center", p.center, true);
  p.proxy_given = p.at.empty() || o.get("box") || o.get("sphere");
  const bool proxy_ok = p.proxy_given && read_proxy(o, p);
  if (proxy_ok && have_center && p.shape == ProxyShape::box)
    for (int k = 0; k < 3; ++k)
      if (p.center[k] < p.box_min[k] || p.center[k] > p.box_max[k]) {
        o.error(o.field("center"),
                fmt::format("the capture centre ({}, {}, {}) lies outside the probe's own box ({}, {}, {})..({}, "
                            "{}, {}) (along {})",
                            p.center.x, p.center.y, p.center.z, p.box_min.x, p.box_min.y, p.box_min.z, p.box_max.x,
                            p.box_max.y, p.box_max.z, "xyz"[k]));
        break;
      }
  // The influence volume: the proxy's box (a sphere's bounding box) unless
  // given; an object probe's is empty unless given (its own draws take it).
  p.influence_min = p.shape == ProxyShape::box ? p.box_min : p.center - glm::dvec3(p.radius);
  p.influence_max = p.shape == ProxyShape::box ? p.box_max : p.center + glm::dvec3(p.radius);
  if (!p.at.empty()) p.influence_min = glm::dvec3(1.0), p.influence_max = glm::dvec3(-1.0);
  if (const json* inf = o.get("influence")) {
    Object b(*inf, o.field("influence"), label, errors);
    const bool have_min = b.vec3("min", p.influence_min, true);  // both read: each error reported
    const bool have = b.vec3("max", p.influence_max, true) && have_min;
    b.finish();
    if (have && glm::any(glm::greaterThan(p.influence_min, p.influence_max)))
      o.error(o.field("influence"), "min is above max along some axis");
  }
  if (o.number("offset_distance", p.offset_distance) && p.offset_distance < 0)
    o.error(o.field("offset_distance"), "must be non-negative (metres)");
  if (o.integer("face_size", p.face_size) &&
      (p.face_size < 1 || p.face_size > 4096 || (p.face_size & (p.face_size - 1)) != 0))
    o.error(o.field("face_size"), fmt::format("{} is not a power of two in [1, 4096]", p.face_size));
  o.finish();
}

void Loader::read_probes(Object& root) {
  const size_t before = errors.count();
  if (const json* a = array(root, "probes"))
    for (size_t i = 0; i < a->size(); ++i) {
      Object o((*a)[i], index_path("probes", i), label, errors);
      if (!o.ok()) continue;
      Probe p;
      read_probe(o, p);
      scene.probes.push_back(p);
    }
  std::string mode = "none";
  if (root.string("object_probes", mode) && mode != "auto" && mode != "none")
    root.error("object_probes", fmt::format("\"{}\" is not a mode: give \"auto\" or \"none\"", mode));
  scene.auto_object_probes = mode == "auto";
  probes_ok = errors.count() == before;
}

void Loader::read_environment(Object& root) {
  const json* e = root.get("environment");
  if (!e) return;
  const json entry = e->is_string() ? json::object({{"file", *e}}) : *e;
  Object o(entry, "environment", label, errors);
  if (!o.ok()) return;
  Environment env;
  std::string file;
  const bool have = o.string("file", file, true);
  if (o.integer("face_size", env.face_size) &&
      (env.face_size < 1 || env.face_size > 4096 || (env.face_size & (env.face_size - 1)) != 0))
    o.error(o.field("face_size"), fmt::format("{} is not a power of two in [1, 4096]", env.face_size));
  o.finish();
  if (!have) return;
  std::error_code ec;
  // A synthetic map is a name; a file or a six-face pattern lies beside the scene.
  const std::string input =
      bake::is_synthetic(file) ? file : fs::absolute(dir / file, ec).lexically_normal().string();
  for (const std::string& f : bake::environment_files(input))
    if (!fs::is_regular_file(f, ec)) {
      const std::string kind = file_kind_problem(f);
      errors.add(label, e->is_string() ? "environment" : "environment.file",
                 fmt::format("file {} {}", f == input ? path_label(file) : f, kind.empty() ? "does not exist" : kind));
      return;
    }
  env.file = input;
  for (const std::string& f : bake::environment_files(input)) env.files.emplace_back(f);
  env.label = bake::is_synthetic(file) ? file : path_label(file);
  scene.environment = env;
}

void Loader::read_assignments(Object& root) {
  for (const Placement& p : sources.placements)
    if (!p.probe.empty()) assignments.push_back({key_path(p.field, "probe"), p.probe});
  const json* a = root.get("probe_assignments");
  if (!a) return;
  Object o(*a, "probe_assignments", label, errors);
  if (!o.ok()) return;
  std::map<std::string, std::string> by_instance;
  for (auto it = a->begin(); it != a->end(); ++it) {
    std::string probe;
    if (o.string(it.key(), probe)) by_instance[it.key()] = probe;
  }
  std::set<std::string> seen;
  for (Instance& inst : scene.instances)
    if (auto it = by_instance.find(inst.name); it != by_instance.end()) {
      inst.probe = it->second;
      seen.insert(it->first);
    }
  for (const auto& [name, probe] : by_instance) {
    assignments.push_back({o.field(name), probe});
    if (!seen.count(name) && geometry_ok)
      errors.add(label, o.field(name), fmt::format("no instance is named \"{}\"", name));
  }
}

void Loader::read_object(const json& j, const std::string& field, View& view) {
  Object o(j, field, label, errors);
  if (!o.ok()) return;
  Instance inst;
  std::string mesh;
  o.string("name", inst.name, true);
  const bool have_mesh = o.string("mesh", mesh, true);
  double radius = 0, size = 0;
  const bool have_radius = o.number("radius", radius), have_size = o.number("size", size);
  glm::dvec3 position(0.0);
  o.vec3("position", position);
  const json* material = o.get("material", true);
  if (o.string("probe", inst.probe)) assignments.push_back({o.field("probe"), inst.probe});
  o.finish();
  if (have_mesh) {
    double scale = 0;
    vk::Mesh m;
    if (!vk::make_named_mesh(mesh, m)) {
      o.error(o.field("mesh"), fmt::format("\"{}\" is none of sphere, box, plane, torus", mesh));
    } else if (mesh == "sphere" || mesh == "torus") {
      if (have_size) o.error(o.field("size"), fmt::format("a {} takes \"radius\", not \"size\"", mesh));
      if (!have_radius) o.error(o.field("radius"), "missing (required)");
      // make_sphere has radius 1, make_torus a major radius of 0.7.
      scale = mesh == "sphere" ? radius : radius / 0.7;
      if (have_radius && !(radius > 0)) o.error(o.field("radius"), "must be positive (metres)");
    } else {
      if (have_radius) o.error(o.field("radius"), fmt::format("a {} takes \"size\", not \"radius\"", mesh));
      if (!have_size) o.error(o.field("size"), "missing (required)");
      scale = size / 2.0;  // make_box / make_plane have half-size 1
      if (have_size && !(size > 0)) o.error(o.field("size"), "must be positive (metres)");
    }
    // Uniform scale in object space keeps the normals as they are.
    for (auto& p : m.positions) p *= float(scale);
    inst.mesh = std::make_shared<const vk::Mesh>(std::move(m));
  }
  inst.world = glm::translate(glm::dmat4(1.0), position);
  if (material)
    if (auto b = bind_value(*material, o.field("material"))) {
      std::vector<std::string> clamped;
      inst.material = b->ref;
      inst.params = param_values(*b->material, b->params, nullptr, clamped);
    }
  view.objects.push_back(std::move(inst));
}

void Loader::read_view_clip(Object& o, View& v) {
  if (o.number("near", v.near) && !(v.near > 0)) o.error(o.field("near"), "must be a positive distance (metres)");
  if (o.number("far", v.far) && !(v.far > 0)) o.error(o.field("far"), "must be a positive distance (metres)");
  if (v.near > 0 && v.far > 0 && !(v.far > v.near))
    o.error(o.field("far"), fmt::format("{} is not beyond near = {}", v.far, v.near));
}

void Loader::read_views(Object& root) {
  const json* a = array(root, "views");
  if (!a) return;
  for (size_t i = 0; i < a->size(); ++i) {
    Object o((*a)[i], index_path("views", i), label, errors);
    if (!o.ok()) continue;
    View v;
    file_name(o, v.name);
    const bool eye = o.vec3("eye", v.eye, true), target = o.vec3("target", v.target, true);
    const bool up = o.vec3("up", v.up) || !o.get("up");
    if (eye && target && glm::length(v.target - v.eye) < 1e-9)
      o.error(o.field("target"), "equals the eye position");
    else if (eye && target && up &&
             glm::length(glm::cross(glm::normalize(v.target - v.eye), v.up)) < 1e-6 * glm::length(v.up) + 1e-300)
      o.error(o.field("up"), "is zero or parallel to the viewing direction");
    if (o.number("fov", v.fov_degrees) && !(v.fov_degrees > 0 && v.fov_degrees < 180))
      o.error(o.field("fov"), fmt::format("{} is not in (0, 180) degrees", v.fov_degrees));
    if (const json* size = o.get("size")) {
      if (!size->is_array() || size->size() != 2 || !(*size)[0].is_number_integer() ||
          !(*size)[1].is_number_integer() || (*size)[0].get<long long>() < 1 || (*size)[1].get<long long>() < 1 ||
          (*size)[0].get<long long>() > 8192 || (*size)[1].get<long long>() > 8192)
        o.error(o.field("size"), "expected [width, height], integers in [1, 8192]");
      else
        v.width = (*size)[0].get<int>(), v.height = (*size)[1].get<int>();
    }
    read_view_clip(o, v);
    o.strings("subjects", v.subjects);
    if (const json* objects = array(o, "objects"))
      for (size_t k = 0; k < objects->size(); ++k) read_object((*objects)[k], index_path(o.field("objects"), k), v);
    o.finish();
    scene.views.push_back(std::move(v));
  }
}

void Loader::read_policy(Object& root) {
  const json* p = root.get("policy");
  if (!p) return;
  Object o(*p, "policy", label, errors);
  if (!o.ok()) return;
  if (o.integer("max_lights", scene.policy.max_lights) && (scene.policy.max_lights < 1 || scene.policy.max_lights > 16))
    o.error(o.field("max_lights"), fmt::format("{} is not in [1, 16]", scene.policy.max_lights));
  if (o.string("precision", scene.policy.precision) && scene.policy.precision != "full" &&
      scene.policy.precision != "relaxed")
    o.error(o.field("precision"), fmt::format("\"{}\" is neither \"full\" nor \"relaxed\"", scene.policy.precision));
  o.finish();
}

}  // namespace glint::scene::detail
