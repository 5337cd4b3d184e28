// Geometry for the scene generator: Parts (triangle lists with normals and
// UVs, counter-clockwise front faces) and a Builder that turns named parts
// into glTF nodes, meshes and materials and writes them as a .glb, or as a
// text .gltf with its buffer in a separate .bin.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace tinygltf {
class Model;
}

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
  // A box_outside whose every face carries the unit square of UVs (a door
  // or a board: its texture once on each face).
  void panel(glm::vec3 lo, glm::vec3 hi);

 private:
  uint32_t vertex(glm::vec3 p, glm::vec3 n, glm::vec2 uv);
  void triangle(uint32_t a, uint32_t b, uint32_t c);  // flips to agree with the vertex normals
  void six_faces(glm::vec3 lo, glm::vec3 hi, bool unit_uvs);
};

// A material's glTF PBR data (pbrMetallicRoughness and emissiveFactor); what
// is left unset is not written, so the glTF defaults apply. The writer also
// leaves out values equal to the defaults (tinygltf's serializer does).
struct Pbr {
  std::optional<std::array<double, 4>> base_color;
  std::optional<double> metallic, roughness;
  std::optional<std::array<double, 3>> emissive;
  int base_color_texture = -1;  // from Builder::png_texture
};

class Builder {
 public:
  // `scene`: the glTF scene's name. `unit_scale`: file units per model unit,
  // applied to positions and translations as they are written (1000: a
  // part modelled in metres is written in millimetres).
  explicit Builder(std::string scene = "bathroom", float unit_scale = 1.0f);

  int material(const std::string& name, const Pbr& pbr = {});
  // One PNG embedded in the binary buffer (a bufferView, mimeType
  // image/png), sampled REPEAT, LINEAR, LINEAR_MIPMAP_LINEAR; returns the
  // texture's index for Pbr::base_color_texture.
  int png_texture(const std::string& name, std::string png);
  int group(const std::string& name);  // an empty root node
  // A mesh node under `parent` (-1: a root), with translation and rotation (x y z w).
  int node(int parent, const std::string& name, const Part& part, int material, std::array<double, 3> translation = {},
           std::array<double, 4> rotation = {0, 0, 0, 1});
  void point_light(const std::string& name, std::array<double, 3> color, double intensity,
                   std::array<double, 3> position);
  // The .glb bytes; empty on failure.
  std::string write_glb() const;
  // A text .gltf (pretty-printed) whose one buffer is the external file
  // `bin_uri`, and that file's bytes; json empty on failure.
  struct Gltf {
    std::string json, bin;
  };
  Gltf write_gltf(const std::string& bin_uri) const;

 private:
  struct NodeRec {
    std::string name;
    int mesh = -1, light = -1;
    std::vector<int> children;
    std::array<double, 3> translation{};
    std::array<double, 4> rotation{0, 0, 0, 1};
  };
  struct MaterialRec {
    std::string name;
    Pbr pbr;
  };
  struct TextureRec {
    std::string name, png;
  };
  struct LightRec {
    std::string name;
    std::array<double, 3> color;
    double intensity;
  };
  void fill(tinygltf::Model& m) const;
  void fill_textures(tinygltf::Model& m) const;
  void fill_nodes(tinygltf::Model& m) const;

  std::string scene_;
  float unit_scale_;
  std::vector<MaterialRec> materials_;
  std::vector<TextureRec> textures_;
  std::vector<std::pair<Part, int>> meshes_;  // part and material
  std::vector<NodeRec> nodes_;
  std::vector<int> roots_;
  std::vector<LightRec> lights_;
};

}  // namespace glint::scenegen
