cmake_minimum_required(VERSION 3.25)
project(glint VERSION 0.1.0 LANGUAGES C CXX)

# Flags are scoped to targets (glint_target_defaults); nothing here touches
# CMAKE_CXX_FLAGS, so third-party targets are built as their packagers intended.
option(GLINT_WERROR "Treat warnings as errors in glint's own targets" OFF)
option(GLINT_BUILD_TESTS "Build the test suite" ON)
option(GLINT_BUILD_BENCH "Build the benchmarks" ON)
# libFuzzer harnesses (fuzz/README.md): needs clang; use its own build folder,
# as every glint target is then built with sanitizers.
option(GLINT_FUZZ "Build the libFuzzer harnesses, glint's code under ASan and UBSan" OFF)
if(GLINT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GLINT_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  set(GLINT_SANITIZE_FLAGS -fsanitize=address,undefined -fsanitize=fuzzer-no-link
      -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -gline-tables-only)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(GlintTargets)
include(GlintDependencies)
include(GlintLayers)

add_subdirectory(base)
add_subdirectory(compiler)
add_subdirectory(runtime)
add_subdirectory(baker)
add_subdirectory(tools/glint)
add_subdirectory(tools/scenegen)
# cmake --install: the glint executable, the libraries, headers and the
# relocatable CMake package (docs/integration.md).
include(GlintInstall)
# Every link points down a layer (cmake/GlintLayers.cmake); tests/CMakeLists
# checks the includes too.
glint_check_layering()

if(GLINT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GLINT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GLINT_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()
