# glint_baker_vulkan: the baker's `vulkan` method over the headless Vulkan
# context (glint_runtime), its compute shader compiled by glslang in-process
# (glint_compiler).
add_library(glint_baker_vulkan STATIC src/filter_vulkan.cpp)
glint_target_defaults(glint_baker_vulkan)
target_include_directories(glint_baker_vulkan PUBLIC include)
# Vulkan structs are filled as `VkFoo info{VK_STRUCTURE_TYPE_FOO};`.
target_compile_options(glint_baker_vulkan PRIVATE -Wno-missing-field-initializers)
target_link_libraries(glint_baker_vulkan PUBLIC glint_baker PRIVATE glint_runtime glint_compiler fmt::fmt)
