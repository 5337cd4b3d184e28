// Placeholder until importance sampling lands.
#include <stdexcept>

#include "glint/baker/filter.hpp"

namespace glint::bake {
cube::Chain filter_importance(const cube::Level&, int, const FilterOptions&) {
  throw std::logic_error("importance sampling is not implemented yet");
}
}  // namespace glint::bake
