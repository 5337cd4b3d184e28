# Every dependency comes from a Debian 12 package; the traps are listed in
# docs/architecture.md ("Build system notes") and handled here once.

# glslang's CMake config names Threads::Threads without finding it.
find_package(Threads REQUIRED)
find_package(glslang REQUIRED CONFIG)
find_package(SPIRV-Tools REQUIRED CONFIG)
find_package(SPIRV-Tools-opt REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)

# libxxhash-dev has a pkg-config file but no CMake config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
# OpenImageIO's CMake config names /usr/include/opencv4, absent without
# OpenCV: go through pkg-config instead.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(TinyGLTF REQUIRED CONFIG)
# The @pmndrs/assets models are Draco-compressed glTF.
find_package(draco REQUIRED CONFIG)

# SPIRV-Cross ships static libraries and no CMake config (GlintSpirvCross.cmake,
# installed with the package).
include(GlintSpirvCross)
set(_glint_spvc_libs ${GLINT_SPIRV_CROSS_LIBRARIES})
# glm is header-only; compiler headers include it.
find_package(glm REQUIRED CONFIG)

# The on-disk cache is keyed by the exact tool binaries: fingerprint the
# static libraries we link, so a package upgrade invalidates old entries.
set(_glint_fingerprint "")
foreach(lib ${_glint_spvc_libs})
  file(SHA256 ${lib} _h)
  string(APPEND _glint_fingerprint "${_h}")
endforeach()
foreach(tgt glslang::glslang glslang::MachineIndependent glslang::SPIRV glslang::HLSL SPIRV-Tools-static SPIRV-Tools-opt)
  get_target_property(_loc ${tgt} IMPORTED_LOCATION_RELEASE)
  if(NOT _loc)
    get_target_property(_loc ${tgt} IMPORTED_LOCATION)
  endif()
  if(NOT _loc OR NOT EXISTS "${_loc}")
    message(FATAL_ERROR "glint: cannot locate the library of ${tgt} for the cache fingerprint")
  endif()
  file(SHA256 ${_loc} _h)
  string(APPEND _glint_fingerprint "${_h}")
endforeach()
string(SHA256 GLINT_TOOL_FINGERPRINT "${_glint_fingerprint}")
