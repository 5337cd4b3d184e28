// GLSL 450 emitter: one variant's vertex and fragment shaders, implementing
// docs/method.md §1–§5 with the conventions of §7. A variant holds only the
// code, uniforms and bindings of its live features (docs/binding-model.md).
#pragma once

#include <string>

#include "glint/base/bindings.hpp"
#include "glint/base/features.hpp"

namespace glint {

struct GlslSource {
  std::string vertex;
  std::string fragment;
};

GlslSource emit_glsl(const Features& features);

}  // namespace glint
