// Rendered images as files, through glint's image interface
// (glint/image/image_file.hpp): EXR holds linear float RGBA; PNG is an 8-bit
// sRGB-encoded preview. Writes go to a temporary and are renamed, so no
// half-written image is ever left behind.
#pragma once

#include <filesystem>
#include <string>

#include "glint/runtime/renderer.hpp"

namespace glint::vk {

// Format by extension: .exr (linear, 32-bit float) or .png (sRGB preview).
bool write_image(const std::filesystem::path& path, const ImageRGBA& image, std::string& error);
// The same into memory, for a set of outputs written together
// (OutputSet, atomic_file.hpp).
bool encode_image(const std::filesystem::path& path, const ImageRGBA& image, std::string& bytes, std::string& error);

// Linear → sRGB transfer function (IEC 61966-2-1), for previews.
double linear_to_srgb(double v);

// Loads a glTF 2.0 binary (.glb): every triangle primitive of every mesh,
// through tinygltf, or through libdraco when the file requires
// KHR_draco_mesh_compression; positions, normals (accumulated face normals
// when absent) and UVs (zero when absent), merged into one mesh. Node
// transforms are not applied; scenes read the same file through read_glb
// (gltf.hpp), which keeps the primitives and the node hierarchy apart.
bool load_glb(const std::filesystem::path& path, Mesh& out, std::string& error);

}  // namespace glint::vk
