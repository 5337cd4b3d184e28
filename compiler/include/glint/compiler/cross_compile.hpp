// SPIRV-Cross backends: one optimised SPIR-V module → GLSL 330 core, GLSL ES
// 300, HLSL SM 5.0 / 6.0 and MSL 2.1, with the binding model of
// docs/binding-model.md applied identically for every target.
#pragma once

#include <string>
#include <vector>

#include "glint/compiler/shader_tools.hpp"

namespace glint {

enum class Target { spirv, glsl330, essl300, hlsl50, hlsl60, msl21 };
inline constexpr Target kAllTargets[] = {Target::spirv,  Target::glsl330, Target::essl300,
                                         Target::hlsl50, Target::hlsl60,  Target::msl21};
const char* target_id(Target t);         // "spv", "glsl330", ...
const char* target_extension(Target t);  // "spv", "glsl", "essl", "hlsl", "metal"
bool parse_target(std::string_view id, Target& out);

struct CrossResult {
  bool ok = false;
  std::string source;
  std::string log;
};

// Cross-compiles one stage. `target` must not be Target::spirv.
CrossResult cross_compile(const SpirvWords& words, Stage stage, Target target);

}  // namespace glint
