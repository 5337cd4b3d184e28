// Opening a package: the manifest read into plain records, variant
// selection by the key a query implies, and module/file reads checked
// against the manifest's hashes.
#include "glint/package/package.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#define XXH_INLINE_ALL
#include <xxhash.h>

namespace glint::package {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

std::string hex64(uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string str(const json& j, const char* key, std::string fallback = {}) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_string()) return fallback;
  return j[key].get<std::string>();
}

int integer(const json& j, const char* key, int fallback = 0) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return fallback;
  return j[key].get<int>();
}

double number(const json& j, const char* key, double fallback = 0.0) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return fallback;
  return j[key].get<double>();
}

std::vector<double> numbers(const json& j) {
  std::vector<double> out;
  if (j.is_number()) out.push_back(j.get<double>());
  if (j.is_array())
    for (const auto& x : j) out.push_back(x.is_number() ? x.get<double>() : 0.0);
  return out;
}

void read_vec3(const json& j, const char* key, double (&out)[3]) {
  if (!j.is_object() || !j.contains(key)) return;
  auto v = numbers(j[key]);
  for (size_t i = 0; i < 3 && i < v.size(); ++i) out[i] = v[i];
}

ModuleFile module_file(const json& j) {
  ModuleFile f;
  f.file = str(j, "file");
  f.hash = str(j, "hash");
  if (j.is_object() && j.contains("size") && j["size"].is_number_unsigned()) f.size = j["size"].get<size_t>();
  return f;
}

Variant parse_variant(const json& j) {
  Variant v;
  v.key_hex = str(j, "key");
  v.key = std::strtoull(v.key_hex.c_str(), nullptr, 16);
  v.name = str(j, "name");
  v.canonical = str(j, "canonical");
  v.features = j.value("features", json::object());
  v.lights = integer(v.features, "lights");
  v.precision = str(v.features, "precision", "full");
  v.reflection = str(v.features, "reflection", "off");
  v.correction = str(v.features, "correction", "none");
  v.resources = j.value("resources", json::object());
  if (j.contains("reflection")) v.reflection_file = module_file(j["reflection"]);
  if (j.contains("targets") && j["targets"].is_object())
    for (const auto& [target, stages] : j["targets"].items())
      if (stages.is_object())
        for (const auto& [stage, file] : stages.items()) v.targets[target][stage] = module_file(file);
  return v;
}

Material parse_material(const json& j) {
  Material m;
  m.name = str(j, "name");
  m.probe = str(j, "probe");
  m.correction = j.contains("reflection") ? str(j["reflection"], "correction", "none") : "none";
  m.canonical = str(j, "canonical");
  m.lit = j.value("lit", false);
  for (const auto& p : j.value("params", json::array())) {
    Param q;
    q.name = str(p, "name");
    q.type = str(p, "type", "float");
    q.default_value = numbers(p.value("default", json()));
    q.min = number(p, "min");
    q.max = number(p, "max");
    m.params.push_back(std::move(q));
  }
  m.uniforms = j.value("uniforms", json::object());
  for (const auto& t : j.value("textures", json::array())) {
    TextureDescriptor d;
    d.term = str(t, "term");
    d.name = str(t, "name");
    d.sampler = str(t, "sampler");
    d.file = str(t, "file");
    d.hash = str(t, "hash");
    d.color_space = str(t, "color_space");
    d.wrap = str(t, "wrap", "repeat");
    d.filter = str(t, "filter", "linear");
    d.mipmaps = t.value("mipmaps", false);
    d.width = integer(t, "width");
    d.height = integer(t, "height");
    m.textures.push_back(std::move(d));
  }
  for (const auto& k : j.value("variants", json::array()))
    if (k.is_string()) m.variant_keys.push_back(k.get<std::string>());
  return m;
}

EnvironmentDescriptor parse_probe(const json& j) {
  EnvironmentDescriptor e;
  e.probe = str(j, "name");
  e.file = str(j, "file");
  e.file_hash = str(j, "hash");
  e.distance_file = str(j, "distance_file");
  e.distance_hash = str(j, "distance_hash");
  e.format = str(j, "format");
  e.face_size = integer(j, "face_size");
  e.levels = integer(j, "levels");
  for (const auto& l : j.value("levels_baked", json::array()))
    if (l.is_number_integer()) e.levels_baked.push_back(l.get<int>());
  const json gloss = j.value("gloss", json::object());
  e.gloss_scale = number(gloss, "scale", 10.0);
  e.gloss_bias = number(gloss, "bias", 1.0);
  const double s = std::max(e.levels - 1, 0);
  e.lod = {s, e.levels > 1 ? 1.0 - 1.0 / s : 1.0, s, s};
  if (const json lod = gloss.value("lod", json()); lod.is_array() && lod.size() == 4)
    for (size_t i = 0; i < 4; ++i)
      if (lod[i].is_number()) e.lod[i] = lod[i].get<double>();
  const json sampler = j.value("sampler", json::object());
  e.wrap = str(sampler, "wrap", e.wrap);
  e.filter = str(sampler, "filter", e.filter);
  e.mipmap = str(sampler, "mipmap", e.mipmap);
  e.seamless = sampler.value("seamless", true);
  const json block = j.value("block", json::object());
  read_vec3(block, "center", e.center);
  read_vec3(block, "box_min", e.box_min);
  read_vec3(block, "box_max", e.box_max);
  e.radius = number(block, "radius");
  e.offset_distance = number(block, "offset_distance");
  return e;
}

// `canonical` with its light count and precision replaced.
std::string with_axes(const std::string& canonical, int lights, const std::string& precision) {
  std::string out;
  size_t start = 0;
  while (start <= canonical.size()) {
    size_t bar = canonical.find('|', start);
    if (bar == std::string::npos) bar = canonical.size();
    std::string field = canonical.substr(start, bar - start);
    if (field.rfind("l=", 0) == 0) field = "l=" + std::to_string(lights);
    if (field.rfind("p=", 0) == 0) field = "p=" + precision;
    if (!out.empty()) out += '|';
    out += field;
    start = bar + 1;
  }
  return out;
}

}  // namespace

std::string describe_variant(std::string_view key_hex, int lights, std::string_view precision,
                             std::string_view correction) {
  return std::string(key_hex) + " (lights " + std::to_string(lights) + ", precision " + std::string(precision) +
         ", correction " + std::string(correction) + ")";
}

std::string variant_key(std::string_view canonical) {
  const std::string s = "glint.variant.v1|" + std::string(canonical);
  return hex64(XXH3_64bits(s.data(), s.size()));
}

std::string content_hash(std::string_view bytes) {
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  return hex64(h.high64) + hex64(h.low64);
}

std::optional<Package> Package::open(const fs::path& dir, std::string& error) {
  const fs::path file = dir / "manifest.json";
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    error = file.string() + ": cannot read the manifest (not a glint package?)";
    return std::nullopt;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  Package p;
  p.dir_ = dir;
  p.manifest_ = json::parse(ss.str(), nullptr, false);
  if (p.manifest_.is_discarded() || !p.manifest_.is_object()) {
    error = file.string() + ": not valid JSON";
    return std::nullopt;
  }
  if (str(p.manifest_, "format") != "glint-package") {
    error = file.string() + ": not a glint package manifest (\"format\" is not \"glint-package\")";
    return std::nullopt;
  }
  const int version = integer(p.manifest_, "format_version", -1);
  if (version != kFormatVersion) {
    error = file.string() + ": format_version " + std::to_string(version) + " is not supported (this library reads " +
            std::to_string(kFormatVersion) + "); rebuild the package with this glint";
    return std::nullopt;
  }
  try {
    for (const auto& t : p.manifest_.at("options").value("targets", json::array())) p.targets_.push_back(t.get<std::string>());
    for (const auto& m : p.manifest_.value("materials", json::array())) p.materials_.push_back(parse_material(m));
    for (const auto& v : p.manifest_.value("variants", json::array())) p.variants_.push_back(parse_variant(v));
    if (p.manifest_.contains("scene"))
      for (const auto& d : p.manifest_["scene"].value("draws", json::array())) {
        Draw dr;
        dr.name = str(d, "name");
        dr.material = str(d, "material");
        dr.key_hex = str(d, "variant");
        dr.lights = integer(d, "lights");
        dr.precision = str(d, "precision", "full");
        dr.probe = str(d, "probe");
        p.draws_.push_back(std::move(dr));
      }
  } catch (const std::exception& e) {
    error = file.string() + ": malformed manifest: " + e.what();
    return std::nullopt;
  }
  return p;
}

const Material* Package::find_material(std::string_view name) const {
  for (const auto& m : materials_)
    if (m.name == name) return &m;
  return nullptr;
}

const Variant* Package::find_variant(std::string_view key_hex) const {
  for (const auto& v : variants_)
    if (v.key_hex == key_hex) return &v;
  return nullptr;
}

std::optional<EnvironmentDescriptor> Package::environment(std::string_view probe) const {
  if (!manifest_.contains("probes") || !manifest_["probes"].is_array()) return std::nullopt;
  try {
    for (const auto& j : manifest_["probes"])
      if (j.is_object() && str(j, "name") == probe) return parse_probe(j);
  } catch (const std::exception&) {
    // A malformed probe record is no probe.
  }
  return std::nullopt;
}

std::optional<Selection> Package::select(std::string_view material, const Query& query, std::string& error) const {
  const Material* m = find_material(material);
  if (!m) {
    error = "the package has no material '" + std::string(material) + "'";
    return std::nullopt;
  }
  // Every variant of a material shares its folded features; light count and
  // precision are the query's.
  if (m->canonical.empty()) {
    error = "material '" + m->name + "': the manifest gives no variant template (canonical)";
    return std::nullopt;
  }
  const int lights = m->lit ? query.lights : 0;
  if (query.precision != "full" && query.precision != "relaxed") {
    error = "precision '" + query.precision + "': expected full or relaxed";
    return std::nullopt;
  }
  const std::string key = variant_key(with_axes(m->canonical, lights, query.precision));
  const Variant* v = find_variant(key);
  if (!v) {
    std::string have;
    for (const auto& k : m->variant_keys)
      if (const Variant* o = find_variant(k))
        have += std::string(have.empty() ? "" : "; ") + "lights " + std::to_string(o->lights) + " " + o->precision;
    error = "material '" + m->name + "': the package lacks variant " +
            describe_variant(key, lights, query.precision, m->correction) + " (it has: " +
            (have.empty() ? "none" : have) + ")";
    return std::nullopt;
  }
  Selection s;
  s.material = m;
  s.variant = v;
  if (!m->probe.empty()) {
    s.environment = environment(m->probe);
    if (!s.environment && manifest_.contains("probes")) {
      error = "material '" + m->name + "' (variant " + describe_variant(key, lights, query.precision, m->correction) +
              "): the package lacks its probe '" + m->probe + "'";
      return std::nullopt;
    }
  }
  return s;
}

std::optional<std::string> Package::read_file(std::string_view relative, std::string_view hash,
                                              std::string& error) const {
  if (relative.empty() || fs::path(relative).is_absolute()) {
    error = "'" + std::string(relative) + "': not a path relative to the package";
    return std::nullopt;
  }
  const fs::path path = dir_ / fs::path(relative);
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path.string() + ": missing or unreadable";
    return std::nullopt;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  std::string bytes = ss.str();
  if (!hash.empty() && content_hash(bytes) != hash) {
    error = path.string() + ": content hash " + content_hash(bytes) + " differs from the manifest's " +
            std::string(hash);
    return std::nullopt;
  }
  return bytes;
}

std::optional<std::string> Package::read_module(const Variant& v, std::string_view target, std::string_view stage,
                                                std::string& error) const {
  auto t = v.targets.find(std::string(target));
  if (t == v.targets.end()) {
    error = "variant " + v.key_hex + " (" + v.name + ") has no modules for target '" + std::string(target) + "'";
    return std::nullopt;
  }
  auto s = t->second.find(std::string(stage));
  if (s == t->second.end()) {
    error = "variant " + v.key_hex + " (" + v.name + ") has no " + std::string(stage) + " module for target '" +
            std::string(target) + "'";
    return std::nullopt;
  }
  auto bytes = read_file(s->second.file, s->second.hash, error);
  if (bytes && bytes->size() != s->second.size) {
    error = (dir_ / s->second.file).string() + ": " + std::to_string(bytes->size()) + " bytes, the manifest says " +
            std::to_string(s->second.size);
    return std::nullopt;
  }
  return bytes;
}

std::optional<json> Package::read_reflection(const Variant& v, std::string& error) const {
  auto bytes = read_file(v.reflection_file.file, v.reflection_file.hash, error);
  if (!bytes) return std::nullopt;
  json j = json::parse(*bytes, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error = (dir_ / v.reflection_file.file).string() + ": not valid reflection JSON";
    return std::nullopt;
  }
  return j;
}

}  // namespace glint::package
