# The thin `glint` executable: argument parsing and formatting only; the
# work lives in the libraries.
add_executable(glint main.cpp heap.cpp compile_command.cpp render_command.cpp verify_command.cpp bake_command.cpp capture_command.cpp probes_command.cpp build_command.cpp check_command.cpp
  scene_common.cpp cli_common.cpp layout_option.cpp console.cpp)
glint_target_defaults(glint)
target_link_libraries(glint PRIVATE glint_compiler glint_runtime glint_gl glint_baker glint_baker_vulkan glint_probes glint_scene_build glint_package glint_image CLI11::CLI11 fmt::fmt)
