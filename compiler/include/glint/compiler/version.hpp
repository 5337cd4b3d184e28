// glint's own version (from the CMake project), and the identity of the
// running build.
#pragma once

#include <string>

namespace glint {
const char* version();

// The GNU build ID of the running executable (hex), which the linker derives
// from everything linked in; empty when it has none. Caches of work done by
// code (a scene build's input key and stage cache) add it, so a rebuilt or
// upgraded glint never serves what an older one produced.
const std::string& build_identity();
}  // namespace glint
