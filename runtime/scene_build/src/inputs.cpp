#include "glint/scene_build/inputs.hpp"

#include <algorithm>
#include <set>

#include "glint/base/files.hpp"
#include "glint/base/hash.hpp"
#include "glint/compiler/variant_compiler.hpp"
#include "glint/compiler/version.hpp"

namespace fs = std::filesystem;

namespace glint::scene_build {

std::vector<fs::path> scene_input_files(const scene::Scene& s) {
  std::set<fs::path> files{s.file};
  files.insert(s.geometry.begin(), s.geometry.end());
  if (s.environment) files.insert(s.environment->files.begin(), s.environment->files.end());
  files.insert(s.geometry_files.begin(), s.geometry_files.end());
  for (const auto& [name, t] : s.textures) files.insert(t.file);
  if (s.materials)
    for (const auto& p : s.materials->sources.paths) files.insert(p);
  return {files.begin(), files.end()};
}

InputKey input_key(std::vector<fs::path> files, const fs::path& base, const std::string& options,
                   const std::map<fs::path, std::string_view>& known) {
  for (auto& f : files) f = fs::absolute(f).lexically_normal();
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  Hasher h;
  // The running glint itself: a rebuilt baker or renderer gives other bytes
  // from the same inputs, so neither "up to date" nor the stage cache may
  // reuse what another build of glint produced.
  h.add("glint-build-inputs-v4").add(version()).add(build_identity());
  // The compiler's own fingerprint (tools and sources), through the key of a
  // fixed variant: a rebuilt compiler changes every build's key.
  h.add(variant_cache_key(Variant{0, "fingerprint", Features{}}, CompileOptions{}));
  InputKey out;
  for (const auto& f : files) {
    h.add(f.lexically_relative(base).generic_string());
    if (auto k = known.find(f); k != known.end()) {
      h.add("present").add(k->second);
      continue;
    }
    const auto bytes = read_file_bytes(f);
    h.add(bytes ? "present" : "missing").add(bytes ? *bytes : "");
  }
  out.files = std::move(files);
  out.content = h.hex();
  // The options on top, so stages that do not depend on them can key on
  // `content` without reading the inputs a second time.
  out.key = Hasher{}.add(out.content).add(options).hex();
  return out;
}

nlohmann::ordered_json inputs_record(const InputKey& key, const fs::path& base) {
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const auto& f : key.files) files.push_back(f.lexically_relative(base).generic_string());
  return {{"key", key.key}, {"files", files}};
}

std::optional<std::vector<fs::path>> recorded_inputs(const nlohmann::json& report, const fs::path& base) {
  const auto inputs = report.find("inputs");
  if (inputs == report.end() || !inputs->is_object()) return std::nullopt;
  const auto files = inputs->find("files");
  if (files == inputs->end() || !files->is_array() || files->empty()) return std::nullopt;
  std::vector<fs::path> out;
  for (const auto& f : *files) {
    if (!f.is_string()) return std::nullopt;
    out.push_back((base / f.get<std::string>()).lexically_normal());
  }
  return out;
}

}  // namespace glint::scene_build
