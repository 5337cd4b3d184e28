// Triangle meshes with normals and UVs: the procedural test shapes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace glint::vk {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<uint32_t> indices;  // counter-clockwise front faces
};

Mesh make_sphere(float radius = 1.0f, int segments = 48, int rings = 24);
Mesh make_plane(float half_size = 1.0f);  // in y = 0, facing +Y
Mesh make_box(float half_size = 1.0f);    // flat-shaded faces
Mesh make_torus(float major = 0.7f, float minor = 0.3f, int segments = 48, int sides = 24);

// "sphere", "plane", "box" or "torus"; false for anything else.
bool make_named_mesh(const std::string& name, Mesh& out);

}  // namespace glint::vk
