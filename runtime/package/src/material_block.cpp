// The Material block of a selected variant, from the manifest's uniform
// record: constants, parameter defaults or the caller's values, member
// overrides, and environment_lod from the bound environment.
#include "glint/package/package.hpp"

namespace glint::package {
namespace {

using json = nlohmann::json;

using manifest::numbers;

std::optional<std::vector<unsigned char>> pack(const Selection& s, const json& reflection, const Values& values,
                                               std::string& error) {
  if (!s.material || !s.variant) {
    error = "pack_material_block: an empty selection";
    return std::nullopt;
  }
  const Material& m = *s.material;
  const json* block = nullptr;
  if (reflection.contains("uniform_blocks") && reflection["uniform_blocks"].is_array())
    for (const auto& b : reflection["uniform_blocks"])
      if (b.is_object() && b.value("block", std::string()) == "Material") block = &b;
  if (!block) {
    error = "variant " + key_hex(s.variant->key) + ": the reflection declares no Material block";
    return std::nullopt;
  }
  for (const auto& [name, v] : values.params) {
    bool known = false;
    for (const auto& p : m.params) known = known || p.name == name;
    if (!known) {
      error = "material '" + m.name + "' has no parameter '" + name + "'";
      return std::nullopt;
    }
  }
  BlockWriter w(*block);
  for (const auto& member : (*block)["members"]) {
    const std::string name = member.value("name", std::string());
    std::vector<double> v;
    if (auto o = values.members.find(name); o != values.members.end()) {
      v = o->second;
    } else if (name == glint::member(MemberId::environment_lod).name) {
      if (!s.environment) {
        error = "material '" + m.name + "', member environment_lod: no environment is bound; give its gloss table "
                "(mirror slope, g1, slope, last level) in Values::members";
        return std::nullopt;
      }
      v = s.environment->lod.components();
    } else if (m.uniforms.contains(name)) {
      const json& u = m.uniforms[name];
      if (u.contains("param")) {
        const std::string param = u["param"].get<std::string>();
        auto p = values.params.find(param);
        v = p != values.params.end() ? p->second : numbers(u.value("default", json()));
      } else {
        v = numbers(u.value("value", json()));
      }
    } else {
        error = "material '" + m.name + "' (variant " + key_hex(s.variant->key) + "): the reflection declares Material." +
              name + " and the manifest gives no value for it";
      return std::nullopt;
    }
    if (!w.set(name, v, error)) return std::nullopt;
  }
  return w.bytes();
}

}  // namespace

std::optional<std::vector<unsigned char>> pack_material_block(const Package&, const Selection& s,
                                                              const json& reflection, const Values& values,
                                                              std::string& error) {
  try {
    return pack(s, reflection, values, error);
  } catch (const std::exception& e) {  // a malformed manifest or reflection record
    error = std::string("pack_material_block: malformed manifest or reflection: ") + e.what();
    return std::nullopt;
  }
}

}  // namespace glint::package
