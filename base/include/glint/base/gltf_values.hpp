// The glTF material values a glint material can take (docs/language.md,
// "glTF values"; docs/scene.md, "glTF materials"): one table that the
// language checks names against and the scene loader reads values by.
#pragma once

#include <string>
#include <string_view>

namespace glint {

enum class GltfValueType { color, scalar };

struct GltfValue {
  const char* name;     // as written: gltf("base_color")
  GltfValueType type;
  const char* source;   // where in the glTF material it comes from
};

inline constexpr GltfValue kGltfValues[] = {
    {"base_color", GltfValueType::color, "pbrMetallicRoughness.baseColorFactor (its rgb; linear)"},
    {"emissive", GltfValueType::color, "emissiveFactor × KHR_materials_emissive_strength"},
    {"metallic", GltfValueType::scalar, "pbrMetallicRoughness.metallicFactor"},
    {"roughness", GltfValueType::scalar, "pbrMetallicRoughness.roughnessFactor"},
    {"gloss", GltfValueType::scalar, "1 − pbrMetallicRoughness.roughnessFactor"},
};

// The glTF textures a material can sample: texture(gltf("base_color")).
struct GltfTextureSlot {
  const char* name;
  const char* source;
};
inline constexpr GltfTextureSlot kGltfTextures[] = {
    {"base_color", "pbrMetallicRoughness.baseColorTexture (sRGB)"},
    {"emissive", "emissiveTexture (sRGB)"},
};

const GltfValue* find_gltf_value(std::string_view name);
const GltfTextureSlot* find_gltf_texture(std::string_view name);

// A glTF texture's name among a material's textures: "gltf:" + slot. The
// prefix is reserved: texture("gltf:...") is refused in the language.
inline constexpr std::string_view kGltfTexturePrefix = "gltf:";
inline std::string gltf_texture_name(std::string_view slot) { return std::string(kGltfTexturePrefix) + std::string(slot); }
inline bool is_gltf_texture(std::string_view name) { return name.substr(0, kGltfTexturePrefix.size()) == kGltfTexturePrefix; }
// The slot of a glTF texture name ("base_color" for "gltf:base_color").
inline std::string_view gltf_texture_slot(std::string_view name) { return name.substr(kGltfTexturePrefix.size()); }

}  // namespace glint
