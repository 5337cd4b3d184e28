// load_scene: the scene file's top level, lights, probes, views and policy;
// geometry, materials and textures are read by their own files (parts.hpp).
#include "glint/scene/scene.hpp"

#include <cmath>
#include <set>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/vector_relational.hpp>

#include "glint/base/files.hpp"
#include "glint/base/names.hpp"
#include "parts.hpp"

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

namespace {

using namespace detail;
namespace fs = std::filesystem;

// Everything one load needs while it reads the file's sections.
struct Loader {
  std::string label;  // the scene file as the caller named it
  fs::path dir;       // its directory, for relative paths
  Errors errors;
  Scene scene;
  MaterialChecker materials;
  // Per bound material: the textures it samples and the probe it reflects,
  // with the field that bound it (for the error message).
  struct Need {
    std::string field, material, what;
  };
  std::vector<Need> texture_needs, probe_needs;

  std::string path_label(const fs::path& rel) const { return (dir / rel).lexically_normal().string(); }

  // Binds "FILE.glint:NAME" at `field`; false (reported) when it is unusable.
  bool bind(const std::string& text, const std::string& field, MaterialRef& out) {
    std::string problem;
    if (!parse_material_ref(text, dir.empty() ? fs::path(".") : dir, out, problem)) {
      errors.add(label, field, problem);
      return false;
    }
    std::vector<std::string> textures;
    std::string probe;
    problem = materials.check(out, textures, probe);
    if (!problem.empty()) {
      errors.add(label, field, problem);
      // The front end's own messages, with their source lines, once a file.
      for (std::string& d : materials.details_once(out)) errors.out->push_back(std::move(d));
      return false;
    }
    for (const auto& t : textures) texture_needs.push_back({field, out.name, t});
    if (!probe.empty()) probe_needs.push_back({field, out.name, probe});
    return true;
  }

  // Every material file the scene binds, loaded and analysed once before
  // any binding is checked. The references are read leniently here; bind()
  // reports the malformed ones at their field.
  void load_materials(const json& root) {
    std::vector<MaterialRef> refs;
    auto note = [&](const json& v) {
      MaterialRef ref;
      std::string ignore;
      if (v.is_string() && parse_material_ref(v.get<std::string>(), dir.empty() ? fs::path(".") : dir, ref, ignore))
        refs.push_back(ref);
    };
    if (auto m = root.find("materials"); m != root.end() && m->is_object())
      for (const auto& [key, v] : m->items()) note(v);
    if (auto vs = root.find("views"); vs != root.end() && vs->is_array())
      for (const auto& v : *vs)
        if (auto objects = v.find("objects"); v.is_object() && objects != v.end() && objects->is_array())
          for (const auto& o : *objects)
            if (o.is_object() && o.contains("material")) note(o["material"]);
    materials.load(refs);
    scene.materials = materials.sources();
  }

  // A name that becomes part of file names (views, probes): required, and
  // checked against the one rule (glint/base/names.hpp) at its field.
  void file_name(Object& o, std::string& out) {
    if (!o.string("name", out, true)) return;
    if (const std::string problem = name_problem(out); !problem.empty()) o.error(o.field("name"), problem);
  }

  const json* array(Object& o, const std::string& key) {
    const json* v = o.get(key);
    if (v && !v->is_array()) {
      o.error(o.field(key), "expected an array");
      return nullptr;
    }
    return v;
  }

  void colour(Object& o, const std::string& key, glm::dvec3& out) {
    if (o.vec3(key, out) && glm::any(glm::lessThan(out, glm::dvec3(0.0))))
      o.error(o.field(key), "colour components must be non-negative");
  }

  // "asset_root": where the glTF files' external buffers and images may
  // come from (relative to the scene file); the scene's own folder unless given.
  void read_asset_root(Object& root) {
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

  void read_geometry(Object& root, std::set<std::string>& gltf_materials) {
    std::string geometry;
    if (!root.string("geometry", geometry, true)) return;
    const fs::path glb = dir / geometry;
    std::error_code ec;
    if (!fs::is_regular_file(glb, ec)) {
      const std::string kind = file_kind_problem(glb);
      errors.add(label, "geometry",
                 fmt::format("file {} {}", path_label(geometry), kind.empty() ? "does not exist" : kind));
      return;
    }
    scene.geometry = fs::absolute(glb, ec).lexically_normal();
    std::vector<Light> lights;
    geometry_ok = load_geometry(glb, path_label(geometry), errors, scene.asset_root, scene.instances, lights,
                                gltf_materials, scene.geometry_files);
    scene.lights.insert(scene.lights.end(), lights.begin(), lights.end());
  }

  void read_materials(Object& root, const std::set<std::string>& gltf_materials, bool have_geometry) {
    std::map<std::string, MaterialRef> table;
    if (const json* m = root.get("materials")) {
      Object o(*m, "materials", label, errors);
      if (o.ok())
        for (auto it = m->begin(); it != m->end(); ++it) {
          std::string text;
          if (!o.string(it.key(), text)) continue;
          const std::string field = o.field(it.key());
          if (have_geometry && !gltf_materials.count(it.key())) {
            errors.add(label, field, fmt::format("\"{}\" is not a material of the .glb (it has: {})", it.key(),
                                                 fmt::join(gltf_materials, ", ")));
            continue;
          }
          MaterialRef ref;
          if (bind(text, field, ref)) table[it.key()] = ref;
        }
    }
    std::set<std::string> reported;
    for (auto& inst : scene.instances) {
      auto it = table.find(inst.gltf_material);
      if (it != table.end()) {
        inst.material = it->second;
      } else if (!root.get("materials") || !root.get("materials")->contains(inst.gltf_material)) {
        if (reported.insert(inst.gltf_material).second)
          errors.add(label, key_path("materials", inst.gltf_material),
                     fmt::format("glTF material \"{}\" (used by \"{}\") is not bound to a glint material",
                                 inst.gltf_material, inst.name));
      }
    }
  }

  void read_textures(Object& root) {
    const json* t = root.get("textures");
    if (!t) return;
    Object all(*t, "textures", label, errors);
    if (!all.ok()) return;
    for (auto it = t->begin(); it != t->end(); ++it) {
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

  void read_lights(Object& root) {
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

  void read_probes(Object& root) {
    const size_t before = errors.count();
    read_probe_list(root);
    probes_ok = errors.count() == before;
  }

  void read_probe_list(Object& root) {
    const json* a = array(root, "probes");
    if (!a) return;
    for (size_t i = 0; i < a->size(); ++i) {
      Object o((*a)[i], index_path("probes", i), label, errors);
      if (!o.ok()) continue;
      Probe p;
      file_name(o, p.name);
      const bool have_center = o.vec3("center", p.center, true);
      const json* box = o.get("box");
      const json* sphere = o.get("sphere");
      bool proxy_ok = false;
      if (box && sphere) {
        o.error(o.path(), "give either \"box\" or \"sphere\", not both");
      } else if (!box && !sphere) {
        o.error(o.field("box"), "missing: a probe needs a proxy, \"box\" or \"sphere\"");
      } else if (box) {
        Object b(*box, o.field("box"), label, errors);
        p.shape = ProxyShape::box;
        // Both are read (and both reported when wrong) before deciding.
        const bool have_min = b.vec3("min", p.box_min, true);
        const bool have_max = b.vec3("max", p.box_max, true);
        const bool have = have_min && have_max;
        b.finish();
        if (have) {
          proxy_ok = true;
          for (int k = 0; k < 3; ++k)
            if (p.box_min[k] > p.box_max[k]) {
              o.error(o.field("box"), fmt::format("min.{0} = {1} is above max.{0} = {2}", "xyz"[k], p.box_min[k],
                                                  p.box_max[k]));
              proxy_ok = false;
              break;
            }
        }
        if (proxy_ok && have_center)
          for (int k = 0; k < 3; ++k)
            if (p.center[k] < p.box_min[k] || p.center[k] > p.box_max[k]) {
              o.error(o.field("center"),
                      fmt::format("the capture centre ({}, {}, {}) lies outside the probe's own box ({}, {}, {})..({}, "
                                  "{}, {}) (along {})",
                                  p.center.x, p.center.y, p.center.z, p.box_min.x, p.box_min.y, p.box_min.z, p.box_max.x,
                                  p.box_max.y, p.box_max.z, "xyz"[k]));
              break;
            }
        if (proxy_ok) p.offset_distance = (p.box_max.x - p.box_min.x + p.box_max.y - p.box_min.y + p.box_max.z - p.box_min.z) / 6.0;
      } else {
        Object s(*sphere, o.field("sphere"), label, errors);
        p.shape = ProxyShape::sphere;
        if (s.number("radius", p.radius, true)) {
          if (p.radius < 1e-6) s.error(s.field("radius"), "must be at least 1e-6 (metres)");
          else p.offset_distance = p.radius;
        }
        s.finish();
      }
      if (o.number("offset_distance", p.offset_distance) && p.offset_distance < 0)
        o.error(o.field("offset_distance"), "must be non-negative (metres)");
      if (o.integer("face_size", p.face_size) &&
          (p.face_size < 1 || p.face_size > 4096 || (p.face_size & (p.face_size - 1)) != 0))
        o.error(o.field("face_size"), fmt::format("{} is not a power of two in [1, 4096]", p.face_size));
      o.finish();
      scene.probes.push_back(p);
    }
  }

  void read_object(const json& j, const std::string& field, View& view) {
    Object o(j, field, label, errors);
    if (!o.ok()) return;
    Instance inst;
    std::string mesh, material;
    o.string("name", inst.name, true);
    const bool have_mesh = o.string("mesh", mesh, true);
    double radius = 0, size = 0;
    const bool have_radius = o.number("radius", radius), have_size = o.number("size", size);
    glm::dvec3 position(0.0);
    o.vec3("position", position);
    const bool have_material = o.string("material", material, true);
    o.finish();
    if (have_mesh) {
      double scale = 0;
      if (!vk::make_named_mesh(mesh, inst.mesh)) {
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
      for (auto& p : inst.mesh.positions) p *= float(scale);
    }
    inst.world = glm::translate(glm::dmat4(1.0), position);
    if (have_material) bind(material, o.field("material"), inst.material);
    view.objects.push_back(std::move(inst));
  }

  void read_views(Object& root) {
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
      o.strings("subjects", v.subjects);
      if (const json* objects = array(o, "objects"))
        for (size_t k = 0; k < objects->size(); ++k) read_object((*objects)[k], index_path(o.field("objects"), k), v);
      o.finish();
      scene.views.push_back(std::move(v));
    }
  }

  void read_policy(Object& root) {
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

  // Cross-references once every section is read.
  void check_references() {
    auto unique = [&](const std::string& section, const std::string& name, size_t i, std::set<std::string>& seen) {
      if (name.empty()) return;  // already reported as missing
      if (!seen.insert(name).second)
        errors.add(label, key_path(index_path(section, i), "name"), fmt::format("duplicate name \"{}\"", name));
    };
    std::set<std::string> lights, probes, views;
    // Lights from the .glb come first, then those listed in the scene file.
    const size_t glb_lights = scene.lights.size() - count_listed_lights;
    for (size_t i = 0; i < scene.lights.size(); ++i) {
      const std::string& n = scene.lights[i].name;
      if (i >= glb_lights) {
        unique("lights", n, i - glb_lights, lights);
      } else if (!lights.insert(n).second) {
        errors.add(label, "geometry", fmt::format("two KHR_lights_punctual lights of the .glb are named \"{}\"", n));
      }
    }
    for (size_t i = 0; i < scene.probes.size(); ++i) unique("probes", scene.probes[i].name, i, probes);
    for (size_t i = 0; i < scene.views.size(); ++i) unique("views", scene.views[i].name, i, views);

    std::set<std::string> instance_names;
    for (const auto& inst : scene.instances) instance_names.insert(inst.name);
    for (size_t i = 0; i < scene.views.size(); ++i) {
      const View& v = scene.views[i];
      const std::string field = index_path("views", i);
      std::set<std::string> objects;
      for (size_t k = 0; k < v.objects.size(); ++k) {
        const std::string& n = v.objects[k].name;
        if (n.empty()) continue;
        if (instance_names.count(n) || !objects.insert(n).second)
          errors.add(label, key_path(index_path(key_path(field, "objects"), k), "name"),
                     fmt::format("duplicate name \"{}\" (object names must differ from each other and from the "
                                 "geometry's instances)",
                                 n));
      }
      for (size_t k = 0; k < v.subjects.size(); ++k)
        // Without geometry, every instance name would look unknown.
        if (geometry_ok && !instance_names.count(v.subjects[k]) && !objects.count(v.subjects[k]))
          errors.add(label, index_path(key_path(field, "subjects"), k),
                     fmt::format("no instance or object is named \"{}\"", v.subjects[k]));
    }
    for (const auto& need : texture_needs)
      if (!scene.textures.count(need.what) && !missing_texture_reported(need.what))
        errors.add(label, need.field,
                   fmt::format("material \"{}\" samples texture(\"{}\"), which the scene's \"textures\" does not provide",
                               need.material, need.what));
    for (const auto& need : probe_needs)
      if (probes_ok && !scene.find_probe(need.what))  // a broken probe is reported already
        errors.add(label, need.field,
                   fmt::format("material \"{}\" reflects probe \"{}\", which the scene's \"probes\" does not define",
                               need.material, need.what));
  }

  // A texture given in "textures" but unreadable is reported there already.
  bool missing_texture_reported(const std::string& name) const { return listed_textures.count(name) > 0; }

  size_t count_listed_lights = 0;
  bool geometry_ok = false, probes_ok = true;
  std::set<std::string> listed_textures;
};

}  // namespace

std::optional<Scene> load_scene(const std::filesystem::path& file, std::vector<std::string>& errors) {
  const size_t before = errors.size();
  Loader l{};
  l.label = file.string();
  l.dir = file.parent_path();
  l.errors = Errors{&errors};
  auto text = read_file_bytes(file);
  std::error_code ec;
  if (!text || fs::is_directory(file, ec)) {
    l.errors.add(l.label, "", "cannot read the scene file");
    return std::nullopt;
  }
  auto j = parse_json(*text, l.label, l.errors);
  if (!j) return std::nullopt;
  Object root(*j, "", l.label, l.errors);
  if (!root.ok()) return std::nullopt;
  int version = 0;
  if (root.integer("glint_scene", version, true) && version != 1)
    root.error("glint_scene", fmt::format("version {} is not supported (this glint reads version 1)", version));
  l.scene.file = fs::absolute(file, ec).lexically_normal();

  std::set<std::string> gltf_materials;
  l.read_asset_root(root);
  l.read_geometry(root, gltf_materials);
  l.load_materials(*j);
  l.read_materials(root, gltf_materials, l.geometry_ok);
  if (const json* t = root.get("textures"); t && t->is_object())
    for (auto it = t->begin(); it != t->end(); ++it) l.listed_textures.insert(it.key());
  l.read_textures(root);
  const size_t glb_lights = l.scene.lights.size();
  l.read_lights(root);
  l.count_listed_lights = l.scene.lights.size() - glb_lights;
  l.read_probes(root);
  l.read_views(root);
  l.read_policy(root);
  root.finish();
  l.check_references();
  if (errors.size() != before) return std::nullopt;
  return std::move(l.scene);
}

}  // namespace glint::scene
