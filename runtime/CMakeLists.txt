# glint_cubemap: cube-map conventions and sampling (docs/method.md §4, §7).
add_library(glint_cubemap STATIC cubemap/src/cube.cpp cubemap/src/half_float.cpp cubemap/src/ktx2.cpp)
glint_target_defaults(glint_cubemap)
target_include_directories(glint_cubemap PUBLIC cubemap/include)
target_link_libraries(glint_cubemap PUBLIC glint_base glm::glm PRIVATE fmt::fmt)

# glint_package: the package consumer library (runtime/package): open a
# package, select variants, read modules, pack uniform blocks. It stands on
# the floor alone (glint_base: the manifest's records, keys, hashes), so it
# installs with nothing but nlohmann_json and GLM.
add_library(glint_package STATIC package/src/package.cpp package/src/block_writer.cpp package/src/material_block.cpp)
add_library(glint::package ALIAS glint_package)
glint_target_defaults(glint_package)
target_include_directories(glint_package PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/package/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(glint_package PUBLIC glint_base nlohmann_json::nlohmann_json)

# glint_reference: the independent double-precision CPU reference shading.
add_library(glint_reference STATIC reference/src/shading.cpp)
glint_target_defaults(glint_reference)
target_include_directories(glint_reference PUBLIC reference/include)
target_link_libraries(glint_reference PUBLIC glint_cubemap glint_base)

# glint_image: the one image-file interface. It links no image library: the
# codecs are in the glint_oiio module, dlopen'ed on first use, so a process
# that reads or writes no image never loads OpenImageIO (~260 libraries,
# ~0.9 s of dynamic loading; docs/architecture.md, "Image files").
add_library(glint_image STATIC image/src/image_file.cpp image/src/rgba_file.cpp image/src/header_claims.cpp)
glint_target_defaults(glint_image)
target_include_directories(glint_image PUBLIC image/include)
target_link_libraries(glint_image PUBLIC glint_base PRIVATE fmt::fmt ${CMAKE_DL_LIBS})

# The codec modules: libglint_oiio.so, the only target linked against
# OpenImageIO, and libglint_exr.so, OpenEXR alone (EXR reads and writes
# without OpenImageIO's start-up). They go beside the glint executable, where
# glint_image looks first; the build paths are the fallback for tests and
# benches in other build folders.
find_package(OpenEXR REQUIRED CONFIG)
add_library(glint_oiio MODULE image/src/oiio_module.cpp)
add_library(glint_exr MODULE image/src/exr_module.cpp)
foreach(_module glint_oiio glint_exr)
  glint_target_defaults(${_module})
  set_target_properties(${_module} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools/glint
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endforeach()
target_link_libraries(glint_oiio PRIVATE PkgConfig::OIIO)
target_link_libraries(glint_exr PRIVATE OpenEXR::OpenEXR OpenEXR::OpenEXRCore)
target_compile_definitions(glint_image PRIVATE GLINT_IMAGE_MODULE_BUILD_PATH="$<TARGET_FILE:glint_oiio>"
                                               GLINT_EXR_MODULE_BUILD_PATH="$<TARGET_FILE:glint_exr>")
# An installed glint finds the modules relative to its own path: bin/glint →
# lib/glint/ (GNUInstallDirs; cmake/GlintInstall.cmake).
file(RELATIVE_PATH _glint_module_dir_from_bin /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_LIBDIR}/glint)
target_compile_definitions(glint_image PRIVATE GLINT_IMAGE_MODULE_DIR_FROM_BINDIR="${_glint_module_dir_from_bin}")
# Whatever links glint_image gets the modules to load.
add_dependencies(glint_image glint_oiio glint_exr)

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
  vulkan/src/gltf.cpp
  vulkan/src/gltf_materials.cpp)
glint_target_defaults(glint_runtime)
target_include_directories(glint_runtime PUBLIC vulkan/include)
# Vulkan structs are initialised as `VkFoo info{VK_STRUCTURE_TYPE_FOO};`, the
# idiomatic zero-fill; -Wextra would flag every one of them.
target_compile_options(glint_runtime PRIVATE -Wno-missing-field-initializers)
target_link_libraries(glint_runtime PUBLIC glint_reference glint_compiler glint_package glint_base Vulkan::Vulkan fmt::fmt
                      nlohmann_json::nlohmann_json PRIVATE glint_image TinyGLTF::TinyGLTF draco::draco)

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
  probes/src/environment.cpp
  probes/src/scene_setup.cpp
  probes/src/variants.cpp
  probes/src/frame.cpp
  probes/src/capture.cpp
  probes/src/truth.cpp
  probes/src/report_run.cpp
  probes/src/report.cpp)
glint_target_defaults(glint_probes)
target_include_directories(glint_probes PUBLIC probes/include)
target_link_libraries(glint_probes PUBLIC glint_scene glint_truth glint_runtime glint_baker glint_compiler PRIVATE glint_image)

# glint_truth: ray-traced ground truth (runtime/truth/CMakeLists.txt).
add_subdirectory(truth)

# glint_scene: scene files (runtime/scene, docs/scene.md).
add_subdirectory(scene)

# glint_scene_build: the scene build (runtime/scene_build/CMakeLists.txt).
add_subdirectory(scene_build)
