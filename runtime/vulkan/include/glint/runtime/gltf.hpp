// glTF 2.0 binaries (.glb) as glint reads them: every mesh's triangle
// primitives (through tinygltf, or libdraco for KHR_draco_mesh_compression),
// the material names, the node hierarchy with its raw transforms, and
// KHR_lights_punctual lights. One reader serves both `load_glb` (one merged
// mesh for `glint render`) and the scene loader (instances with transforms).
#pragma once

#include <filesystem>
#include <string>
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

struct GlbModel {
  std::vector<std::vector<GlbPrimitive>> meshes;  // per glTF mesh, its triangle primitives
  std::vector<std::vector<int>> primitive_index;  // per mesh: the glTF primitive index of each entry
  std::vector<std::string> materials;             // names, per glTF material
  std::vector<GlbNode> nodes;
  std::vector<int> roots;                         // the default scene's root nodes
  std::vector<GlbLight> lights;
};

// Reads a .glb. Non-triangle primitives and primitives without POSITION are
// skipped. Errors (unreadable file, malformed accessor, index out of range)
// return false with `error` naming the file.
bool read_glb(const std::filesystem::path& path, GlbModel& out, std::string& error);

// Loads a glTF 2.0 binary (.glb): every triangle primitive of every mesh,
// through tinygltf, or through libdraco when the file requires
// KHR_draco_mesh_compression; positions, normals (accumulated face normals
// when absent) and UVs (zero when absent), merged into one mesh. Node
// transforms are not applied; scenes read the same file through read_glb,
// which keeps the primitives and the node hierarchy apart.
bool load_glb(const std::filesystem::path& path, Mesh& out, std::string& error);

}  // namespace glint::vk
