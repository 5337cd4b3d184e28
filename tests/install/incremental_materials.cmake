cmake_minimum_required(VERSION 3.25)
# ctest install_incremental_materials: a tiny project using glint_add_materials
# (tests/install/incremental), configured with Ninja against the installed
# prefix. Counts the glint steps Ninja runs: a full build runs one per source;
# a no-op build none; touching a leaf exactly its step; touching the shared
# base exactly its dependents (found through the depfiles); touching an
# unrelated file none; an edit of the base that changes its meaning rebuilds
# the dependents' packages with new content.
#   cmake -DSOURCE_DIR=... -DWORK=... -P incremental_materials.cmake
set(prefix "${WORK}/prefix")
set(src "${WORK}/incremental-src")
set(build "${WORK}/incremental-build")
file(REMOVE_RECURSE "${src}" "${build}")
file(COPY "${SOURCE_DIR}/tests/install/incremental/" DESTINATION "${src}")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${src}" -B "${build}" -G Ninja "-DCMAKE_PREFIX_PATH=${prefix}"
                "-DGLINT_CACHE_DIR=${WORK}/incremental-cache"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configure failed (${rc}):\n${out}\n${err}")
endif()

# Runs ninja, returns the sorted names of the glint steps it ran.
function(build_and_count label expected)
  execute_process(COMMAND ninja -C "${build}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${label}: ninja failed (${rc}):\n${out}\n${err}")
  endif()
  string(REGEX MATCHALL "glint compile [a-z_]+\\.glint" lines "${out}")
  set(ran)
  foreach(l IN LISTS lines)
    string(REGEX REPLACE "glint compile ([a-z_]+)\\.glint" "\\1" n "${l}")
    list(APPEND ran "${n}")
  endforeach()
  list(SORT ran)
  list(LENGTH ran count)
  message(STATUS "${label}: ${count} glint steps [${ran}]")
  if(NOT "${ran}" STREQUAL "${expected}")
    message(FATAL_ERROR "${label}: ran [${ran}], expected [${expected}]\n${out}")
  endif()
endfunction()

build_and_count("full build" "leaf_a;leaf_b;nested;solo")
build_and_count("no-op build" "")
file(TOUCH "${src}/materials/leaf_a.glint")
build_and_count("touch leaf_a.glint" "leaf_a")
file(TOUCH "${src}/materials/solo.glint")
build_and_count("touch solo.glint" "solo")
file(TOUCH "${src}/materials/base.glint")
build_and_count("touch base.glint" "leaf_a;leaf_b;nested")
file(TOUCH "${src}/materials/notes.txt")
build_and_count("touch notes.txt" "")
build_and_count("no-op build again" "")

# A real edit of the base: its dependents rerun and their packages change.
file(READ "${build}/packages/leaf_b/manifest.json" before)
file(READ "${src}/materials/base.glint" base)
string(REPLACE "power: 32" "power: 12" base "${base}")
file(WRITE "${src}/materials/base.glint" "${base}")
build_and_count("edit base.glint" "leaf_a;leaf_b;nested")
file(READ "${build}/packages/leaf_b/manifest.json" after)
if(before STREQUAL after)
  message(FATAL_ERROR "editing the base left leaf_b's manifest unchanged")
endif()
message(STATUS "editing the base changed leaf_b's manifest")
