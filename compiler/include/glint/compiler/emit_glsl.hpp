// GLSL 450 emitter: one variant's vertex and fragment shaders, implementing
// docs/method.md §1–§5 with the conventions of §7. A variant holds only the
// code, uniforms and bindings of its live features (docs/binding-model.md).
#pragma once

#include <string>

#include "glint/compiler/features.hpp"

namespace glint {

// Binding model, the same for every target (docs/binding-model.md).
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

struct GlslSource {
  std::string vertex;
  std::string fragment;
};

GlslSource emit_glsl(const Features& features);

}  // namespace glint
