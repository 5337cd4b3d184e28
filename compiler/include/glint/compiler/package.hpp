// Package writer: OUT/manifest.json plus content-addressed module files
// (modules/<hash>.<vert|frag>.<spv|glsl|essl|hlsl|metal>) and reflection
// JSON. Identical files are stored once. The package is assembled in a
// temporary directory and swapped into place, so OUT is either the old
// package or the complete new one, never a mixture.
#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/compiler/sema.hpp"
#include "glint/compiler/variant_compiler.hpp"

namespace glint {

struct PackageInput {
  const Library* library = nullptr;
  const Plan* plan = nullptr;
  const std::vector<VariantArtifacts>* artifacts = nullptr;  // per plan.variants
  CompileOptions options;
  int max_lights = kDefaultMaxLights;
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
