cmake_minimum_required(VERSION 3.25)
# ctest install_consumer_example: examples/consumer configured against the
# installed (and moved) prefix with Ninja, built (its materials compiled by
# glint_add_materials with the installed glint), and run. Also reads glint.pc.
#   cmake -DSOURCE_DIR=... -DWORK=... -DLIBDIR=lib -P consumer_example.cmake
set(prefix "${WORK}/prefix")
set(build "${WORK}/consumer")
file(REMOVE_RECURSE "${build}")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/examples/consumer" -B "${build}" -G Ninja
                "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release "-DGLINT_CACHE_DIR=${WORK}/consumer-cache"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the example failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${build}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the example failed (${rc}):\n${out}\n${err}")
endif()
string(REGEX MATCHALL "glint compile [a-z_]+\\.glint" steps "${out}")
message(STATUS "example built; glint steps: ${steps}")
if(NOT "glint compile red_lacquer.glint" IN_LIST steps OR NOT "glint compile green_lacquer.glint" IN_LIST steps)
  message(FATAL_ERROR "the example's build did not compile both materials:\n${out}")
endif()
# The example must have used the installed glint, not this build's.
file(READ "${build}/build.ninja" ninja)
string(FIND "${ninja}" "${prefix}/bin/glint" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the example's build does not run ${prefix}/bin/glint")
endif()

execute_process(COMMAND "${build}/consumer" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "consumer printed:\n${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer failed (${rc}): ${err}")
endif()
foreach(re "material red_lacquer, 2 lights, full precision -> variant"
           "module spv +vert" "module spv +frag" "module essl300 +frag"
           "Material block: [0-9]+ bytes"
           "specular_intensity +float 0\\.8\n")
  if(NOT out MATCHES "${re}")
    message(FATAL_ERROR "the consumer's output lacks /${re}/")
  endif()
endforeach()
# A parameter value reaches the block.
execute_process(COMMAND "${build}/consumer" "${build}/packages/red_lacquer" red_lacquer 1 shine=0.25
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "specular_intensity +float 0\\.25\n" OR NOT out MATCHES "1 lights")
  message(FATAL_ERROR "consumer with shine=0.25 (${rc}):\n${out}${err}")
endif()

# pkg-config finds the moved prefix through glint.pc's own location.
find_program(PKG_CONFIG pkg-config REQUIRED)
execute_process(COMMAND "${CMAKE_COMMAND}" -E env "PKG_CONFIG_PATH=${prefix}/${LIBDIR}/pkgconfig"
                "${PKG_CONFIG}" --cflags --libs glint RESULT_VARIABLE rc OUTPUT_VARIABLE flags ERROR_VARIABLE err)
string(STRIP "${flags}" flags)
message(STATUS "pkg-config --cflags --libs glint: ${flags}")
string(REGEX MATCH "-I([^ ]+)" _ "${flags}")
set(inc "${CMAKE_MATCH_1}")
string(REGEX MATCH "-L([^ ]+)" _ "${flags}")
set(lib "${CMAKE_MATCH_1}")
if(NOT rc EQUAL 0 OR NOT EXISTS "${inc}/glint/package/package.hpp" OR NOT EXISTS "${lib}/libglint_package.a"
   OR NOT flags MATCHES "-lglint_package")
  message(FATAL_ERROR "pkg-config glint (${rc}): '${flags}' does not lead to the installed header and library ${err}")
endif()
file(REAL_PATH "${inc}" inc)
if(NOT inc STREQUAL "${prefix}/include")
  message(FATAL_ERROR "glint.pc's include directory is ${inc}, not the moved prefix's ${prefix}/include")
endif()
