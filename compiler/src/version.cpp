#include "glint/compiler/version.hpp"

#include "glint_build_info.hpp"

namespace glint {
const char* version() { return GLINT_VERSION; }
}  // namespace glint
