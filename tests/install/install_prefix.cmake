cmake_minimum_required(VERSION 3.25)
# ctest install_prefix: `cmake --install` of this build into a fresh prefix,
# which is then moved (a relocatable package works from anywhere). Checks the
# layout, that no installed text file names the build or source tree, that the
# installed glint runs and loads the image module installed beside it.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK=... -DLIBDIR=lib -P install_prefix.cmake
# Leaves WORK/prefix for the tests that need it (fixture glint_prefix).
foreach(v BUILD_DIR SOURCE_DIR WORK LIBDIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "install_prefix.cmake: ${v} is not set")
  endif()
endforeach()
set(staging "${WORK}/prefix-installed")
set(prefix "${WORK}/prefix")
file(REMOVE_RECURSE "${staging}" "${prefix}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${staging}"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}): ${err}")
endif()
file(RENAME "${staging}" "${prefix}")
message(STATUS "installed, then moved to ${prefix}")

set(expected
  bin/glint
  ${LIBDIR}/libglint_compiler.a
  ${LIBDIR}/libglint_package.a
  ${LIBDIR}/glint/libglint_oiio.so
  ${LIBDIR}/glint/libglint_exr.so
  ${LIBDIR}/cmake/glint/glintConfig.cmake
  ${LIBDIR}/cmake/glint/glintConfigVersion.cmake
  ${LIBDIR}/cmake/glint/glintCompilerTargets.cmake
  ${LIBDIR}/cmake/glint/glintPackageTargets.cmake
  ${LIBDIR}/cmake/glint/glintToolTargets.cmake
  ${LIBDIR}/cmake/glint/GlintMaterials.cmake
  ${LIBDIR}/pkgconfig/glint.pc
  include/glint/package/package.hpp
  include/glint/compiler/package.hpp
  include/glint/base/depfile.hpp)
foreach(f IN LISTS expected)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
list(LENGTH expected n)
message(STATUS "${n} expected files present")

# No installed text file may name the machine's build or source tree, or the
# prefix it was installed to before the move.
file(GLOB_RECURSE texts "${prefix}/*.cmake" "${prefix}/*.pc" "${prefix}/*.hpp")
foreach(f IN LISTS texts)
  file(READ "${f}" body)
  foreach(forbidden "${BUILD_DIR}" "${SOURCE_DIR}" "${staging}")
    string(FIND "${body}" "${forbidden}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${f} names ${forbidden}")
    endif()
  endforeach()
endforeach()
list(LENGTH texts n)
message(STATUS "${n} installed text files name no build, source or staging path")

# The installed glint runs, and an image-writing command loads the module
# installed under lib/glint (glibc's LD_DEBUG=files names every dlopen).
execute_process(COMMAND "${prefix}/bin/glint" --version OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^glint [0-9]")
  message(FATAL_ERROR "installed glint --version: ${rc} ${out}")
endif()
# A render to OUTPUT loads MODULE from the prefix's lib/glint, not the build tree's.
function(expect_render_loads output module)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env LD_DEBUG=files
                  "${prefix}/bin/glint" render --material "${SOURCE_DIR}/materials/walls.glint:painted_plaster"
                  --size 8x8 -o "${WORK}/${output}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "installed glint render to ${output} failed (${rc}): ${err}")
  endif()
  string(REGEX MATCH "file=[^ ]*${module} \\[0\\];  generating link map" loaded "${err}")
  if(NOT loaded STREQUAL "file=${prefix}/${LIBDIR}/glint/${module} [0];  generating link map")
    message(FATAL_ERROR "the installed glint loaded '${loaded}', not ${module} in ${prefix}/${LIBDIR}/glint")
  endif()
  message(STATUS "installed glint rendered ${output} with ${prefix}/${LIBDIR}/glint/${module}")
endfunction()
expect_render_loads(installed-render.png libglint_oiio.so)
expect_render_loads(installed-render.exr libglint_exr.so)
