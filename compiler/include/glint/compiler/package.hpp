// Package writer: OUT/manifest.json plus content-addressed module files
// (modules/<hash>.<vert|frag>.<spv|glsl|essl|hlsl|metal>) and reflection
// JSON. Identical files are stored once. The package is assembled in a
// temporary directory and swapped into place, so OUT is either the old
// package or the complete new one, never a mixture.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "glint/compiler/sema.hpp"
#include "glint/compiler/variant_compiler.hpp"

namespace glint {

// What a scene build (`glint build`) adds to a package: the textures it
// ships, the probes its reflective draws sample, and every draw with the
// variant it needs, so a consumer (and `glint check`) can tell whether the
// package is complete for the scene. docs/binding-model.md, "Scene section".
struct PackageTexture {
  std::string name;              // as materials name it: texture("NAME")
  std::filesystem::path source;  // the file shipped, copied as textures/<hash>.<ext>
  std::string color_space;       // "srgb" or "linear": how the file's values decode
  int width = 0, height = 0;
};

struct PackageProbe {
  std::string name;
  std::string file;              // relative to the package directory ("../probes/NAME.ktx2")
  std::string file_hash;         // content_hash of the file's bytes
  std::string distance_file;     // the inverse-distance cube; empty when no depth draw uses it
  std::string distance_hash;
  std::string format;            // "rgba16f" or "rgba32f"
  int face_size = 0;
  int levels = 0;                // levels in the file
  std::vector<int> levels_baked; // levels filtered for the gloss the scene uses; others are placeholders
  double gloss_scale = 10.0, gloss_bias = 1.0;  // n = 2^(scale·g + bias)
  // The file's level exponents ([0] = inf) and the shader's environment_lod
  // (mirror slope, g1, slope, last level; cubemap/cube.hpp GlossLod). Empty:
  // the linear layout of `levels` (level ℓ holds g = 1 − ℓ/(levels − 1)).
  std::vector<double> exponents, lod;
  glm::dvec3 center{0.0}, box_min{0.0}, box_max{0.0};
  double radius = 0.0, offset_distance = 0.0;
};

struct PackageDraw {
  std::string name;              // the scene instance (or view object)
  std::string material;          // glint material name
  uint64_t key = 0;              // the variant it draws with
  int lights = 0;
  std::string precision;         // "full" or "relaxed"
  std::string probe;             // "" for none
};

struct PackageScene {
  std::string scene;             // the scene file's name
  std::vector<PackageTexture> textures;
  std::vector<PackageProbe> probes;
  std::vector<PackageDraw> draws;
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
