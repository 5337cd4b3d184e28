// Placeholder until the cone filter lands.
#include <stdexcept>

#include "glint/baker/filter.hpp"

namespace glint::bake {
cube::Chain filter_cone(const cube::Level&, int, const FilterOptions&) {
  throw std::logic_error("cone is not implemented yet");
}
}  // namespace glint::bake
