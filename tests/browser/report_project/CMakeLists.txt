# The bathroom scene built by glint_add_materials(SCENE ...) (tests/browser/
# report_page.cmake): one `glint build` step with a depfile.
cmake_minimum_required(VERSION 3.25)
project(glint_report_page LANGUAGES NONE)
include(${GLINT_SOURCE_DIR}/cmake/GlintMaterials.cmake)
glint_add_materials(TARGET bathroom
  SCENE ${SCENE}
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/bathroom
  JOBS 2
  OPTIONS --view-scale 0.25 --max-probe-size 32)
