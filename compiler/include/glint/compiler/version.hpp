// glint's own version (from the CMake project).
#pragma once

namespace glint {
const char* version();
}
