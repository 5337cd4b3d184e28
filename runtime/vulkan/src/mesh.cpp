#include "glint/runtime/mesh.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace glint::vk {
namespace {

// (rows+1) x (cols+1) grid of vertices → two triangles per cell.
void grid_indices(Mesh& m, uint32_t base, int rows, int cols) {
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      uint32_t a = base + uint32_t(r * (cols + 1) + c), b = a + 1, d = a + uint32_t(cols + 1), e = d + 1;
      m.indices.insert(m.indices.end(), {a, d, b, b, d, e});
    }
}

}  // namespace

Mesh make_sphere(float radius, int segments, int rings) {
  Mesh m;
  for (int r = 0; r <= rings; ++r) {
    float v = float(r) / float(rings), theta = v * float(M_PI);
    for (int s = 0; s <= segments; ++s) {
      float u = float(s) / float(segments), phi = u * 2.0f * float(M_PI);
      glm::vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
      m.positions.push_back(radius * n);
      m.normals.push_back(n);
      m.uvs.push_back({u, v});
    }
  }
  grid_indices(m, 0, rings, segments);
  return m;
}

Mesh make_plane(float h) {
  Mesh m;
  for (int r = 0; r <= 1; ++r)
    for (int c = 0; c <= 1; ++c) {
      m.positions.push_back({-h + 2 * h * float(c), 0.0f, -h + 2 * h * float(r)});
      m.normals.push_back({0, 1, 0});
      m.uvs.push_back({float(c), float(r)});
    }
  grid_indices(m, 0, 1, 1);
  return m;
}

Mesh make_box(float h) {
  Mesh m;
  const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& n : normals) {
    // Two axes spanning the face, chosen so (a x b) = n keeps CCW winding.
    glm::vec3 a = std::abs(n.y) > 0.5f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    glm::vec3 b = glm::cross(n, a);
    a = glm::cross(b, n);
    uint32_t base = uint32_t(m.positions.size());
    for (int r = 0; r <= 1; ++r)
      for (int c = 0; c <= 1; ++c) {
        float x = -1.0f + 2.0f * float(c), y = -1.0f + 2.0f * float(r);
        m.positions.push_back(h * (n + x * b + y * a));
        m.normals.push_back(n);
        m.uvs.push_back({float(c), float(r)});
      }
    grid_indices(m, base, 1, 1);
  }
  return m;
}

Mesh make_torus(float major, float minor, int segments, int sides) {
  Mesh m;
  for (int i = 0; i <= segments; ++i) {
    float u = float(i) / float(segments), phi = u * 2.0f * float(M_PI);
    glm::vec3 centre(major * std::sin(phi), 0.0f, major * std::cos(phi));
    for (int j = 0; j <= sides; ++j) {
      float v = float(j) / float(sides), theta = v * 2.0f * float(M_PI);
      glm::vec3 n(std::cos(theta) * std::sin(phi), std::sin(theta), std::cos(theta) * std::cos(phi));
      m.positions.push_back(centre + minor * n);
      m.normals.push_back(n);
      m.uvs.push_back({u, v});
    }
  }
  grid_indices(m, 0, segments, sides);
  return m;
}

bool make_named_mesh(const std::string& name, Mesh& out) {
  if (name == "sphere") out = make_sphere();
  else if (name == "plane") out = make_plane();
  else if (name == "box") out = make_box();
  else if (name == "torus") out = make_torus();
  else return false;
  return true;
}

}  // namespace glint::vk
