#include "glint/build/inputs.hpp"

#include <set>

#include <nlohmann/json.hpp>

#include "glint/compiler/hash.hpp"
#include "glint/compiler/loader.hpp"
#include "glint/compiler/variant_compiler.hpp"
#include "glint/compiler/version.hpp"

namespace fs = std::filesystem;

namespace glint::build {
namespace {

// "FILE.glint:NAME" → FILE, relative to the scene's directory.
void add_material(std::set<std::string>& out, const fs::path& dir, const nlohmann::json& v) {
  if (!v.is_string()) return;
  const std::string s = v.get<std::string>();
  const size_t colon = s.rfind(':');
  if (colon == std::string::npos) return;
  out.insert((dir / s.substr(0, colon)).lexically_normal().string());
}

}  // namespace

std::optional<InputKey> input_key(const fs::path& scene_file, const std::string& options) {
  const auto text = read_file_bytes(scene_file);
  if (!text) return std::nullopt;
  nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  const fs::path dir = fs::absolute(scene_file).parent_path();
  std::set<fs::path> files{fs::absolute(scene_file).lexically_normal()};
  if (auto g = j.find("geometry"); g != j.end() && g->is_string())
    files.insert((dir / g->get<std::string>()).lexically_normal());
  if (auto t = j.find("textures"); t != j.end() && t->is_object())
    for (const auto& [name, tex] : t->items())
      if (tex.is_object() && tex.contains("file") && tex["file"].is_string())
        files.insert((dir / tex["file"].get<std::string>()).lexically_normal());
  std::set<std::string> materials;
  if (auto m = j.find("materials"); m != j.end() && m->is_object())
    for (const auto& [name, v] : m->items()) add_material(materials, dir, v);
  if (auto vs = j.find("views"); vs != j.end() && vs->is_array())
    for (const auto& v : *vs)
      if (v.is_object() && v.contains("objects") && v["objects"].is_array())
        for (const auto& o : v["objects"])
          if (o.is_object() && o.contains("material")) add_material(materials, dir, o["material"]);
  // The material files and everything they import.
  if (!materials.empty()) {
    DiagnosticSink sink;
    SourceSet set = load_sources({materials.begin(), materials.end()}, LoadOptions{}, sink);
    for (const auto& p : set.paths) files.insert(p);
    for (const auto& m : materials) files.insert(fs::path(m));
  }
  Hasher h;
  // The running glint itself: a rebuilt baker or renderer gives other bytes
  // from the same inputs, so neither "up to date" nor the stage cache may
  // reuse what another build of glint produced.
  h.add("glint-build-inputs-v3").add(version()).add(build_identity());
  // The compiler's own fingerprint (tools and sources), through the key of a
  // fixed variant: a rebuilt compiler changes every build's key.
  h.add(variant_cache_key(Variant{0, "fingerprint", Features{}}, CompileOptions{}));
  InputKey out;
  for (const auto& f : files) {
    const auto bytes = read_file_bytes(f);
    h.add(f.string()).add(bytes ? "present" : "missing").add(bytes ? *bytes : std::string());
    out.files.push_back(f);
  }
  out.content = h.hex();
  // The options on top, so stages that do not depend on them can key on
  // `content` without reading the inputs a second time.
  out.key = Hasher{}.add(out.content).add(options).hex();
  out.materials.assign(materials.begin(), materials.end());
  return out;
}

}  // namespace glint::build
