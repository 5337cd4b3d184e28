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

#include "glint/base/features.hpp"
#include "glint/base/hash.hpp"
#include "glint/base/manifest.hpp"

namespace glint::package {

// The manifest format this library reads (docs/binding-model.md).
inline constexpr int kFormatVersion = manifest::kFormatVersion;

// The manifest's records (glint/base/manifest.hpp), shared with the writer:
// a module or reflection file; a compiled variant (features, modules per
// target and stage, reflection file, resources); a texture a material
// samples; a probe's environment (the cube file, its gloss table, sampler
// and Probe block); a material parameter; a material (uniform record,
// textures, reflection, variant template and keys); one draw of the scene
// the package was built for.
using ModuleFile = manifest::FileRef;
using Variant = manifest::VariantRecord;
using TextureDescriptor = manifest::TextureRecord;
using EnvironmentDescriptor = manifest::ProbeRecord;
using Param = manifest::ParamRecord;
using Material = manifest::MaterialRecord;
using Draw = manifest::DrawRecord;

// What a draw asks for.
struct Query {
  int lights = 0;                   // lights reaching the draw (ignored by unlit materials)
  std::string precision = "full";
  // A reflective draw of a scene package: the probe it samples (its draw
  // record's `probe`); "" for a draw that reflects the scene's environment,
  // which draws uncorrected (correction none). Unset: no probe is looked
  // up (a library package).
  std::optional<std::string> probe;
};

// "59ca511c44e4f04d (lights 2, precision full, correction box)": how every
// error names a variant.
std::string describe_variant(std::string_view key_hex, int lights, std::string_view precision,
                             std::string_view correction);

// The variant key (16 hex digits) of a canonical feature string
// (Features::variant_key).
inline std::string variant_key(std::string_view canonical) { return key_hex(Features::variant_key(canonical)); }

// The variant a query selected, with what it binds.
struct Selection {
  const Material* material = nullptr;
  const Variant* variant = nullptr;
  std::optional<EnvironmentDescriptor> environment;  // reflective draws given a probe (or "") in the query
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
  const Variant* find_variant(uint64_t key) const;
  std::optional<EnvironmentDescriptor> environment(std::string_view probe) const;
  // The scene's environment map ("environment" in the manifest), if it has one.
  std::optional<EnvironmentDescriptor> scene_environment() const;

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
