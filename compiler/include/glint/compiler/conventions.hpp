// The conventions of each target's modules, as the package manifest spells
// them out for an engine: clip space and depth range, matrix order, the
// version line, entry points and binding points (from binding_points(), the
// table cross_compile applies). docs/binding-model.md, "Conventions".
#pragma once

#include <nlohmann/json.hpp>

#include "glint/compiler/cross_compile.hpp"

namespace glint {

nlohmann::ordered_json target_conventions(Target t);

}  // namespace glint
