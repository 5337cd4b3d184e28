// SPIRV-Cross backends: one optimised SPIR-V module → GLSL 330 core, GLSL ES
// 300, HLSL SM 5.0 / 6.0 and MSL 2.1, with the binding model of
// docs/binding-model.md applied identically for every target.
#pragma once

#include <string>
#include <vector>

#include "glint/base/targets.hpp"
#include "glint/compiler/shader_tools.hpp"

namespace glint {

struct CrossResult {
  bool ok = false;
  std::string source;
  std::string log;
};

// Cross-compiles one stage. `target` must not be Target::spirv.
CrossResult cross_compile(const SpirvWords& words, Stage stage, Target target);

}  // namespace glint
