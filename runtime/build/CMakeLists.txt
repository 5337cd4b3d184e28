# glint_build: the scene build (`glint build`): pure planner, input key,
# runner and report page (runtime/build, docs/cli.md "build").
add_library(glint_scene_build STATIC src/plan.cpp src/inputs.cpp src/runner.cpp src/report.cpp)
glint_target_defaults(glint_scene_build)
target_include_directories(glint_scene_build PUBLIC include)
target_link_libraries(glint_scene_build PUBLIC glint_probes glint_compiler glint_baker PRIVATE glint_image fmt::fmt)
