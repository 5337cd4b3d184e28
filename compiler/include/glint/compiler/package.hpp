// Package writer: OUT/manifest.json plus content-addressed module files
// (modules/<hash>.<vert|frag>.<spv|glsl|essl|hlsl|metal>) and reflection
// JSON. Identical files are stored once. The package is assembled in a
// temporary directory and swapped into place, so OUT is either the old
// package or the complete new one, never a mixture.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/base/manifest.hpp"
#include "glint/compiler/sema.hpp"
#include "glint/compiler/variant_compiler.hpp"

namespace glint {

// What a scene build (`glint build`) adds to a package: the textures it
// ships, the probes its reflective draws sample (their records, as the
// manifest holds them), and every draw with the variant it needs, so a
// consumer (and `glint check`) can tell whether the package is complete for
// the scene. docs/binding-model.md, "Scene section".
struct PackageTexture {
  std::string name;              // as materials name it: texture("NAME")
  std::filesystem::path source;  // the file shipped, copied as textures/<hash>.<ext>
  std::string color_space;       // "srgb" or "linear": how the file's values decode
  int width = 0, height = 0;
};

struct PackageScene {
  std::string scene;             // the scene file's name
  std::vector<PackageTexture> textures;
  std::vector<manifest::ProbeRecord> probes;
  std::optional<manifest::ProbeRecord> environment;  // the scene's environment map, baked
  std::vector<manifest::DrawRecord> draws;
  // Files the package ships besides modules, reflection and textures, by
  // their path in the package ("probes/NAME.ktx2"): a package is
  // self-contained, so every file its manifest names lies inside it.
  std::map<std::string, std::string> files;
};

struct PackageInput {
  const Library* library = nullptr;
  const Plan* plan = nullptr;
  const std::vector<VariantArtifacts>* artifacts = nullptr;  // per plan.variants
  CompileOptions options;
  int max_lights = kDefaultMaxLights;
  const PackageScene* scene = nullptr;  // set by a scene build; nullptr for `glint compile`
};

// Builds the manifest document (pure; used by the writer and by tests).
nlohmann::ordered_json build_manifest(const PackageInput& in);

// Writes the package. Refuses to replace a directory that is neither empty
// nor an earlier glint package, so a wrong -o never destroys user data.
bool write_package(const std::filesystem::path& out_dir, const PackageInput& in, DiagnosticSink& sink);

// The uniform values a material feeds into its Material block, by member
// name: {"value": [...]} for constants, {"param": name, "default": [...]}.
nlohmann::ordered_json material_uniforms(const Material& m);

}  // namespace glint
