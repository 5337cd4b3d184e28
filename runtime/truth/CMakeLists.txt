# glint_truth: ray-traced ground truth for reflections (Embree 3 over
# world-space triangles, and Monte Carlo lobe integrals with their error).
# Debian 12's libembree-dev ships a CMake config (target `embree`, which
# finds TBB itself).
find_package(embree 3 REQUIRED CONFIG)
add_library(glint_truth STATIC src/raytracer.cpp src/brute_force.cpp src/lobe.cpp src/parallel.cpp)
glint_target_defaults(glint_truth)
target_include_directories(glint_truth PUBLIC include)
target_link_libraries(glint_truth PRIVATE embree glint_compiler)  # glint_compiler: parallel_for
