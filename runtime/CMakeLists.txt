# glint_cubemap: cube-map conventions and sampling (method.md §4, §7).
add_library(glint_cubemap STATIC cubemap/src/cube.cpp)
glint_target_defaults(glint_cubemap)
target_include_directories(glint_cubemap PUBLIC cubemap/include)

# glint_reference: the independent double-precision CPU reference shading.
add_library(glint_reference STATIC reference/src/shading.cpp)
glint_target_defaults(glint_reference)
target_include_directories(glint_reference PUBLIC reference/include)
target_link_libraries(glint_reference PUBLIC glint_cubemap glint_compiler)
