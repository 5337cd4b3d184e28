# glint_truth: ray-traced ground truth for reflections (Embree 3 over
# world-space triangles, and Monte Carlo lobe integrals with their error).
# Debian 12's libembree-dev ships a CMake config (target `embree`, which
# finds TBB itself). Embree is dlopen'ed by its soname on the first
# RayTracer (src/embree_api.hpp), not linked: only its headers and soname
# are taken from the target.
find_package(embree 3 REQUIRED CONFIG)
add_library(glint_truth STATIC src/raytracer.cpp src/embree_api.cpp src/brute_force.cpp src/lobe.cpp src/parallel.cpp)
glint_target_defaults(glint_truth)
target_include_directories(glint_truth PUBLIC include)
target_include_directories(glint_truth SYSTEM PRIVATE $<TARGET_PROPERTY:embree,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(glint_truth PRIVATE GLINT_EMBREE_SONAME="$<TARGET_SONAME_FILE_NAME:embree>")
target_link_libraries(glint_truth PUBLIC glint_base PRIVATE ${CMAKE_DL_LIBS})
