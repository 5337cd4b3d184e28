// Reflection: what a compiled variant expects from the application, read
// back from its SPIR-V with SPIRV-Cross (never from the emitter's intent), so
// the JSON always describes the module that ships.
#pragma once

#include <nlohmann/json.hpp>

#include "glint/base/features.hpp"
#include "glint/compiler/shader_tools.hpp"

namespace glint {

// {"vertex_inputs", "varyings", "fragment_outputs", "uniform_blocks",
//  "samplers", "spec_constants"}; schema in
// docs/binding-model.md.
nlohmann::ordered_json reflect_variant(const SpirvWords& vertex, const SpirvWords& fragment);

}  // namespace glint
