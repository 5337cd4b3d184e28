// glTF 2.0 files (.glb, or .gltf with its buffers and images) as glint reads
// them: every mesh's triangle primitives (through tinygltf, or libdraco for
// KHR_draco_mesh_compression in a .glb), the materials with the PBR data a
// glint material can take (docs/scene.md, "glTF materials"), the images as
// their encoded bytes, the node hierarchy with its raw transforms, and
// KHR_lights_punctual lights. One reader serves both `load_glb` (one merged
// mesh for `glint render`) and the scene loader (instances with transforms).
#pragma once

#include <filesystem>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/runtime/mesh.hpp"

namespace glint::vk {

struct GlbPrimitive {
  Mesh mesh;          // positions, normals (face normals when absent), UVs (zero when absent)
  int material = -1;  // index into GlbModel::materials, -1 for none
};

struct GlbNode {
  std::string name;
  int mesh = -1;
  int light = -1;     // KHR_lights_punctual light index, -1 for none
  std::vector<int> children;
  // As stored: `matrix` (16, column-major) or translation (3), rotation
  // (4, quaternion x y z w) and scale (3); empty when absent.
  std::vector<double> matrix, translation, rotation, scale;
};

struct GlbLight {
  std::string name;
  std::string type;   // "point", "spot" or "directional"
  glm::dvec3 color{1.0};
  double intensity = 1.0;
  double range = 0.0; // 0: infinite
};

// A material's texture reference (textureInfo) with its sampler's wrap modes.
struct GltfTextureRef {
  int image = -1;            // index into GlbModel::images; -1: none
  int texcoord = 0;          // TEXCOORD_n
  int wrap_s = 10497, wrap_t = 10497;  // sampler wrap modes (10497: REPEAT, glTF's default)
  bool transformed = false;  // carries KHR_texture_transform
  bool present() const { return image >= 0; }
};

// A glTF material as stored, glTF's defaults where a value is absent.
struct GltfMaterial {
  std::string name;
  std::array<double, 4> base_color{1.0, 1.0, 1.0, 1.0};  // pbrMetallicRoughness.baseColorFactor (linear)
  GltfTextureRef base_color_texture;                     // sRGB
  glm::dvec3 emissive{0.0};  // emissiveFactor × KHR_materials_emissive_strength
  GltfTextureRef emissive_texture;                       // sRGB
  double metallic = 1.0, roughness = 1.0;
  bool metallic_roughness_texture = false, normal_texture = false, occlusion_texture = false;
  std::string alpha_mode = "OPAQUE";
  bool double_sided = false;
  std::vector<std::string> extensions;  // the material's others (KHR_materials_emissive_strength is read)
};

// An image as its file would hold it: PNG or JPEG bytes, decoded by glint's
// image reader under its budgets.
struct GltfImage {
  std::string name;       // its glTF name, or "images[i]"
  std::string mime_type;  // "image/png", "image/jpeg" (from the URI's extension when absent)
  std::string bytes;
};

struct GlbModel {
  std::vector<std::vector<GlbPrimitive>> meshes;  // per glTF mesh, its triangle primitives
  std::vector<std::vector<int>> primitive_index;  // per mesh: the glTF primitive index of each entry
  std::vector<GltfMaterial> materials;            // per glTF material
  std::vector<GltfImage> images;                  // per glTF image
  std::vector<GlbNode> nodes;
  std::vector<int> roots;                         // the default scene's root nodes
  std::vector<GlbLight> lights;
  std::vector<std::filesystem::path> external_files;  // every file its buffers and images named, read
};

// The most a glTF reader accepts: the file itself, and its JSON's nesting
// depth (arrays and objects), checked by a scan before any JSON parser sees
// the text, so that a few kilobytes of brackets cannot exhaust the stack.
inline constexpr uintmax_t kMaxGltfBytes = uintmax_t(2) << 30;
inline constexpr int kMaxGltfJsonDepth = 64;

// Where a glTF file's external buffers and images may come from: they
// resolve relative to the glTF file, as glTF says, and must lie under
// `root` (empty: the glTF file's own folder), as regular files; anything
// else (a path that leaves the root, an absolute path, a device) is refused.
struct GltfReadOptions {
  std::filesystem::path root;
};

// The deepest nesting of arrays and objects in JSON text (strings skipped),
// stopping once it passes `limit`.
int json_depth(std::string_view text, int limit);

// Reads a .glb, or a .gltf (JSON text) with its external or embedded
// buffers and images. Non-triangle primitives and primitives without
// POSITION are skipped. Errors (unreadable file, malformed accessor, index
// out of range, nesting past kMaxGltfJsonDepth, an external reference
// outside the root, a Draco-compressed .gltf) return false with `error`
// naming the file.
bool read_gltf(const std::filesystem::path& path, GlbModel& out, std::string& error,
              const GltfReadOptions& options = {});

// Loads a glTF 2.0 binary (.glb): every triangle primitive of every mesh,
// through tinygltf, or through libdraco when the file requires
// KHR_draco_mesh_compression; positions, normals (accumulated face normals
// when absent) and UVs (zero when absent), merged into one mesh. Node
// transforms are not applied; scenes read the same file through read_gltf,
// which keeps the primitives and the node hierarchy apart.
bool load_glb(const std::filesystem::path& path, Mesh& out, std::string& error);

}  // namespace glint::vk
