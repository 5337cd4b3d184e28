// The glTF reader's pieces that work on the file's JSON alone: materials
// and the images a .glb's binary chunk holds.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/runtime/gltf.hpp"

namespace glint::vk::detail {

// Every material, glTF's defaults where a value is absent; false with
// `error` ("materials[i]...: why") on a malformed one.
bool read_materials(const nlohmann::json& j, std::vector<GltfMaterial>& out, std::string& error);

// Every image, from the bufferView in the binary chunk `bin` each names (a
// Draco file's images; tinygltf reads the others).
bool read_chunk_images(const nlohmann::json& j, std::string_view bin, std::vector<GltfImage>& out, std::string& error);

// An image's MIME type: the declared one, else from the URI's extension.
std::string image_mime(const std::string& declared, const std::string& uri);
// An image's name for messages: its glTF name, or "images[i]".
std::string image_label(const std::string& name, size_t index);

}  // namespace glint::vk::detail
