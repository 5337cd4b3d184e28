# glint_cubemap: cube-map conventions and sampling (method.md §4, §7).
add_library(glint_cubemap STATIC cubemap/src/cube.cpp cubemap/src/ktx2.cpp)
glint_target_defaults(glint_cubemap)
target_include_directories(glint_cubemap PUBLIC cubemap/include)
target_link_libraries(glint_cubemap PRIVATE glint_compiler)  # write_file_atomic

# glint_reference: the independent double-precision CPU reference shading.
add_library(glint_reference STATIC reference/src/shading.cpp)
glint_target_defaults(glint_reference)
target_include_directories(glint_reference PUBLIC reference/include)
target_link_libraries(glint_reference PUBLIC glint_cubemap glint_compiler)

# glint_runtime: headless Vulkan context, meshes and the offscreen renderer.
find_package(Vulkan REQUIRED)
add_library(glint_runtime STATIC
  vulkan/src/context.cpp
  vulkan/src/mesh.cpp
  vulkan/src/uniforms.cpp
  vulkan/src/renderer.cpp
  vulkan/src/scene_renderer.cpp
  vulkan/src/vk_objects.cpp
  vulkan/src/verify.cpp
  vulkan/src/verify_scene.cpp
  vulkan/src/image_io.cpp
  vulkan/src/gltf.cpp)
glint_target_defaults(glint_runtime)
target_include_directories(glint_runtime PUBLIC vulkan/include)
# Vulkan structs are initialised as `VkFoo info{VK_STRUCTURE_TYPE_FOO};`, the
# idiomatic zero-fill; -Wextra would flag every one of them.
target_compile_options(glint_runtime PRIVATE -Wno-missing-field-initializers)
target_link_libraries(glint_runtime PUBLIC glint_reference glint_compiler Vulkan::Vulkan fmt::fmt nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::OIIO TinyGLTF::TinyGLTF draco::draco)

# glint_gl: the EGL/GL route that draws the GLSL 330 and ES 300 outputs.
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl glesv2)
add_library(glint_gl STATIC gl/src/gl_renderer.cpp)
glint_target_defaults(glint_gl)
target_compile_options(glint_gl PRIVATE -Wno-missing-field-initializers)
target_include_directories(glint_gl PUBLIC gl/include)
target_link_libraries(glint_gl PUBLIC glint_runtime PRIVATE PkgConfig::EGL)

# glint_probes: a scene made drawable, the capture pass of its probes, the
# ray-traced truth and the probes report (glint capture, glint probes).
add_library(glint_probes STATIC
  probes/src/scene_setup.cpp
  probes/src/variants.cpp
  probes/src/frame.cpp
  probes/src/capture.cpp
  probes/src/truth.cpp
  probes/src/report_run.cpp
  probes/src/report.cpp)
glint_target_defaults(glint_probes)
target_include_directories(glint_probes PUBLIC probes/include)
target_link_libraries(glint_probes PUBLIC glint_scene glint_truth glint_runtime glint_baker glint_compiler)

# glint_truth: ray-traced ground truth (runtime/truth/CMakeLists.txt).
add_subdirectory(truth)

# glint_scene: scene files (runtime/scene, docs/scene.md).
add_subdirectory(scene)
