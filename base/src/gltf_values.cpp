#include "glint/base/gltf_values.hpp"

namespace glint {

const GltfValue* find_gltf_value(std::string_view name) {
  for (const auto& v : kGltfValues)
    if (name == v.name) return &v;
  return nullptr;
}

const GltfTextureSlot* find_gltf_texture(std::string_view name) {
  for (const auto& t : kGltfTextures)
    if (name == t.name) return &t;
  return nullptr;
}

}  // namespace glint
