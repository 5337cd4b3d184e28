// SPIRV-Cross backends: one optimised SPIR-V module → GLSL 330 core, GLSL ES
// 300, HLSL SM 5.0 / 6.0 and MSL 2.1, with the binding model of
// docs/binding-model.md applied identically for every target.
#pragma once

#include <span>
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

// Where one resource of the binding model lands in each target: the one
// table cross_compile applies and the package manifest's `conventions`
// spell out (docs/binding-model.md, "Per-target mapping").
struct BindingPoint {
  const char* name;   // block name ("Material") or sampler name ("environment")
  bool block;         // a uniform block; else a combined image sampler
  int set, binding;   // SPIR-V descriptor set and binding
  int hlsl_register;  // HLSL b<i> for a block, t<i> and s<i> for a sampler (space 0)
  int msl_index;      // MSL [[buffer(i)]] for a block, [[texture(i)]] and [[sampler(i)]] for a sampler
};
std::span<const BindingPoint> binding_points();

// Cross-compiles one stage. `target` must not be Target::spirv.
CrossResult cross_compile(const SpirvWords& words, Stage stage, Target target);

}  // namespace glint
