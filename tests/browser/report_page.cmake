cmake_minimum_required(VERSION 3.25)
# ctest browser_report_page: the bathroom scene built through
# glint_add_materials(SCENE ...) with Ninja (small views and probes), its
# report.html checked in headless Chromium (page_check.mjs: no console error,
# page error or failed request; every image decoded), then the scene step's
# depfile: a no-op build runs no glint step, touching a material the scene
# uses reruns the one step, touching an unrelated file none.
#   cmake -DGLINT=... -DNODE=... -DSOURCE_DIR=... -DWORK=... -P report_page.cmake
set(src "${WORK}/src")
set(build "${WORK}/build")
file(REMOVE_RECURSE "${WORK}")
file(COPY "${SOURCE_DIR}/scenes" "${SOURCE_DIR}/materials" DESTINATION "${src}")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/tests/browser/report_project" -B "${build}" -G Ninja
                "-DGLINT_SOURCE_DIR=${SOURCE_DIR}" "-DGLINT_EXECUTABLE=${GLINT}" "-DSCENE=${src}/scenes/bathroom.scene.json"
                "-DGLINT_CACHE_DIR=${WORK}/cache"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configure failed (${rc}):\n${out}\n${err}")
endif()

function(build_and_count label expected)
  execute_process(COMMAND ninja -C "${build}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${label}: ninja failed (${rc}):\n${out}\n${err}")
  endif()
  string(REGEX MATCHALL "glint build bathroom.scene.json" steps "${out}")
  list(LENGTH steps n)
  message(STATUS "${label}: ${n} glint build steps")
  if(NOT n EQUAL expected)
    message(FATAL_ERROR "${label}: ${n} glint build steps, expected ${expected}\n${out}")
  endif()
endfunction()

build_and_count("full build" 1)
execute_process(COMMAND "${NODE}" "${SOURCE_DIR}/tests/browser/page_check.mjs" "${build}/bathroom/report.html"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "report.html failed the page check (${rc})")
endif()
string(REGEX MATCH "([0-9]+) images \\(([0-9]+) decoded" _ "${out}")
if(NOT CMAKE_MATCH_1 EQUAL CMAKE_MATCH_2 OR CMAKE_MATCH_1 LESS 2)
  message(FATAL_ERROR "report.html: ${CMAKE_MATCH_2} of ${CMAKE_MATCH_1} images decoded; expected views and probe levels")
endif()

file(READ "${build}/bathroom.d" dep)
foreach(f scenes/bathroom.scene.json scenes/bathroom.glb scenes/tile_albedo.png materials/metals.glint
          materials/bathroom_base.glint)
  string(FIND "${dep}" "${src}/${f}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the scene's depfile does not list ${f}:\n${dep}")
  endif()
endforeach()
build_and_count("no-op build" 0)
file(TOUCH "${src}/materials/bathroom_base.glint")
build_and_count("touch bathroom_base.glint" 1)
file(TOUCH "${src}/scenes/unrelated.txt")
build_and_count("touch an unrelated file" 0)
