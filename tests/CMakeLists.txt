# Unit tests per compiler stage, golden backend outputs, the permutation
# suite over the sample library, and end-to-end CLI/package tests.
find_package(GTest REQUIRED)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime)

add_library(glint_test_support STATIC support/test_support.cpp)
glint_target_defaults(glint_test_support)
target_link_libraries(glint_test_support PUBLIC glint_compiler GTest::gtest)
target_compile_definitions(glint_test_support PUBLIC
  GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GLINT_EXE="$<TARGET_FILE:glint>")

function(glint_test name)
  add_executable(${name} ${ARGN})
  glint_target_defaults(${name})
  target_link_libraries(${name} PRIVATE glint_test_support GTest::gtest_main)
  add_dependencies(${name} glint)
  add_test(NAME ${name} COMMAND ${name})
  # Vulkan loaders want XDG_RUNTIME_DIR; tests get their own.
  set_tests_properties(${name} PROPERTIES ENVIRONMENT
    "GLINT_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/test-cache;XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime")
endfunction()

glint_test(test_lexer test_lexer.cpp)
glint_test(test_parser test_parser.cpp)
glint_test(test_sema test_sema.cpp)
glint_test(test_planner test_planner.cpp)
glint_test(test_emit test_emit.cpp)
glint_test(test_cache test_cache.cpp)
glint_test(test_permutations test_permutations.cpp)
glint_test(test_cli test_cli.cpp)
glint_test(test_package test_package.cpp)
glint_test(test_depfile test_depfile.cpp)
# The consumer library (runtime/package) against compiled packages; its
# uniform writer against the runtime's fill_block.
glint_test(test_package_api test_package_api.cpp)
target_link_libraries(test_package_api PRIVATE glint_package glint_runtime)
# glint check and the scene section of a package (the bathroom scene).
glint_test(test_check test_check.cpp)
target_link_libraries(test_check PRIVATE glint_package glint_probes)
glint_test(test_cubemap test_cubemap.cpp)
target_link_libraries(test_cubemap PRIVATE glint_cubemap)
glint_test(test_reference test_reference.cpp)
target_link_libraries(test_reference PRIVATE glint_reference)
glint_test(test_render test_render.cpp)
target_link_libraries(test_render PRIVATE glint_runtime)
glint_test(test_render_cli test_render_cli.cpp)
target_link_libraries(test_render_cli PRIVATE glint_cubemap)
# glint render --package against the on-the-fly render, pixel for pixel.
glint_test(test_render_package test_render_package.cpp)
target_link_libraries(test_render_package PRIVATE glint_image)
glint_test(test_gl test_gl.cpp)
target_link_libraries(test_gl PRIVATE glint_gl)
glint_test(test_baker test_baker.cpp)
target_link_libraries(test_baker PRIVATE glint_baker glint_runtime glint_image PkgConfig::OIIO)
glint_test(test_cube_io test_cube_io.cpp)
target_link_libraries(test_cube_io PRIVATE glint_baker glint_runtime glint_image PkgConfig::OIIO)
glint_test(test_bake_filters test_bake_filters.cpp)
target_link_libraries(test_bake_filters PRIVATE glint_baker)
glint_test(test_bake_end_to_end test_bake_end_to_end.cpp)
target_link_libraries(test_bake_end_to_end PRIVATE glint_baker)
glint_test(test_bake_detail test_bake_detail.cpp)
target_link_libraries(test_bake_detail PRIVATE glint_baker glint_image glint_runtime)
glint_test(test_bake_layout test_bake_layout.cpp)
target_link_libraries(test_bake_layout PRIVATE glint_baker)
glint_test(test_bake_fit test_bake_fit.cpp)
target_link_libraries(test_bake_fit PRIVATE glint_baker)
glint_test(test_bake_importance test_bake_importance.cpp)
target_link_libraries(test_bake_importance PRIVATE glint_baker glint_baker_vulkan glint_runtime)
glint_test(test_ktx2 test_ktx2.cpp)
target_link_libraries(test_ktx2 PRIVATE glint_cubemap)
glint_test(test_bake_report test_bake_report.cpp)
target_link_libraries(test_bake_report PRIVATE glint_baker)
glint_test(test_startup test_startup.cpp)
target_link_libraries(test_startup PRIVATE glint_image)
glint_test(test_image_file test_image_file.cpp)
# Output files: the write discipline, full disks (a tmpfs), sweeps, AOV sets.
glint_test(test_outputs test_outputs.cpp)
target_link_libraries(test_image_file PRIVATE glint_image fmt::fmt ${CMAKE_DL_LIBS})
target_compile_definitions(test_image_file PRIVATE GLINT_TEST_OIIO_MODULE="$<TARGET_FILE:glint_oiio>")

# Golden outputs have their own main: `test_golden --update` rewrites them.
add_executable(test_golden test_golden.cpp)
glint_target_defaults(test_golden)
target_link_libraries(test_golden PRIVATE glint_test_support)
add_test(NAME test_golden COMMAND test_golden)

# The capture pass and the probes report (glint capture, glint probes).
glint_test(test_probes test_probes.cpp)
target_link_libraries(test_probes PRIVATE glint_probes)

# Ray-traced truth (runtime/truth): Embree tracer and lobe integrals.
glint_test(test_truth test_truth.cpp)
target_link_libraries(test_truth PRIVATE glint_truth)

# Scene files (runtime/scene) and the bathroom generator (tools/scenegen).
add_executable(test_scene test_scene.cpp)
glint_target_defaults(test_scene)
target_link_libraries(test_scene PRIVATE glint_scene glint_test_support GTest::gtest_main TinyGLTF::TinyGLTF
                      PkgConfig::OIIO)
target_compile_definitions(test_scene PRIVATE GLINT_SCENEGEN_EXE="$<TARGET_FILE:glint-scenegen>")
add_dependencies(test_scene glint-scenegen)
add_test(NAME test_scene COMMAND test_scene)

# The persistent scene renderer (render slice): multi-draw frames, AOVs with
# the draw index, pipeline reuse and the cube-face capture matrices.
glint_test(test_scene_renderer test_scene_renderer.cpp)
target_link_libraries(test_scene_renderer PRIVATE glint_runtime)
add_subdirectory(browser)
add_subdirectory(install)

glint_test(test_build test_build.cpp)
target_link_libraries(test_build PRIVATE glint_scene_build glint_baker)

# Layering (cmake/GlintLayers.cmake): configure refuses an upward link; this
# checks every glint include of every library's sources, and that the check
# does fail on an upward include (the fixture, read as the baker's).
add_test(NAME layering_includes COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         -P ${PROJECT_SOURCE_DIR}/cmake/check_includes.cmake)
add_test(NAME layering_refuses_an_upward_include COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         -DEXTRA_FILE=${CMAKE_CURRENT_SOURCE_DIR}/layering/upward_include.hpp -DEXTRA_LIBRARY=glint_baker
         -P ${PROJECT_SOURCE_DIR}/cmake/check_includes.cmake)
set_tests_properties(layering_refuses_an_upward_include PROPERTIES
                     PASS_REGULAR_EXPRESSION "upward_include.hpp \\(glint_baker, layer 2\\) includes glint/probes")

# Diagnostics as files (tests/diagnostics/README.md): every NAME.glint there
# against NAME.glint.expected; `test_diagnostics --update` rewrites them.
add_executable(test_diagnostics test_diagnostics.cpp)
glint_target_defaults(test_diagnostics)
target_link_libraries(test_diagnostics PRIVATE glint_test_support)
add_test(NAME test_diagnostics COMMAND test_diagnostics)

# Hostile input (docs/reliability.md): names, nesting, external references,
# devices and FIFOs, tampered packages, maximums.
glint_test(test_hostile test_hostile.cpp)
target_link_libraries(test_hostile PRIVATE glint_scene glint_package)

# Real content (docs/scene.md): the composed bathroom and the product shot,
# composition, glTF values, probe assignment, the environment, empty views.
glint_test(test_content test_content.cpp)
target_link_libraries(test_content PRIVATE glint_scene glint_probes PkgConfig::OIIO)
