// The package manifest's records (docs/binding-model.md, "Manifest"): what
// the compiler's package writer writes and the consumer library reads, each
// record with its JSON form written once here, field names included. A
// writer fills records and calls to_json; a reader calls the *_from_json
// functions, which are lenient (a missing field keeps its default) and never
// throw on a malformed record.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/base/block_members.hpp"
#include "glint/base/features.hpp"
#include "glint/base/gloss.hpp"

namespace glint::manifest {

inline constexpr const char* kFile = "manifest.json";
inline constexpr const char* kFormat = "glint-package";
// The manifest format this code writes and reads (3: every file lies inside
// the package, a reflection names its variant and its modules' hashes, and
// the manifest records its own hash; 4: a material names no probe, a draw
// names the probe it samples or the scene's environment, its parameter
// values and its glTF textures; the scene's environment map).
inline constexpr int kFormatVersion = 4;


using ordered_json = nlohmann::ordered_json;
using json = nlohmann::json;

// The manifest's own hash: XXH3-128 of the manifest written (dump(2))
// without its "manifest_hash" field, which is the last. A reader that finds
// another hash has a manifest that changed after it was written (an edit, a
// bad copy), not the package glint wrote.
inline constexpr const char* kManifestHashField = "manifest_hash";
void seal(ordered_json& manifest);
// True when `text` (a manifest file's bytes) holds its own hash.
bool sealed(const std::string& text, std::string& problem);

// A file of the package: path relative to the package directory, content
// hash (XXH3-128), and its size where the manifest records it (modules).
struct FileRef {
  std::string file;
  std::string hash;
  std::optional<size_t> size;
};
ordered_json to_json(const FileRef& f);
FileRef file_ref_from_json(const json& j);

// The feature record of a variant ("features"): every axis by name.
ordered_json to_json(const Features& f);
// Back from the record; false for a record naming an axis value glint does
// not know.
bool features_from_json(const json& j, Features& out);

// A run-time parameter of a material.
struct ParamRecord {
  std::string name;
  std::string type = "float";  // "float" or "color"
  std::vector<double> default_value;
  double min = 0.0, max = 0.0;
};
ordered_json to_json(const ParamRecord& p);
ParamRecord param_from_json(const json& j);

// A texture a material samples: the shipped file (empty when the package was
// built without a scene, which binds textures), its colour space and sampler.
struct TextureRecord {
  std::string term;         // "ambient", "diffuse", "specular" or "emissive"
  std::string name;         // texture("NAME") in the material
  std::string sampler;      // the shader's sampler name, e.g. "diffuse_texture"
  std::string file;         // relative to the package directory; "" if not shipped
  std::string hash;         // content hash of the shipped file
  std::string color_space;  // "srgb" or "linear" ("" if not shipped: the scene binding it says)
  std::string wrap = "repeat";
  std::string filter = "linear";
  bool mipmaps = false;
  int width = 0, height = 0;  // 0 when not shipped
};
ordered_json to_json(const TextureRecord& t);
TextureRecord texture_from_json(const json& j);

// How a reflective material uses its probe.
struct ReflectionRecord {
  CorrectionKind correction = CorrectionKind::none;
  int depth_steps = 0;
  std::string blur = "gloss";  // "gloss" or "distance"
};

struct MaterialRecord {
  std::string name;
  std::string source;  // relative to the source root; "" when unknown
  std::string base;    // "" without one
  std::vector<ParamRecord> params;
  ordered_json uniforms = ordered_json::object();  // member → {"type", "value" | "param"+"default", ["texture"]}
  std::vector<TextureRecord> textures;
  std::optional<ReflectionRecord> reflection;
  // The variants' template: Features::canonical() of the folded material
  // (l=0, p=full); a variant's key is that of canonical_for_draw with the
  // draw's light count (0 when unlit) and precision.
  std::string canonical;
  bool lit = false;
  uint64_t space = 0, valid = 0;  // the planner's funnel
  std::vector<uint64_t> variants;
  bool resolved = true;  // false: only name, params, funnel and variants are known (written without the rest)
};
ordered_json to_json(const MaterialRecord& m);
MaterialRecord material_from_json(const json& j);

struct VariantRecord {
  uint64_t key = 0;
  std::string name;
  std::string canonical;
  Features features;
  std::optional<FileRef> reflection;
  ordered_json resources;  // {"blocks": [...], "samplers": [...]}
  std::map<std::string, std::map<std::string, FileRef>> targets;  // target id → stage → module
  std::vector<std::string> target_order;                          // the ids in the manifest's order
};
ordered_json to_json(const VariantRecord& v);
VariantRecord variant_from_json(const json& j);

// One draw of the scene the package was built for.
struct DrawRecord {
  std::string name, material;
  uint64_t key = 0;  // the variant it draws with
  int lights = 0;
  Precision precision = Precision::full;
  std::string probe;          // the probe it samples; "" for none
  bool environment = false;   // reflective without a probe: the scene's environment, uncorrected
  // Every parameter of its material as this draw uses it (binding, glTF
  // value or default): the Material block differs per draw, the variant not.
  std::map<std::string, std::vector<double>> params;
  // The glTF textures it samples (texture(gltf("SLOT"))), shipped per draw.
  std::vector<TextureRecord> textures;
};
ordered_json to_json(const DrawRecord& d);
DrawRecord draw_from_json(const json& j);

// A probe's environment: the cube file, how its levels map to gloss, how to
// sample it, and its Probe block.
struct ProbeRecord {
  std::string name;
  std::string environment;    // the content hash of the environment map it saw outside the room; "" for none
  std::string file;           // relative to the package directory
  std::string file_hash;
  std::string distance_file;  // inverse-distance cube for depth corrections, or ""
  std::string distance_hash;
  std::string format;         // "rgba16f" or "rgba32f"
  int face_size = 0;
  int levels = 0;             // levels in the file
  std::vector<int> levels_baked;  // filtered for the gloss the scene uses; the others are placeholders
  GlossMapping gloss;
  std::vector<double> exponents;  // per level ([0] = inf); empty: the linear layout
  GlossLod lod;                   // the shader's environment_lod; written as the linear layout's when exponents is empty
  std::string wrap = "clamp_to_edge", filter = "linear", mipmap = "linear";
  bool seamless = true;
  ProbeBlock block;
};
ordered_json to_json(const ProbeRecord& p);
ProbeRecord probe_from_json(const json& j);

// A variant's reflection file records which variant it describes and the
// content hash of each of its modules ("variant", "modules": target →
// stage → hash), so a consumer can tell a module from another variant's
// even where a manifest points at it with a consistent hash (the modules
// themselves stay shared between variants). `blobs` holds the modules by
// "<target>.<stage>".
void record_modules(ordered_json& reflection, uint64_t key, const std::map<std::string, std::string>& blobs);
// Empty when `reflection` says it is variant `key`'s and records `bytes` as
// its `target` `stage` module; otherwise what does not match.
std::string module_mismatch(const json& reflection, uint64_t key, const std::string& target, const std::string& stage,
                            std::string_view bytes);

// A lenient reader's helpers, shared by the records above and the consumer
// library: a field of the wanted type, else the fallback.
std::string string_field(const json& j, const char* key, const std::string& fallback = {});
int int_field(const json& j, const char* key, int fallback = 0);
double number_field(const json& j, const char* key, double fallback = 0.0);
std::vector<double> numbers(const json& j);  // a number or an array of numbers (non-numbers as 0)

}  // namespace glint::manifest
