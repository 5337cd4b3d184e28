#include "glint/base/manifest.hpp"

#include <cmath>
#include <cstdlib>

#include "glint/base/hash.hpp"

namespace glint::manifest {
namespace {

ordered_json vec_json(const std::vector<double>& v) {
  ordered_json a = ordered_json::array();
  for (double x : v) a.push_back(x);
  return a;
}

// A member's value as the manifest writes it: a number for a scalar, an
// array for a vector.
ordered_json member_json(const std::vector<double>& v) { return v.size() == 1 ? ordered_json(v[0]) : vec_json(v); }

bool boolean_field(const json& j, const char* key, bool fallback = false) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_boolean()) return fallback;
  return j[key].get<bool>();
}

const json& member_of(const json& j, const char* key) {
  static const json kNull;
  return j.is_object() && j.contains(key) ? j[key] : kNull;
}

uint64_t key_of(const std::string& hex) { return std::strtoull(hex.c_str(), nullptr, 16); }

}  // namespace

std::string string_field(const json& j, const char* key, const std::string& fallback) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_string()) return fallback;
  return j[key].get<std::string>();
}

int int_field(const json& j, const char* key, int fallback) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number_integer()) return fallback;
  return j[key].get<int>();
}

double number_field(const json& j, const char* key, double fallback) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return fallback;
  return j[key].get<double>();
}

std::vector<double> numbers(const json& j) {
  std::vector<double> out;
  if (j.is_number()) out.push_back(j.get<double>());
  if (j.is_array())
    for (const auto& x : j)
      if (x.is_number()) out.push_back(x.get<double>());
  return out;
}

// --- the seal --------------------------------------------------------------------

void seal(ordered_json& manifest) {
  manifest.erase(kManifestHashField);
  const std::string hash = content_hash(manifest.dump(2));
  manifest[kManifestHashField] = hash;
}

bool sealed(const std::string& text, std::string& problem) {
  ordered_json m = ordered_json::parse(text, nullptr, false);
  if (m.is_discarded() || !m.is_object()) return problem = "not valid JSON", false;
  const auto it = m.find(kManifestHashField);
  if (it == m.end() || !it->is_string()) return problem = std::string("it has no ") + kManifestHashField, false;
  const std::string recorded = it->get<std::string>();
  m.erase(kManifestHashField);
  const std::string actual = content_hash(m.dump(2));
  if (actual != recorded)
    return problem = "its content hash " + actual + " differs from the " + kManifestHashField + " " + recorded +
                     " it records: it was changed after glint wrote it",
           false;
  return true;
}

// --- a variant's modules, recorded in its reflection ------------------------------

void record_modules(ordered_json& reflection, uint64_t key, const std::map<std::string, std::string>& blobs) {
  reflection["variant"] = key_hex(key);
  ordered_json modules = ordered_json::object();
  for (const auto& [name, bytes] : blobs) {
    const size_t dot = name.find('.');
    if (dot == std::string::npos || name == "reflection.json") continue;
    modules[name.substr(0, dot)][name.substr(dot + 1)] = content_hash(bytes);
  }
  reflection["modules"] = modules;
}

std::string module_mismatch(const json& reflection, uint64_t key, const std::string& target, const std::string& stage,
                            std::string_view bytes) {
  const std::string recorded = string_field(reflection, "variant");
  if (recorded != key_hex(key))
    return "the reflection is " + (recorded.empty() ? std::string("no variant's") : "variant " + recorded + "'s") +
           ", not variant " + key_hex(key) + "'s";
  const std::string hash = string_field(member_of(member_of(reflection, "modules"), target.c_str()), stage.c_str());
  if (hash.empty()) return "variant " + key_hex(key) + "'s reflection records no " + target + " " + stage + " module";
  if (hash != content_hash(bytes))
    return "it is not variant " + key_hex(key) + "'s " + target + " " + stage + " module (its reflection records " +
           hash + ", the file is " + content_hash(bytes) + ")";
  return {};
}

// --- files -------------------------------------------------------------------

ordered_json to_json(const FileRef& f) {
  ordered_json j{{"file", f.file}, {"hash", f.hash}};
  if (f.size) j["size"] = *f.size;
  return j;
}

FileRef file_ref_from_json(const json& j) {
  FileRef f;
  f.file = string_field(j, "file");
  f.hash = string_field(j, "hash");
  if (j.is_object() && j.contains("size") && j["size"].is_number_unsigned()) f.size = j["size"].get<size_t>();
  return f;
}

// --- features ------------------------------------------------------------------

ordered_json to_json(const Features& f) {
  ordered_json j;
  for (Term t : kAllTerms) j[term_name(t)] = f.has(t);
  ordered_json tex = ordered_json::object();
  for (Term t : kAllTerms)
    if (f.is_textured(t)) tex[term_name(t)] = true;
  j["textured"] = tex;
  j["specular_model"] = specular_model_name(f.model);
  j["reflection"] = reflection_mode_name(f.reflection);
  j["correction"] = correction_name(f.correction);
  j["depth_steps"] = f.depth_steps;
  j["distance_blur"] = f.distance_blur;
  j["lights"] = f.lights;
  j["precision"] = precision_name(f.precision);
  return j;
}

bool features_from_json(const json& j, Features& out) {
  Features f;
  for (Term t : kAllTerms) {
    f.term[size_t(t)] = boolean_field(j, term_name(t));
    f.textured[size_t(t)] = boolean_field(member_of(j, "textured"), term_name(t));
  }
  bool ok = parse_specular_model(string_field(j, "specular_model", "phong"), f.model) &&
            parse_reflection_mode(string_field(j, "reflection", "off"), f.reflection) &&
            parse_correction(string_field(j, "correction", "none"), f.correction) &&
            parse_precision(string_field(j, "precision", "full"), f.precision);
  f.depth_steps = int_field(j, "depth_steps");
  f.distance_blur = boolean_field(j, "distance_blur");
  f.lights = int_field(j, "lights");
  out = f;
  return ok;
}

// --- materials -------------------------------------------------------------------

ordered_json to_json(const ParamRecord& p) {
  ordered_json j;
  j["name"] = p.name;
  j["type"] = p.type;
  j["default"] = p.type == "color" ? vec_json(p.default_value)
                                   : ordered_json(p.default_value.empty() ? 0.0 : p.default_value[0]);
  j["min"] = p.min;
  j["max"] = p.max;
  return j;
}

ParamRecord param_from_json(const json& j) {
  ParamRecord p;
  p.name = string_field(j, "name");
  p.type = string_field(j, "type", "float");
  p.default_value = numbers(member_of(j, "default"));
  p.min = number_field(j, "min");
  p.max = number_field(j, "max");
  return p;
}

ordered_json to_json(const TextureRecord& t) {
  ordered_json j;
  j["term"] = t.term;
  j["name"] = t.name;
  j["sampler"] = t.sampler;
  if (!t.file.empty()) {
    j["file"] = t.file;
    j["hash"] = t.hash;
    j["color_space"] = t.color_space;
    j["width"] = t.width;
    j["height"] = t.height;
  } else {
    j["file"] = nullptr;         // a package without a scene ships no texture
    j["color_space"] = nullptr;  // the scene that binds the texture says
  }
  j["wrap"] = t.wrap;
  j["filter"] = t.filter;
  j["mipmaps"] = t.mipmaps;
  return j;
}

TextureRecord texture_from_json(const json& j) {
  TextureRecord t;
  t.term = string_field(j, "term");
  t.name = string_field(j, "name");
  t.sampler = string_field(j, "sampler");
  t.file = string_field(j, "file");
  t.hash = string_field(j, "hash");
  t.color_space = string_field(j, "color_space");
  t.wrap = string_field(j, "wrap", t.wrap);
  t.filter = string_field(j, "filter", t.filter);
  t.mipmaps = boolean_field(j, "mipmaps");
  t.width = int_field(j, "width");
  t.height = int_field(j, "height");
  return t;
}

ordered_json to_json(const MaterialRecord& m) {
  ordered_json j;
  j["name"] = m.name;
  j["source"] = m.source;
  if (!m.base.empty()) j["base"] = m.base;
  ordered_json params = ordered_json::array();
  for (const ParamRecord& p : m.params) params.push_back(to_json(p));
  j["params"] = params;
  j["uniforms"] = m.uniforms;
  ordered_json textures = ordered_json::array();
  for (const TextureRecord& t : m.textures) textures.push_back(to_json(t));
  j["textures"] = textures;
  if (m.reflection) {
    // The probe is scene data: a draw names the one it samples; the
    // material says only how it uses one.
    const ReflectionRecord& r = *m.reflection;
    ordered_json rj;
    rj["correction"] = correction_name(r.correction);
    if (r.correction == CorrectionKind::depth) rj["depth_steps"] = r.depth_steps;
    rj["blur"] = r.blur;
    j["reflection"] = rj;
  }
  j["canonical"] = m.canonical;
  j["lit"] = m.lit;
  j["funnel"] = ordered_json{{"space", m.space}, {"valid", m.valid}, {"selected", m.variants.size()}};
  ordered_json keys = ordered_json::array();
  for (uint64_t k : m.variants) keys.push_back(key_hex(k));
  j["variants"] = keys;
  return j;
}

MaterialRecord material_from_json(const json& j) {
  MaterialRecord m;
  m.name = string_field(j, "name");
  m.source = string_field(j, "source");
  m.base = string_field(j, "base");
  for (const auto& p : member_of(j, "params"))
    if (p.is_object()) m.params.push_back(param_from_json(p));
  if (const json& u = member_of(j, "uniforms"); u.is_object()) m.uniforms = u;
  for (const auto& t : member_of(j, "textures"))
    if (t.is_object()) m.textures.push_back(texture_from_json(t));
  if (const json& r = member_of(j, "reflection"); r.is_object()) {
    ReflectionRecord rr;
    if (!parse_correction(string_field(r, "correction", "none"), rr.correction))
      rr.correction = CorrectionKind::none;
    rr.depth_steps = int_field(r, "depth_steps");
    rr.blur = string_field(r, "blur", rr.blur);
    m.reflection = rr;
  }
  m.canonical = string_field(j, "canonical");
  m.lit = boolean_field(j, "lit");
  const json& funnel = member_of(j, "funnel");
  m.space = uint64_t(number_field(funnel, "space"));
  m.valid = uint64_t(number_field(funnel, "valid"));
  for (const auto& k : member_of(j, "variants"))
    if (k.is_string()) m.variants.push_back(key_of(k.get<std::string>()));
  return m;
}

// --- variants --------------------------------------------------------------------

ordered_json to_json(const VariantRecord& v) {
  ordered_json j;
  j["key"] = key_hex(v.key);
  j["name"] = v.name;
  j["canonical"] = v.canonical;
  j["features"] = to_json(v.features);
  if (v.reflection) {
    j["reflection"] = to_json(*v.reflection);
    j["resources"] = v.resources;
  }
  ordered_json targets;
  for (const std::string& id : v.target_order) {
    ordered_json stages;
    if (auto t = v.targets.find(id); t != v.targets.end())
      for (const char* stage : {"vert", "frag"})
        if (auto s = t->second.find(stage); s != t->second.end()) stages[stage] = to_json(s->second);
    targets[id] = stages;
  }
  j["targets"] = targets;
  return j;
}

VariantRecord variant_from_json(const json& j) {
  VariantRecord v;
  v.key = key_of(string_field(j, "key"));
  v.name = string_field(j, "name");
  v.canonical = string_field(j, "canonical");
  features_from_json(member_of(j, "features"), v.features);
  if (const json& r = member_of(j, "reflection"); r.is_object()) v.reflection = file_ref_from_json(r);
  if (const json& r = member_of(j, "resources"); r.is_object()) v.resources = r;
  if (const json& t = member_of(j, "targets"); t.is_object())
    for (const auto& [target, stages] : t.items()) {
      v.target_order.push_back(target);
      auto& out = v.targets[target];
      if (stages.is_object())
        for (const auto& [stage, file] : stages.items()) out[stage] = file_ref_from_json(file);
    }
  return v;
}

// --- the scene ---------------------------------------------------------------------

ordered_json to_json(const DrawRecord& d) {
  ordered_json j{{"name", d.name},
                 {"material", d.material},
                 {"variant", key_hex(d.key)},
                 {"lights", d.lights},
                 {"precision", precision_name(d.precision)},
                 {"probe", d.probe.empty() ? ordered_json(nullptr) : ordered_json(d.probe)}};
  if (d.environment) j["environment"] = true;
  ordered_json params = ordered_json::object();
  for (const auto& [name, v] : d.params) params[name] = v;
  j["params"] = params;
  if (!d.textures.empty()) {
    ordered_json textures = ordered_json::array();
    for (const TextureRecord& t : d.textures) textures.push_back(to_json(t));
    j["textures"] = textures;
  }
  return j;
}

DrawRecord draw_from_json(const json& j) {
  DrawRecord d;
  d.name = string_field(j, "name");
  d.material = string_field(j, "material");
  d.key = key_of(string_field(j, "variant"));
  d.lights = int_field(j, "lights");
  if (!parse_precision(string_field(j, "precision", "full"), d.precision))
    d.precision = Precision::full;
  d.probe = string_field(j, "probe");
  d.environment = boolean_field(j, "environment", false);
  if (const json& params = member_of(j, "params"); params.is_object())
    for (const auto& [name, v] : params.items()) d.params[name] = numbers(v);
  for (const auto& t : member_of(j, "textures"))
    if (t.is_object()) d.textures.push_back(texture_from_json(t));
  return d;
}

ordered_json to_json(const ProbeRecord& p) {
  ordered_json j;
  j["name"] = p.name;
  j["environment"] = p.environment.empty() ? ordered_json(nullptr) : ordered_json(p.environment);
  j["file"] = p.file;
  j["hash"] = p.file_hash;
  if (!p.distance_file.empty()) {
    j["distance_file"] = p.distance_file;
    j["distance_hash"] = p.distance_hash;
  } else {
    j["distance_file"] = nullptr;
  }
  j["format"] = p.format;
  j["face_size"] = p.face_size;
  j["levels"] = p.levels;
  j["levels_baked"] = p.levels_baked;
  j["gloss"] = ordered_json{{"scale", p.gloss.scale},
                            {"bias", p.gloss.bias},
                            {"exponent", "2^(scale * gloss + bias)"},
                            {"level", "clamp(1 + (lod[1] - gloss) * (gloss > lod[1] ? lod[0] : lod[2]), 0, lod[3])"},
                            {"lod", (p.exponents.empty() ? GlossLod::linear(p.levels) : p.lod).components()}};
  if (!p.exponents.empty()) {
    ordered_json e = ordered_json::array();
    for (double x : p.exponents) e.push_back(std::isinf(x) ? ordered_json("inf") : ordered_json(x));
    j["gloss"]["exponents"] = e;
  }
  // Seamless is Vulkan's (and ES 3's) only behaviour for cubes.
  j["sampler"] = ordered_json{{"wrap", p.wrap}, {"filter", p.filter}, {"mipmap", p.mipmap}, {"seamless", p.seamless}};
  // The Probe block's values, padded to the block table's types.
  ordered_json block;
  for (const BlockMember& m : block_members())
    if (m.block == Block::probe) block[m.name] = member_json(p.block.value(m.id));
  j["block"] = block;
  return j;
}

ProbeRecord probe_from_json(const json& j) {
  ProbeRecord p;
  p.name = string_field(j, "name");
  p.environment = string_field(j, "environment");
  p.file = string_field(j, "file");
  p.file_hash = string_field(j, "hash");
  p.distance_file = string_field(j, "distance_file");
  p.distance_hash = string_field(j, "distance_hash");
  p.format = string_field(j, "format");
  p.face_size = int_field(j, "face_size");
  p.levels = int_field(j, "levels");
  for (const auto& l : member_of(j, "levels_baked"))
    if (l.is_number_integer()) p.levels_baked.push_back(l.get<int>());
  const json& gloss = member_of(j, "gloss");
  p.gloss = GlossMapping{number_field(gloss, "scale", kDefaultGlossScale), number_field(gloss, "bias", kDefaultGlossBias)};
  for (const auto& e : member_of(gloss, "exponents"))
    p.exponents.push_back(e.is_number() ? e.get<double>() : INFINITY);
  // The shader's environment_lod: the record's, or the linear layout's.
  p.lod = GlossLod::linear(p.levels);
  if (const std::vector<double> lod = numbers(member_of(gloss, "lod")); lod.size() == 4)
    p.lod = GlossLod{lod[0], lod[1], lod[2], lod[3]};
  const json& sampler = member_of(j, "sampler");
  p.wrap = string_field(sampler, "wrap", p.wrap);
  p.filter = string_field(sampler, "filter", p.filter);
  p.mipmap = string_field(sampler, "mipmap", p.mipmap);
  p.seamless = boolean_field(sampler, "seamless", true);
  const json& block = member_of(j, "block");
  for (const BlockMember& m : block_members())
    if (m.block == Block::probe) p.block.set(m.id, numbers(member_of(block, m.name)));
  return p;
}

}  // namespace glint::manifest
