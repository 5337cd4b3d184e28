# glint_compiler: the material language front end, permutation planner,
# GLSL emitter, in-process shader tools, cache and package writer.
execute_process(COMMAND dpkg-query -W -f=${Version} libspirv-cross-c-shared-dev
                OUTPUT_VARIABLE GLINT_SPIRV_CROSS_VERSION ERROR_QUIET)
if(NOT GLINT_SPIRV_CROSS_VERSION)
  set(GLINT_SPIRV_CROSS_VERSION "unknown")
endif()
# The cache must also be invalidated by changes to glint's own emitter and
# backend code (pass lists, SPIRV-Cross options, bindings, reflection), not
# just by its version: fingerprint the sources, and re-run configure when
# any of them changes.
# The floor's tables (block members, bindings, targets, features) shape the
# generated code too.
file(GLOB _glint_compiler_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/include/glint/compiler/*.hpp
     ${PROJECT_SOURCE_DIR}/base/src/*.cpp ${PROJECT_SOURCE_DIR}/base/include/glint/base/*.hpp)
list(SORT _glint_compiler_sources)
set(_glint_src_fp "")
foreach(f ${_glint_compiler_sources})
  file(SHA256 ${f} _h)
  string(APPEND _glint_src_fp "${_h}")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_glint_compiler_sources})
string(SHA256 GLINT_SOURCE_FINGERPRINT "${_glint_src_fp}")
configure_file(glint_build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/glint_build_info.hpp @ONLY)

add_library(glint_compiler STATIC
  src/lexer.cpp
  src/parser.cpp
  src/loader.cpp
  src/sema.cpp
  src/planner.cpp
  src/emit_glsl.cpp
  src/shader_tools.cpp
  src/cross_compile.cpp
  src/reflection.cpp
  src/cache.cpp
  src/variant_compiler.cpp
  src/package.cpp
  src/version.cpp
)
add_library(glint::compiler ALIAS glint_compiler)
glint_target_defaults(glint_compiler)
set_target_properties(glint_compiler PROPERTIES EXPORT_NAME compiler)
target_include_directories(glint_compiler
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(glint_compiler
  PUBLIC glint_base nlohmann_json::nlohmann_json fmt::fmt glm::glm
  PRIVATE glslang::glslang glslang::SPIRV glslang::HLSL glslang::glslang-default-resource-limits
          SPIRV-Tools-opt SPIRV-Tools-static glint::spirv_cross Threads::Threads)
