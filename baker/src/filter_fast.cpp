// Placeholder until the fast filter lands.
#include <stdexcept>

#include "glint/baker/filter.hpp"

namespace glint::bake {
cube::Chain filter_fast(const cube::Level&, int, const FilterOptions&) {
  throw std::logic_error("fast is not implemented yet");
}
}  // namespace glint::bake
