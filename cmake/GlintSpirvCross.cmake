# SPIRV-Cross as Debian ships it: static libraries and headers, no CMake
# config. Defines the imported target glint::spirv_cross (link order matters:
# hlsl/msl before glsl before core) and GLINT_SPIRV_CROSS_LIBRARIES. Used by
# glint's own build and, installed, by glintConfig.cmake, so an installed
# glint::compiler finds the same libraries on the consumer's machine.
if(NOT TARGET glint::spirv_cross)
  set(GLINT_SPIRV_CROSS_LIBRARIES)
  foreach(_glint_part hlsl msl reflect glsl core)
    find_library(GLINT_SPIRV_CROSS_${_glint_part} NAMES spirv-cross-${_glint_part} REQUIRED)
    list(APPEND GLINT_SPIRV_CROSS_LIBRARIES ${GLINT_SPIRV_CROSS_${_glint_part}})
  endforeach()
  find_path(GLINT_SPIRV_CROSS_INCLUDE spirv_cross/spirv_cross.hpp REQUIRED)
  add_library(glint::spirv_cross INTERFACE IMPORTED)
  set_target_properties(glint::spirv_cross PROPERTIES
    INTERFACE_LINK_LIBRARIES "${GLINT_SPIRV_CROSS_LIBRARIES}"
    INTERFACE_INCLUDE_DIRECTORIES "${GLINT_SPIRV_CROSS_INCLUDE}")
endif()
