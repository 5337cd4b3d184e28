// The scene build's input key: one hash over everything a build reads — the
// scene file, its .glb, textures and material sources (imports included),
// glint's version and compiler fingerprint, and the build's options. It is
// computed from the files' bytes alone, before any Vulkan context exists or
// the image module is loaded, so an up-to-date OUT is recognised in
// milliseconds.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace glint::build {

struct InputKey {
  std::string content;                        // the inputs alone (files, glint's version and compiler): 32 hex digits
  std::string key;                            // content and the build's options: 32 hex digits
  std::vector<std::filesystem::path> files;   // every file it covers, sorted
  std::vector<std::string> materials;         // the .glint files the scene names (imports not included)
};

// Nothing when the scene file cannot be read or parsed (the full build then
// reports why).
std::optional<InputKey> input_key(const std::filesystem::path& scene_file, const std::string& options);

}  // namespace glint::build
