// The scene build's input key: one hash over everything a build reads — the
// scene file, its .glb, textures and material sources (imports included),
// glint's version and compiler fingerprint, and the build's options — from
// the files' bytes alone. A build records its input files in report.json,
// so the next build checks whether it is up to date by hashing those files
// again, before any material is parsed, any Vulkan context exists or the
// image module is loaded: milliseconds.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/scene/scene.hpp"

namespace glint::scene_build {

struct InputKey {
  std::string content;                       // the inputs alone (files, glint's version and compiler): 32 hex digits
  std::string key;                           // content and the build's options: 32 hex digits
  std::vector<std::filesystem::path> files;  // every file it covers, absolute, sorted
};

// Every file a loaded scene reads: the scene file, its geometry, its
// textures, and the material sources with everything they import.
std::vector<std::filesystem::path> scene_input_files(const scene::Scene& s);

// The key over `files` (a file that cannot be read counts as missing), each
// named relative to `base` (the scene file's directory), so the key does not
// depend on where the tree lies.
// `known` gives bytes already read (the material sources as the loader read
// them), which are hashed instead of reading the file again.
InputKey input_key(std::vector<std::filesystem::path> files, const std::filesystem::path& base,
                   const std::string& options,
                   const std::map<std::filesystem::path, std::string_view>& known = {});

// report.json's "inputs": the key and the files relative to `base`; and the
// files back (absolute) from such a record, or nothing when it is malformed.
nlohmann::ordered_json inputs_record(const InputKey& key, const std::filesystem::path& base);
std::optional<std::vector<std::filesystem::path>> recorded_inputs(const nlohmann::json& report,
                                                                  const std::filesystem::path& base);

}  // namespace glint::scene_build
