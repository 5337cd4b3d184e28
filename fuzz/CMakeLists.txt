# libFuzzer harnesses (fuzz/README.md). Configured only with GLINT_FUZZ=ON,
# in a build folder of its own: glint's targets are then instrumented
# (glint_target_defaults), third-party ones are not.
#
#   cmake --build build-fuzz --target glint_fuzz   builds every harness
#   ctest --test-dir build-fuzz                   the smoke run of each
set(GLINT_FUZZ_SMOKE_SECONDS 10 CACHE STRING "Seconds each harness runs in the smoke test")

add_custom_target(glint_fuzz)

function(glint_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  glint_target_defaults(${name})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  add_dependencies(glint_fuzz ${name})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(dict)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
    set(dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  endif()
  # The smoke: the seed corpus (read only: new inputs go to a scratch folder),
  # then mutations for a fixed time. Any crash, leak, timeout or OOM fails it.
  add_test(NAME ${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke.sh $<TARGET_FILE:${name}> ${corpus}
                   ${CMAKE_CURRENT_BINARY_DIR}/smoke/${name} ${GLINT_FUZZ_SMOKE_SECONDS} ${dict})
endfunction()

glint_fuzzer(fuzz_frontend SOURCES fuzz_frontend.cpp LIBS glint_compiler)
glint_fuzzer(fuzz_ktx2 SOURCES fuzz_ktx2.cpp LIBS glint_cubemap)
# The baker's reading files (and the synthetic maps they accept), not
# glint_baker: its filters and reports would double the sanitizer build for
# code no harness reaches.
glint_fuzzer(fuzz_image SOURCES fuzz_image.cpp ${PROJECT_SOURCE_DIR}/baker/src/source.cpp
             ${PROJECT_SOURCE_DIR}/baker/src/synthetic.cpp ${PROJECT_SOURCE_DIR}/baker/src/cube_io.cpp LIBS glint_runtime glint_image glint_cubemap glint_compiler fmt::fmt)
target_include_directories(fuzz_image PRIVATE ${PROJECT_SOURCE_DIR}/baker/include)
glint_fuzzer(fuzz_gltf SOURCES fuzz_gltf.cpp LIBS glint_runtime)
glint_fuzzer(fuzz_scene SOURCES fuzz_scene.cpp LIBS glint_scene)
target_compile_definitions(fuzz_scene PRIVATE GLINT_FUZZ_SCENE_PARTS="${CMAKE_CURRENT_SOURCE_DIR}/scene_parts")
# The whole scene path: scene JSON and .glb mutated together, through the
# loader, the resolver and the build planner.
glint_fuzzer(fuzz_scene_path SOURCES fuzz_scene_path.cpp LIBS glint_scene_build)
target_compile_definitions(fuzz_scene_path PRIVATE GLINT_FUZZ_SCENE_PARTS="${CMAKE_CURRENT_SOURCE_DIR}/scene_parts")
# The CLI's parsers live in the executable's sources: compile the one file
# that holds them (it also holds load_library and open_vulkan, hence the
# libraries).
glint_fuzzer(fuzz_cli_numbers SOURCES fuzz_cli_numbers.cpp ${PROJECT_SOURCE_DIR}/tools/glint/cli_common.cpp
             ${PROJECT_SOURCE_DIR}/tools/glint/console.cpp LIBS glint_compiler glint_runtime fmt::fmt)
target_include_directories(fuzz_cli_numbers PRIVATE ${PROJECT_SOURCE_DIR}/tools/glint)
