// A glint scene (docs/scene.md): a room and products composed from glTF 2.0
// files (each loaded once, placed any number of times, in its own units),
// with node transforms applied; glTF materials bound to glint materials,
// with parameters set or taken from the glTF material; point lights;
// reflection probes (capture point C, proxy and influence volume) assigned
// to draws; an environment map outside the room; named camera views and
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
#include "glint/runtime/gltf.hpp"
#include "glint/runtime/mesh.hpp"

namespace glint::scene {

// A glint material by file and name: "FILE.glint:NAME" in the scene file,
// FILE relative to the scene file.
struct MaterialRef {
  std::filesystem::path file;  // absolute
  std::string name;
  std::string text() const { return file.string() + ":" + name; }
};

// A glTF image a draw samples: decoded (linear RGBA), and as the file
// holds it (what a package ships).
struct GltfTexture {
  ImageRGBA image;
  std::string bytes;      // PNG or JPEG
  std::string extension;  // ".png" or ".jpg"
};

// The glTF material a draw comes from, with its textures (null where the
// material has none or no bound material samples it).
struct GltfSource {
  std::string file;             // the file's key in "files" (its path in the one-file form)
  int index = -1;               // materials[index] in that file
  vk::GltfMaterial data;
  std::shared_ptr<const GltfTexture> base_color_texture, emissive_texture;
};

// One draw: a glTF primitive (or a view's extra object) with its world
// transform and its bound glint material.
struct Instance {
  // "PLACEMENT/NODE" in a composed scene, NODE in the one-file form, the
  // object's name for a view object; "#k" appended for the k-th primitive of
  // a multi-primitive mesh.
  std::string name;
  std::string placement;        // the placement it belongs to ("" in the one-file form and for objects)
  std::shared_ptr<const vk::Mesh> mesh;  // object space, as stored; shared by every placement of its file
  glm::dmat4 world{1.0};        // placement × units × the node's ancestors' transforms and its own
  std::string gltf_material;    // the glTF material's name ("" for none)
  std::shared_ptr<const GltfSource> gltf;  // null for view objects
  MaterialRef material;         // the binding that won (placement, file, then top level)
  // Every parameter of the bound material as this draw uses it (binding,
  // glTF value, default: docs/scene.md, "Parameters"); a float's in .x.
  std::map<std::string, glm::dvec3> params;
  std::string probe;            // assigned explicitly ("" : by the influence rule)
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
  std::string name;
  glm::dvec3 center{0.0};       // C; must lie inside (or on) its own proxy
  ProxyShape shape = ProxyShape::box;
  glm::dvec3 box_min{0.0}, box_max{0.0};
  double radius = 0.0;          // sphere proxy
  double offset_distance = 0.0; // d for offset(d); default documented in docs/scene.md
  int face_size = 128;          // level 0 of the captured cube
  // Influence volume: the draws whose bounds centre it holds take this
  // probe (docs/scene.md, "Probe assignment"); the proxy's box unless given.
  glm::dvec3 influence_min{0.0}, influence_max{0.0};
  bool influences(const glm::dvec3& p) const;
  // An object probe (docs/scene.md, "Object probes"): the placement or
  // instance it belongs to ("" for a room probe). Its C is the centre of
  // that object's world bounds, the object is left out of its own capture
  // and its draws take this probe; without a proxy of its own it takes the
  // box of the room probe holding C (else the scene's bounds).
  std::string at;
  bool proxy_given = true;  // false: the resolver sets the proxy (object probes only)
  bool leaves_out(const Instance& in) const { return !at.empty() && (in.placement == at || in.name == at); }
};

// offset(d)'s default distance for a box proxy: the mean of its half-sizes.
double default_offset_distance(const glm::dvec3& box_min, const glm::dvec3& box_max);

// The map outside the room: where a capture's or the truth's ray escapes,
// what a reflective draw without a probe reflects, a view's background.
struct Environment {
  // What glint bake reads: an absolute file, an absolute "{face}" pattern
  // of six files, or "synthetic:NAME".
  std::filesystem::path file;
  std::vector<std::filesystem::path> files;  // the files that reads (none for a synthetic map)
  std::string label;            // as the scene file names it
  int face_size = 128;          // the baked cube's level 0
};

struct View {
  std::string name;
  glm::dvec3 eye{0.0, 1.6, 3.0}, target{0.0, 1.2, 0.0}, up{0.0, 1.0, 0.0};
  double fov_degrees = 50.0;
  int width = 160, height = 120;
  // Clip planes in metres; 0: from the scene's bounds (docs/scene.md, "Views").
  double near = 0.0, far = 0.0;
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
  std::vector<std::filesystem::path> geometry;  // the glTF files, absolute, each once
  // The files their buffers and images name, read under `asset_root` (the
  // scene file's folder unless the scene says "asset_root").
  std::vector<std::filesystem::path> geometry_files;
  std::filesystem::path asset_root;
  std::vector<Instance> instances;
  std::vector<Light> lights;
  std::vector<Probe> probes;
  std::vector<View> views;
  std::map<std::string, Texture> textures;
  std::optional<Environment> environment;
  // "object_probes": "auto": every product with a reflective draw gets an
  // object probe of its own (docs/scene.md, "Object probes").
  bool auto_object_probes = false;
  Policy policy;
  // What loading noticed but did not refuse: glTF data no bound material
  // takes, one line per glTF material ("FILE: FIELD: warning: ...").
  std::vector<std::string> warnings;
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
