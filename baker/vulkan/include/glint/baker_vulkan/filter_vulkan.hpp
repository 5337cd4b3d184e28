// The baker's `vulkan` method: importance sampling in a Vulkan compute
// shader (docs/baking.md). It lives apart from the baker so that the baker
// links no GPU code; a user opts in by setting FilterOptions::vulkan to
// filter_vulkan (glint bake and glint build do).
#pragma once

#include "glint/baker/filter.hpp"

namespace glint::bake {

// Error set when no device opens or the shader fails.
FilterResult filter_vulkan(const cube::Level& level0, int levels, const FilterOptions& o);

}  // namespace glint::bake
