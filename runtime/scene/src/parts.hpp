// The pieces load_scene is made of, one file each: geometry (the .glb with
// node transforms and its lights), material bindings (through the compiler
// front end) and textures (through OpenImageIO).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "glint/scene/scene.hpp"
#include "glint/runtime/gltf.hpp"
#include "json_fields.hpp"

namespace glint::scene::detail {

// One glTF file the scene names, read once however often it is placed.
struct GltfFile {
  std::string key;              // its key in "files"; "" in the one-file form
  std::string label;            // its path as the scene file names it
  std::string field;            // where the scene names it ("files.KEY" or "geometry")
  std::filesystem::path path;   // absolute
  double units = 1.0;           // metres per unit, for placements that give none
  const nlohmann::json* bindings = nullptr;  // its "materials" table, if any
  bool ok = false;              // read without error
  vk::GlbModel model;
  std::vector<std::vector<std::shared_ptr<const vk::Mesh>>> meshes;  // per mesh and primitive, shared by instances
  std::vector<std::shared_ptr<GltfSource>> sources;                  // per glTF material
  std::set<std::string> material_names() const;
};

// One placement of a file: its name (the prefix of its instances' names;
// "" in the one-file form), its world transform (translation × rotation ×
// scale × units), its own bindings and probe.
struct Placement {
  std::string name;
  std::string field;            // "placements[i]" (or "geometry")
  size_t file = 0;              // index into the scene's files
  glm::dmat4 world{1.0};
  const nlohmann::json* bindings = nullptr;
  std::string probe;
};

// The glTF files a scene reads and where it places them, with what reading
// them needs.
struct Sources {
  std::string label;                 // the scene file as the caller named it
  std::filesystem::path dir;         // its folder
  std::filesystem::path asset_root;
  Errors errors;
  std::vector<GltfFile> files;
  std::vector<Placement> placements;
  std::map<std::string, double> file_units;  // per key of "files", read or not
};

// "geometry" (the one-file form: one placement, named "") or "files" and
// "placements"; every problem reported at its field.
void read_sources(Object& root, Sources& s);

// Reads `file` (.glb or .gltf) into `out.model` and shares its meshes.
// Errors name `label` (the file as the scene names it). External buffers
// and images must lie under `asset_root`.
bool read_model(const std::filesystem::path& file, const std::string& label, const Errors& errors,
                const std::filesystem::path& asset_root, GltfFile& out);

// Instances of every mesh node of the file's default scene under the
// placement (world = placement × the node's ancestors' transforms × its
// own), named "PLACEMENT/NODE", and the KHR_lights_punctual point lights
// placed by nodes. Errors name the file and the glTF JSON path.
bool walk_nodes(const GltfFile& file, const Errors& errors, const Placement& at, std::vector<Instance>& instances,
                std::vector<Light>& lights);

// The node's local transform (matrix, else T·R·S); false with `problem` and
// the offending property when a value is missing its size or not finite.
bool node_local(const vk::GlbNode& node, glm::dmat4& out, std::string& property, std::string& problem);

// "FILE.glint:NAME" → MaterialRef with FILE resolved against `base`.
bool parse_material_ref(const std::string& text, const std::filesystem::path& base, MaterialRef& out,
                        std::string& problem);

// Checks bound materials against the compiler front end, over every bound
// file loaded and analysed once (load): each file compiles, each name is
// defined in the file or what it imports and is concrete. Collects the
// textures and probes the materials use.
class MaterialChecker {
 public:
  // Loads every file `refs` name (those that exist), with their imports.
  void load(const std::vector<MaterialRef>& refs);
  // Empty result means fine; then `material` is the material (owned by
  // sources()) and `textures` holds the texture names it samples.
  std::string check(const MaterialRef& ref, const Material*& material, std::vector<std::string>& textures) const;
  std::shared_ptr<const AnalyzedSources> sources() const { return sources_; }
  // The front end's errors in the files `ref` reads, formatted with their
  // source lines (at most kMaxDetails), the first time a file is asked for:
  // a file bound many times is explained once.
  std::vector<std::string> details_once(const MaterialRef& ref);
  static constexpr size_t kMaxDetails = 10;

 private:
  // The errors in the files `index` reads.
  std::vector<const Diagnostic*> errors_in(size_t index) const;
  std::shared_ptr<const AnalyzedSources> sources_;
  std::set<std::filesystem::path> explained_;
};

// A parameter a binding sets: a constant (a float's value in .x), or the
// value of the draw's glTF material (a name of glint/base/gltf_values.hpp).
struct ParamSetting {
  glm::dvec3 constant{0.0};
  std::string gltf;
};

// A binding's "params" checked against the material's parameters: each
// names one, with a value of its type inside its range, or {"gltf": NAME}
// of its type. Reports at `field` and returns false on any problem.
bool read_params(const nlohmann::json& params, const std::string& field, const Material& m, const std::string& label,
                 const Errors& errors, std::map<std::string, ParamSetting>& out);

// Every parameter of `m` as a draw uses it: the binding's setting, else the
// material's `from gltf(...)`, else the default; glTF values from `gltf`
// (null: a draw without a glTF material takes the defaults), clamped into
// the parameter's declared range (each clamp noted in `clamped`).
std::map<std::string, glm::dvec3> param_values(const Material& m, const std::map<std::string, ParamSetting>& settings,
                                               const vk::GltfMaterial* gltf, std::vector<std::string>& clamped);

// The glTF data a draw bound to `m` with `settings` leaves unused, each
// named as glTF names it (for the build's one warning per material).
std::vector<std::string> dropped_gltf_data(const vk::GltfMaterial& g, const Material& m,
                                           const std::map<std::string, ParamSetting>& settings);

// Decodes an image file to linear RGBA (sRGB decoded when `srgb`).
bool load_texture(const std::filesystem::path& file, bool srgb, ImageRGBA& out, std::string& problem);
// The same for an image file's bytes already in memory; `name` gives the
// format (by extension) and the messages.
bool decode_texture(const std::filesystem::path& name, std::string bytes, bool srgb, ImageRGBA& out,
                    std::string& problem);

}  // namespace glint::scene::detail
