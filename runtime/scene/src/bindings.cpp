// A binding's parameters: what "params" may set, the values a draw ends up
// with (binding, glTF value, default) and the glTF data it leaves unused
// (docs/scene.md, "glTF materials").
#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "glint/base/gltf_values.hpp"
#include "glint/base/suggest.hpp"
#include "parts.hpp"

namespace glint::scene::detail {
namespace {

std::string type_name(ParamType t) { return t == ParamType::color ? "color" : "float"; }

// A constant of the parameter's type: a number, or [r, g, b].
bool constant_of(const json& v, const Param& p, glm::dvec3& out, std::string& problem) {
  const bool color = p.type == ParamType::color;
  if (!color && v.is_number()) {
    out = glm::dvec3(v.get<double>());
  } else if (color && v.is_array() && v.size() == 3 && v[0].is_number() && v[1].is_number() && v[2].is_number()) {
    out = glm::dvec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  } else {
    problem = fmt::format("parameter '{}' is a {}: give {} or {{\"gltf\": NAME}}", p.name, type_name(p.type),
                          color ? "[r, g, b]" : "a number");
    return false;
  }
  for (int i = 0; i < (color ? 3 : 1); ++i) {
    const double x = out[i];
    if (!std::isfinite(x)) return problem = "not a finite number", false;
    const double lo = std::isfinite(p.min) ? p.min : 0.0, hi = std::isfinite(p.max) ? p.max : 1e6;
    if (x < lo || x > hi)
      return problem = fmt::format("{} is outside parameter '{}''s range [{}, {}]", x, p.name, lo, hi), false;
  }
  return true;
}

// {"gltf": NAME}: a glTF value of the parameter's type.
bool gltf_source_of(const json& v, const Param& p, std::string& out, std::string& problem) {
  if (!v.is_object() || v.size() != 1 || !v.contains("gltf") || !v["gltf"].is_string())
    return problem = "expected {\"gltf\": NAME}", false;
  const std::string name = v["gltf"].get<std::string>();
  const GltfValueType want = p.type == ParamType::color ? GltfValueType::color : GltfValueType::scalar;
  std::vector<std::string> names;
  for (const auto& x : kGltfValues)
    if (x.type == want) names.push_back(x.name);
  const GltfValue* g = find_gltf_value(name);
  if (!g || g->type != want) {
    return problem = fmt::format("a {} parameter takes a glTF value of: {}{}", type_name(p.type), fmt::join(names, ", "),
                                 did_you_mean(name, names)),
           false;
  }
  out = g->name;
  return true;
}

// The value `name` of a glTF material (a colour's rgb, a number in .x).
glm::dvec3 gltf_value(const vk::GltfMaterial& g, std::string_view name) {
  if (name == "base_color") return {g.base_color[0], g.base_color[1], g.base_color[2]};
  if (name == "emissive") return g.emissive;
  if (name == "metallic") return glm::dvec3(g.metallic);
  if (name == "roughness") return glm::dvec3(g.roughness);
  return glm::dvec3(1.0 - g.roughness);  // gloss
}

bool samples(const Material& m, std::string_view texture) {
  for (const ColorInput* c : {&m.ambient.color, &m.diffuse.color, &m.specular.color, &m.emissive})
    if (c->texture && *c->texture == texture) return true;
  return false;
}

// The glTF values a draw takes: the bindings' and the material's own.
std::set<std::string> taken_values(const Material& m, const std::map<std::string, ParamSetting>& settings) {
  std::set<std::string> out;
  for (const Param& p : m.params) {
    auto it = settings.find(p.name);
    const std::string source = it != settings.end() ? it->second.gltf : p.gltf;
    if (!source.empty()) out.insert(source);
  }
  return out;
}

std::string texture_drop(const vk::GltfTextureRef& t, const char* what) {
  if (t.texcoord != 0) return fmt::format("{} (it reads TEXCOORD_{}; glint reads TEXCOORD_0)", what, t.texcoord);
  if (t.transformed) return fmt::format("{}'s KHR_texture_transform", what);
  if (t.wrap_s != 10497 || t.wrap_t != 10497) return fmt::format("{}'s sampler wrap (glint samples with repeat)", what);
  return "";
}

}  // namespace

bool read_params(const json& params, const std::string& field, const Material& m, const std::string& label,
                 const Errors& errors, std::map<std::string, ParamSetting>& out) {
  if (!params.is_object()) {
    errors.add(label, field, "expected an object of parameter names and values");
    return false;
  }
  bool ok = true;
  std::vector<std::string> names;
  for (const Param& p : m.params) names.push_back(p.name);
  for (auto it = params.begin(); it != params.end(); ++it) {
    const std::string where = key_path(field, it.key());
    const Param* p = m.find_param(it.key());
    if (!p) {
      errors.add(label, where,
                 fmt::format("material '{}' declares no parameter '{}' (it declares: {}){}", m.name, it.key(),
                             names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", ")),
                             did_you_mean(it.key(), names)));
      ok = false;
      continue;
    }
    ParamSetting s;
    std::string problem;
    const bool good = it->is_object() ? gltf_source_of(*it, *p, s.gltf, problem) : constant_of(*it, *p, s.constant, problem);
    if (!good) {
      errors.add(label, where, problem);
      ok = false;
      continue;
    }
    out[p->name] = s;
  }
  return ok;
}

std::map<std::string, glm::dvec3> param_values(const Material& m, const std::map<std::string, ParamSetting>& settings,
                                               const vk::GltfMaterial* gltf, std::vector<std::string>& clamped) {
  std::map<std::string, glm::dvec3> out;
  for (const Param& p : m.params) {
    glm::dvec3 v = p.default_value;
    auto it = settings.find(p.name);
    const std::string source = it != settings.end() ? it->second.gltf : p.gltf;
    if (it != settings.end() && it->second.gltf.empty()) {
      v = it->second.constant;
    } else if (!source.empty() && gltf) {
      const glm::dvec3 g = gltf_value(*gltf, source);
      const double lo = std::isfinite(p.min) ? p.min : 0.0, hi = std::isfinite(p.max) ? p.max : 1e6;
      v = glm::clamp(g, glm::dvec3(lo), glm::dvec3(hi));
      if (v != g)
        clamped.push_back(fmt::format("{} {} clamped into '{}''s range [{}, {}]", source,
                                      p.type == ParamType::color ? fmt::format("({}, {}, {})", g.x, g.y, g.z)
                                                                 : fmt::format("{}", g.x),
                                      p.name, lo, hi));
    }
    out[p.name] = v;
  }
  return out;
}

std::vector<std::string> dropped_gltf_data(const vk::GltfMaterial& g, const Material& m,
                                           const std::map<std::string, ParamSetting>& settings) {
  const std::set<std::string> values = taken_values(m, settings);
  std::vector<std::string> out;
  const bool base_texture = samples(m, gltf_texture_name("base_color"));
  const bool emissive_texture = samples(m, gltf_texture_name("emissive"));
  const glm::dvec3 rgb(g.base_color[0], g.base_color[1], g.base_color[2]);
  if (!values.count("base_color") && rgb != glm::dvec3(1.0))
    out.push_back(fmt::format("baseColorFactor [{}, {}, {}]", rgb.x, rgb.y, rgb.z));
  if (g.base_color[3] != 1.0) out.push_back(fmt::format("baseColorFactor alpha {}", g.base_color[3]));
  if (g.base_color_texture.present()) {
    if (!base_texture) out.push_back("baseColorTexture");
    else if (const std::string d = texture_drop(g.base_color_texture, "baseColorTexture"); !d.empty()) out.push_back(d);
  }
  if (!values.count("emissive") && g.emissive != glm::dvec3(0.0))
    out.push_back(fmt::format("emissiveFactor [{}, {}, {}]", g.emissive.x, g.emissive.y, g.emissive.z));
  if (g.emissive_texture.present()) {
    if (!emissive_texture) out.push_back("emissiveTexture");
    else if (const std::string d = texture_drop(g.emissive_texture, "emissiveTexture"); !d.empty()) out.push_back(d);
  }
  if (!values.count("metallic") && g.metallic != 1.0) out.push_back(fmt::format("metallicFactor {}", g.metallic));
  if (!values.count("roughness") && !values.count("gloss") && g.roughness != 1.0)
    out.push_back(fmt::format("roughnessFactor {}", g.roughness));
  if (g.metallic_roughness_texture) out.push_back("metallicRoughnessTexture");
  if (g.normal_texture) out.push_back("normalTexture");
  if (g.occlusion_texture) out.push_back("occlusionTexture");
  if (g.alpha_mode != "OPAQUE") out.push_back(fmt::format("alphaMode {}", g.alpha_mode));
  if (g.double_sided) out.push_back("doubleSided");
  for (const auto& e : g.extensions) out.push_back(e);
  return out;
}

}  // namespace glint::scene::detail
