// What a scene is made of: the one-file form ("geometry") or a room and
// products ("files" and "placements"), each file read once, each placement
// with its transform and units (docs/scene.md, "Composition").
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "glint/base/files.hpp"
#include "glint/base/names.hpp"
#include "glint/base/suggest.hpp"
#include "parts.hpp"

namespace glint::scene::detail {
namespace {

namespace fs = std::filesystem;

struct Unit {
  const char* name;
  double metres;
};
constexpr Unit kUnits[] = {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}};

// Reads `key` of `o` as units; true (with `out` unchanged) when absent.
bool units_at(Object& o, const std::string& key, double& out) {
  const json* v = o.get(key);
  if (!v) return true;
  if (v->is_number()) {
    const double f = v->get<double>();
    if (std::isfinite(f) && f > 0 && f <= 1e6) return out = f, true;
    o.error(o.field(key), fmt::format("{} is not a positive factor (metres per unit, at most 1e6)", f));
    return false;
  }
  const std::string text = v->is_string() ? v->get<std::string>() : v->dump();
  for (const Unit& u : kUnits)
    if (text == u.name) return out = u.metres, true;
  std::vector<std::string> names;
  for (const Unit& u : kUnits) names.push_back(u.name);
  o.error(o.field(key), fmt::format("\"{}\" is not a unit: give m, cm, mm, in or a positive number of metres per "
                                    "unit{}",
                                    text, did_you_mean(text, names)));
  return false;
}

// A file the scene names, as a path relative to the scene file: a regular file.
bool file_at(Object& o, const std::string& key, const fs::path& dir, fs::path& out, std::string& label) {
  if (!o.string(key, label, true)) return false;
  const fs::path p = dir / label;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    const std::string kind = file_kind_problem(p);
    o.error(o.field(key), fmt::format("file {} {}", (dir / label).lexically_normal().string(),
                                      kind.empty() ? "does not exist" : kind));
    return false;
  }
  out = fs::absolute(p, ec).lexically_normal();
  label = (dir / label).lexically_normal().string();
  return true;
}

// "rotation": a unit quaternion [x, y, z, w] (glTF's order); or
// "rotation_degrees": [x, y, z], turned about x, then y, then z.
bool rotation_of(Object& o, glm::dmat4& out) {
  const json* q = o.get("rotation");
  glm::dvec3 degrees(0.0);
  const bool euler = o.vec3("rotation_degrees", degrees);
  if (q && euler) {
    o.error(o.field("rotation"), "give \"rotation\" or \"rotation_degrees\", not both");
    return false;
  }
  if (euler) {
    const glm::dvec3 r = glm::radians(degrees);
    out = glm::rotate(glm::dmat4(1.0), r.z, {0, 0, 1}) * glm::rotate(glm::dmat4(1.0), r.y, {0, 1, 0}) *
          glm::rotate(glm::dmat4(1.0), r.x, {1, 0, 0});
    return true;
  }
  if (!q) return true;
  std::vector<double> v;
  if (!q->is_array() || q->size() != 4) {
    o.error(o.field("rotation"), "expected a quaternion [x, y, z, w]");
    return false;
  }
  for (size_t i = 0; i < 4; ++i) {
    double x = 0;
    if (!as_number((*q)[i], index_path(o.field("rotation"), i), o.file(), o.errors(), x)) return false;
    v.push_back(x);
  }
  const glm::dquat quat(v[3], v[0], v[1], v[2]);
  if (!(glm::length(quat) > 1e-12)) {
    o.error(o.field("rotation"), "a zero quaternion is no rotation");
    return false;
  }
  out = glm::mat4_cast(quat / glm::length(quat));
  return true;
}

// "scale": a positive number or three.
bool scale_of(Object& o, glm::dvec3& out) {
  const json* s = o.get("scale");
  if (!s) return true;
  if (s->is_number()) {
    out = glm::dvec3(s->get<double>());
  } else if (!o.vec3("scale", out)) {
    return false;
  }
  if (!(out.x > 0 && out.y > 0 && out.z > 0) || !std::isfinite(out.x + out.y + out.z)) {
    o.error(o.field("scale"), "expected a positive number, or three");
    return false;
  }
  return true;
}

void read_file_entry(const std::string& key, const json& v, const std::string& field, Sources& s) {
  GltfFile f;
  f.key = key;
  f.field = field;
  if (v.is_string()) {
    const json entry = json::object({{"file", v}});
    Object o(entry, field, s.label, s.errors);
    if (!file_at(o, "file", s.dir, f.path, f.label)) return;
  } else {
    Object o(v, field, s.label, s.errors);
    if (!o.ok()) return;
    const bool have = file_at(o, "file", s.dir, f.path, f.label);
    units_at(o, "units", f.units);
    s.file_units[key] = f.units;
    f.bindings = o.get("materials");
    o.finish();
    if (!have) return;
  }
  f.ok = read_model(f.path, f.label, s.errors, s.asset_root, f);
  s.files.push_back(std::move(f));
}

void read_placement(const json& v, const std::string& field, const std::map<std::string, size_t>& keys,
                    const std::vector<std::string>& known, Sources& s) {
  Object o(v, field, s.label, s.errors);
  if (!o.ok()) return;
  Placement p;
  p.field = field;
  if (o.string("name", p.name, true))
    if (const std::string problem = name_problem(p.name); !problem.empty()) o.error(o.field("name"), problem);
  std::string file;
  bool ok = o.string("file", file, true);
  if (ok && !keys.count(file)) {
    o.error(o.field("file"), fmt::format("no file \"{}\" in \"files\" (it has: {}){}", file, fmt::join(known, ", "),
                                         did_you_mean(file, known)));
    ok = false;
  }
  glm::dvec3 translation(0.0), scale(1.0);
  glm::dmat4 rotation(1.0);
  double units = ok ? s.file_units.at(file) : 1.0;
  ok = o.vec3("translation", translation) || !o.get("translation") ? ok : false;
  ok = rotation_of(o, rotation) && ok;
  ok = scale_of(o, scale) && ok;
  ok = units_at(o, "units", units) && ok;
  p.bindings = o.get("materials");
  o.string("probe", p.probe);
  o.finish();
  if (!ok) return;
  p.file = keys.at(file);
  p.world = glm::translate(glm::dmat4(1.0), translation) * rotation * glm::scale(glm::dmat4(1.0), scale * units);
  s.placements.push_back(std::move(p));
}

}  // namespace

std::set<std::string> GltfFile::material_names() const {
  std::set<std::string> out;
  for (const auto& m : model.materials) out.insert(m.name);
  return out;
}

void read_sources(Object& root, Sources& s) {
  const json* geometry = root.get("geometry");
  const json* files = root.get("files");
  const json* placements = root.get("placements");
  if (geometry && (files || placements)) {
    root.error("geometry", "give either \"geometry\" (one file) or \"files\" and \"placements\", not both");
    return;
  }
  if (geometry) {
    GltfFile f;
    f.field = "geometry";
    if (!file_at(root, "geometry", s.dir, f.path, f.label)) return;
    f.ok = read_model(f.path, f.label, s.errors, s.asset_root, f);
    s.files.push_back(std::move(f));
    Placement p;
    p.field = "geometry";
    s.placements.push_back(p);
    return;
  }
  if (!files || !placements) {
    root.error(files ? "placements" : "files",
               "missing: a scene gives \"geometry\" (one glTF file), or \"files\" and \"placements\"");
    return;
  }
  Object all(*files, "files", s.label, s.errors);
  if (!all.ok()) return;
  std::map<std::string, size_t> keys;
  std::vector<std::string> known;
  for (auto it = files->begin(); it != files->end(); ++it) {
    known.push_back(it.key());
    s.file_units[it.key()] = 1.0;
    const size_t before = s.files.size();
    read_file_entry(it.key(), it.value(), all.field(it.key()), s);
    if (s.files.size() > before) keys[it.key()] = before;
  }
  if (!placements->is_array()) {
    root.error("placements", "expected an array");
    return;
  }
  for (size_t i = 0; i < placements->size(); ++i) {
    const std::string field = index_path("placements", i);
    const json& v = (*placements)[i];
    // A placement of a file that failed to read is reported at the file.
    if (v.is_object() && v.contains("file") && v["file"].is_string() && s.file_units.count(v["file"]) &&
        !keys.count(v["file"]))
      continue;
    read_placement(v, field, keys, known, s);
  }
  std::set<std::string> names;
  for (const Placement& p : s.placements)
    if (!p.name.empty() && !names.insert(p.name).second)
      s.errors.add(s.label, key_path(p.field, "name"), fmt::format("duplicate placement name \"{}\"", p.name));
}

}  // namespace glint::scene::detail
