// The binding model, the same for every target (docs/binding-model.md):
// which descriptor set and binding each block and sampler has in SPIR-V, and
// where each lands in HLSL and MSL. The emitter declares these bindings,
// SPIRV-Cross applies the per-target table, and the manifest's conventions
// spell it out for an engine, all from this one file.
#pragma once

#include <span>

namespace glint {

namespace binding {
inline constexpr int kFrameSet = 0;
inline constexpr int kTransformBinding = 0;  // vertex: model, view_proj, normal_matrix
inline constexpr int kLightingBinding = 1;   // fragment: eye and point lights
inline constexpr int kProbeBinding = 2;      // fragment: the draw's probe (C, proxy), corrected variants
inline constexpr int kMaterialSet = 1;
inline constexpr int kMaterialBinding = 0;   // material constants and parameters
inline constexpr int kTextureBindingBase = 1;  // + Term index: ambient..emissive
inline constexpr int kEnvironmentBinding = 5;  // samplerCube
inline constexpr int kProbeDistanceBinding = 6;  // samplerCube of 1/|X - C|, depth-corrected variants
}  // namespace binding

// Where one resource of the binding model lands in each target
// (docs/binding-model.md, "Per-target mapping").
struct BindingPoint {
  const char* name;   // block name ("Material") or sampler name ("environment")
  bool block;         // a uniform block; else a combined image sampler
  int set, binding;   // SPIR-V descriptor set and binding
  int hlsl_register;  // HLSL b<i> for a block, t<i> and s<i> for a sampler (space 0)
  int msl_index;      // MSL [[buffer(i)]] for a block, [[texture(i)]] and [[sampler(i)]] for a sampler
};
std::span<const BindingPoint> binding_points();

}  // namespace glint
