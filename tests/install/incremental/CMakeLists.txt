# A tiny project for the incremental-build test (tests/install): four
# material files, two of which import a shared base, and one unrelated file.
cmake_minimum_required(VERSION 3.25)
project(glint_incremental LANGUAGES NONE)
find_package(glint 0.1 REQUIRED COMPONENTS tool)
glint_add_materials(TARGET materials
  SOURCES materials/leaf_a.glint materials/leaf_b.glint materials/solo.glint materials/sub/nested.glint
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/packages
  TARGETS spv essl300
  LIGHTS 1
  PRECISION full)
