// Placeholder until the Vulkan compute path lands.
#include "glint/baker/filter.hpp"

namespace glint::bake {
FilterResult filter_vulkan(const cube::Level&, int, const FilterOptions&) {
  return {{}, "the Vulkan compute path is not implemented yet"};
}
}  // namespace glint::bake
