// A glint scene (docs/scene.md): glTF 2.0 geometry with node transforms
// applied, glTF material names bound to glint materials, point lights,
// reflection probes (capture point C and proxy), named camera views and
// texture files. Loading validates everything and reports each problem as
// "FILE: FIELD: message"; a scene with errors is never partially used.
#pragma once

#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "glint/base/image.hpp"
#include "glint/compiler/sema.hpp"
#include "glint/runtime/mesh.hpp"

namespace glint::scene {

// A glint material by file and name: "FILE.glint:NAME" in the scene file,
// FILE relative to the scene file.
struct MaterialRef {
  std::filesystem::path file;  // absolute
  std::string name;
  std::string text() const { return file.string() + ":" + name; }
};

// One draw: a glTF primitive (or a view's extra object) with its world
// transform and its bound glint material.
struct Instance {
  std::string name;             // node name, "#k" appended for the k-th primitive of a multi-primitive mesh
  vk::Mesh mesh;                // object space, as stored
  glm::dmat4 world{1.0};        // product of the node's ancestors' transforms and its own
  std::string gltf_material;    // the glTF material's name ("" for none)
  MaterialRef material;         // bound through the scene's "materials" table
};

struct Light {
  std::string name;
  glm::dvec3 position{0.0};
  glm::dvec3 diffuse{1.0};      // I_d
  glm::dvec3 specular{1.0};     // I_s
  // Reach in metres: the light reaches a draw when its distance to the
  // draw's world bounding box is at most this (docs/scene.md, Lights).
  double range = std::numeric_limits<double>::infinity();
};

enum class ProxyShape { box, sphere };

struct Probe {
  std::string name;             // matched against a material's `probe` property
  glm::dvec3 center{0.0};       // C; must lie inside (or on) its own proxy
  ProxyShape shape = ProxyShape::box;
  glm::dvec3 box_min{0.0}, box_max{0.0};
  double radius = 0.0;          // sphere proxy
  double offset_distance = 0.0; // d for offset(d); default documented in docs/scene.md
  int face_size = 128;          // level 0 of the captured cube
};

struct View {
  std::string name;
  glm::dvec3 eye{0.0, 1.6, 3.0}, target{0.0, 1.2, 0.0}, up{0.0, 1.0, 0.0};
  double fov_degrees = 50.0;
  int width = 160, height = 120;
  // Draws whose pixels a report measures (instance names); empty: all.
  std::vector<std::string> subjects;
  // Objects present in this view only (never captured into a probe), e.g.
  // a test sphere; they count as subjects.
  std::vector<Instance> objects;
};

struct Texture {
  std::string name;             // as materials name it: texture("NAME")
  std::filesystem::path file;   // absolute
  bool srgb = true;             // colour space of the file; decoded to linear on load
  ImageRGBA image;              // linear RGBA
};

struct Policy {
  int max_lights = 4;           // lights per draw (nearest first)
  std::string precision = "full";
};

struct Scene {
  std::filesystem::path file;   // the scene file, absolute
  std::filesystem::path geometry;  // the .glb, absolute
  // The files its buffers and images name, read under `asset_root` (the
  // scene file's folder unless the scene says "asset_root").
  std::vector<std::filesystem::path> geometry_files;
  std::filesystem::path asset_root;
  std::vector<Instance> instances;
  std::vector<Light> lights;
  std::vector<Probe> probes;
  std::vector<View> views;
  std::map<std::string, Texture> textures;
  Policy policy;
  // Every material file the scene binds, with its imports, loaded and
  // analysed once: the resolver, the build's input key and its depfile read
  // this instead of parsing the files again.
  std::shared_ptr<const AnalyzedSources> materials;

  const Probe* find_probe(const std::string& name) const;
  const View* find_view(const std::string& name) const;
};

// sRGB transfer function decoded (IEC 61966-2-1): how textures whose
// "color_space" is "srgb" become linear.
double srgb_to_linear(double v);

// Decodes an image file's bytes to linear RGBA as the scene loader does
// (sRGB decoded when `srgb`; grey and grey+alpha widened): how a package's
// shipped texture, read once and hash-checked, becomes what the shaders
// sample. `name` gives the format (by extension) and the messages.
bool decode_texture(const std::filesystem::path& name, std::string bytes, bool srgb, ImageRGBA& out,
                    std::string& problem);

// Loads and validates a scene file. On failure returns nothing and fills
// `errors` with every problem found ("FILE: FIELD: message").
std::optional<Scene> load_scene(const std::filesystem::path& file, std::vector<std::string>& errors);

}  // namespace glint::scene
