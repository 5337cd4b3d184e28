# The sample library built with glint_add_materials (bench/incremental.sh):
# one package per material file, all six targets, bathroom_base.glint the
# shared base of ceramics, metals and walls; lighting imports nothing.
cmake_minimum_required(VERSION 3.25)
project(glint_incremental_bench LANGUAGES NONE)
if(NOT GLINT_SOURCE_DIR)
  message(FATAL_ERROR "pass -DGLINT_SOURCE_DIR=the glint checkout")
endif()
include(${GLINT_SOURCE_DIR}/cmake/GlintMaterials.cmake)
glint_add_materials(TARGET sample_library
  SOURCES ${MATERIALS_DIR}/ceramics.glint ${MATERIALS_DIR}/lighting.glint ${MATERIALS_DIR}/metals.glint
          ${MATERIALS_DIR}/walls.glint
  ROOT ${MATERIALS_DIR}
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/packages)
