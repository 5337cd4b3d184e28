// The package consumer library (glint::package): what an engine links to use
// a glint package without the compiler, Vulkan or glint's source. It opens a
// package directory, checks its format version, selects the variant a draw
// needs, loads its modules per target, and packs a material's uniform block
// exactly as the variant's reflection lays it out. Every failure is returned
// as a message; nothing here prints or throws. docs/binding-model.md.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace glint::package {

// The manifest format this library reads (docs/binding-model.md).
inline constexpr int kFormatVersion = 2;

struct ModuleFile {
  std::string file;  // relative to the package directory
  std::string hash;  // content hash the bytes must match
  size_t size = 0;
};

// One compiled variant: its feature values, its modules per target and stage,
// its reflection file, and the resources it binds.
struct Variant {
  uint64_t key = 0;
  std::string key_hex;  // as the manifest spells it
  std::string name;
  int lights = 0;
  std::string precision;   // "full" or "relaxed"
  std::string reflection;  // "off", "mirror" or "blurred"
  std::string correction;  // "none", "offset", "sphere", "box", "depth"
  std::string canonical;   // Features::canonical(); the key is XXH3-64 of "glint.variant.v1|" + canonical
  nlohmann::json features;                                   // the manifest's whole feature record
  nlohmann::json resources;                                  // {"blocks": [...], "samplers": [...]}
  std::map<std::string, std::map<std::string, ModuleFile>> targets;  // target id → stage → file
  ModuleFile reflection_file;
};

// A texture a material samples: the shipped file (empty when the package was
// built without a scene, which binds textures), its colour space and sampler.
struct TextureDescriptor {
  std::string term;         // "ambient", "diffuse", "specular" or "emissive"
  std::string name;         // texture("NAME") in the material
  std::string sampler;      // the shader's sampler name, e.g. "diffuse_texture"
  std::string file;         // relative to the package directory; "" if not shipped
  std::string hash;         // content hash of the shipped file
  std::string color_space;  // "srgb" or "linear" ("" if not shipped: the scene binding it says)
  std::string wrap;         // "repeat"
  std::string filter;       // "linear"
  bool mipmaps = false;
  int width = 0, height = 0;  // 0 when not shipped
};

// The reflection environment of a probe: the cube file and how to sample it.
struct EnvironmentDescriptor {
  std::string probe;
  std::string file;           // relative to the package directory; "" if not shipped
  std::string file_hash;      // content hash (XXH3-128) of the file
  std::string distance_file;  // inverse-distance cube for depth corrections, or ""
  std::string distance_hash;
  std::string format;         // "rgba16f" or "rgba32f"
  int face_size = 0;
  int levels = 0;
  std::vector<int> levels_baked;
  double gloss_scale = 10.0, gloss_bias = 1.0;
  // The shader's environment_lod (mirror slope, g1, slope, last level): the
  // probe's gloss.lod, or the linear layout of `levels` when absent.
  std::array<double, 4> lod = {0, 1, 0, 0};
  std::string wrap = "clamp_to_edge", filter = "linear", mipmap = "linear";
  bool seamless = true;
  // The Probe block's values: C, the proxy and offset(d)'s distance.
  double center[3] = {0, 0, 0}, box_min[3] = {0, 0, 0}, box_max[3] = {0, 0, 0};
  double radius = 0.0, offset_distance = 0.0;
};

struct Param {
  std::string name;
  std::string type;  // "float" or "color"
  std::vector<double> default_value;
  double min = 0.0, max = 0.0;
};

struct Material {
  std::string name;
  std::string probe;       // "" when it does not reflect
  std::string correction;  // the reflection's correction kind, "none" without one
  // The variants' template: Features::canonical() of the folded material
  // (l=0, p=full); a variant's key is variant_key() of it with the draw's
  // light count (0 when unlit) and precision substituted.
  std::string canonical;
  bool lit = false;
  std::vector<Param> params;
  nlohmann::json uniforms;  // the manifest's uniform record (values padded to their type)
  std::vector<TextureDescriptor> textures;
  std::vector<std::string> variant_keys;  // hex keys
};

// One draw of the scene the package was built for.
struct Draw {
  std::string name, material, key_hex, precision, probe;
  int lights = 0;
};

// What a draw asks for.
struct Query {
  int lights = 0;                   // lights reaching the draw (ignored by unlit materials)
  std::string precision = "full";
};

// "59ca511c44e4f04d (lights 2, precision full, correction box)": how every
// error names a variant.
std::string describe_variant(std::string_view key_hex, int lights, std::string_view precision,
                             std::string_view correction);

// The variant key (16 hex digits) of a canonical feature string.
std::string variant_key(std::string_view canonical);

// A file's content hash as the manifest spells it (XXH3-128, 32 hex digits).
std::string content_hash(std::string_view bytes);

// The variant a query selected, with what it binds.
struct Selection {
  const Material* material = nullptr;
  const Variant* variant = nullptr;
  std::optional<EnvironmentDescriptor> environment;  // reflective materials in a scene package
};

// Values a uniform writer packs: parameters by name and member overrides by
// member name, each 1, 3 or 4 components.
struct Values {
  std::map<std::string, std::vector<double>> params;
  std::map<std::string, std::vector<double>> members;
};

class Package {
 public:
  // Reads DIR/manifest.json; fails on a missing or malformed manifest or an
  // unsupported format_version, naming the file.
  static std::optional<Package> open(const std::filesystem::path& dir, std::string& error);

  const std::filesystem::path& directory() const { return dir_; }
  const nlohmann::json& manifest() const { return manifest_; }
  const std::vector<Material>& materials() const { return materials_; }
  const std::vector<Variant>& variants() const { return variants_; }
  const std::vector<Draw>& draws() const { return draws_; }  // empty unless built from a scene
  const std::vector<std::string>& targets() const { return targets_; }
  const Material* find_material(std::string_view name) const;
  const Variant* find_variant(std::string_view key_hex) const;
  std::optional<EnvironmentDescriptor> environment(std::string_view probe) const;

  // The variant of `material` for `query`, or nothing with an error naming
  // the material, the variant key that was looked for and what is missing.
  std::optional<Selection> select(std::string_view material, const Query& query, std::string& error) const;

  // A module's bytes, checked against the manifest's size and hash.
  std::optional<std::string> read_module(const Variant& v, std::string_view target, std::string_view stage,
                                         std::string& error) const;
  // The variant's reflection JSON.
  std::optional<nlohmann::json> read_reflection(const Variant& v, std::string& error) const;
  // A file the manifest names (a texture, a probe), checked against `hash`
  // when it is not empty.
  std::optional<std::string> read_file(std::string_view relative, std::string_view hash, std::string& error) const;

 private:
  std::filesystem::path dir_;
  nlohmann::json manifest_;
  std::vector<Material> materials_;
  std::vector<Variant> variants_;
  std::vector<Draw> draws_;
  std::vector<std::string> targets_;
};

// Packs a std140 uniform block from its reflection entry (an element of the
// reflection's "uniform_blocks"): every member set by name, the rest zero.
class BlockWriter {
 public:
  explicit BlockWriter(const nlohmann::json& block);
  size_t size() const { return bytes_.size(); }
  bool has(std::string_view member) const;
  // Writes `values` (as floats, or ints for int members) at the member's
  // offset; fails for an unknown member or a component count the type lacks
  // (a vec4 also takes 3 values, w left 0; a matN takes N*N, column-major).
  // `member` is a top-level name ("diffuse_color"; HLSL's flattened
  // "material_diffuse_color" also matches) or an element of an array of
  // structs ("lights[1].position").
  bool set(std::string_view member, const std::vector<double>& values, std::string& error);
  const std::vector<unsigned char>& bytes() const { return bytes_; }

 private:
  nlohmann::json block_;
  std::vector<unsigned char> bytes_;
};

// The Material block of a selection: the material's constants, its
// parameters (defaults, then `values.params`), member overrides, and
// environment_lod from the selection's environment. Fails when the
// reflection declares a member the manifest gives no value for.
std::optional<std::vector<unsigned char>> pack_material_block(const Package& package, const Selection& s,
                                                              const nlohmann::json& reflection, const Values& values,
                                                              std::string& error);

}  // namespace glint::package
