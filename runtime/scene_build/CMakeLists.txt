# glint_scene_build: the scene build (`glint build`): pure planner, input key,
# runner and report page (runtime/scene_build, docs/cli.md "build").
add_library(glint_scene_build STATIC src/plan.cpp src/inputs.cpp src/runner.cpp src/run.cpp src/compile_stage.cpp
  src/probe_stage.cpp src/view_stage.cpp src/full_library.cpp src/output_stage.cpp src/report.cpp)
glint_target_defaults(glint_scene_build)
target_include_directories(glint_scene_build PUBLIC include)
target_link_libraries(glint_scene_build PUBLIC glint_probes glint_compiler glint_baker PRIVATE glint_baker_vulkan glint_image fmt::fmt)
