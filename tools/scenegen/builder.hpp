// Geometry for the scene generator: Parts (triangle lists with normals and
// UVs, counter-clockwise front faces) and a Builder that turns named parts
// into glTF nodes, meshes and materials and writes them as a .glb.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace glint::scenegen {

// How a quad gets its UVs: from two world axes (divided by the tile size),
// or the unit square over its corners.
enum class Uv { xy, xz, zy, unit };

struct Part {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<uint32_t> indices;

  // a b c d around the quad; the winding is made to face `n`.
  void quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 n, float tile, Uv uv);
  // Surface of revolution about the y axis of a (radius, height) profile,
  // smooth normals from the profile's tangents.
  void lathe(const std::vector<std::pair<float, float>>& profile, int segments);
  // Capped cylinder from p0 to p1: smooth sides, flat caps.
  void cylinder(glm::vec3 p0, glm::vec3 p1, float radius, int segments);
  void sphere(glm::vec3 center, float radius, int segments, int rings);
  // Flat-faced boxes: all six faces facing out, or the five faces of an
  // open-topped cavity facing in, and the flat rim between an outer
  // rectangle and one inset by `rim` at height max.y.
  void box_outside(glm::vec3 lo, glm::vec3 hi);
  void box_inside(glm::vec3 lo, glm::vec3 hi);
  void frame_top(glm::vec3 lo, glm::vec3 hi, float rim);

 private:
  uint32_t vertex(glm::vec3 p, glm::vec3 n, glm::vec2 uv);
  void triangle(uint32_t a, uint32_t b, uint32_t c);  // flips to agree with the vertex normals
};

class Builder {
 public:
  int material(const std::string& name);
  int group(const std::string& name);  // an empty root node
  // A mesh node under `parent`, with translation and rotation (x y z w).
  int node(int parent, const std::string& name, const Part& part, int material, std::array<double, 3> translation = {},
           std::array<double, 4> rotation = {0, 0, 0, 1});
  void point_light(const std::string& name, std::array<double, 3> color, double intensity,
                   std::array<double, 3> position);
  // The .glb bytes; empty on failure.
  std::string write_glb() const;

 private:
  struct NodeRec {
    std::string name;
    int mesh = -1, light = -1;
    std::vector<int> children;
    std::array<double, 3> translation{};
    std::array<double, 4> rotation{0, 0, 0, 1};
  };
  std::vector<std::string> materials_;
  std::vector<std::pair<Part, int>> meshes_;  // part and material
  std::vector<NodeRec> nodes_;
  std::vector<int> roots_;
  struct LightRec {
    std::string name;
    std::array<double, 3> color;
    double intensity;
  };
  std::vector<LightRec> lights_;
};

}  // namespace glint::scenegen
