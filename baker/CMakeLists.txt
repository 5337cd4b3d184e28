# glint_baker: environment maps → gloss-blurred cube mip chains (docs/method.md §4).
add_library(glint_baker STATIC
  src/source.cpp
  src/synthetic.cpp
  src/cube_io.cpp
  src/lobe.cpp
  src/pyramid.cpp
  src/filter.cpp
  src/filter_exact.cpp
  src/filter_cone.cpp
  src/filter_fast.cpp
  src/filter_importance.cpp
  src/filter_fit.cpp
  src/report_sweep.cpp
  src/metrics.cpp
  src/end_to_end.cpp
  src/report.cpp)
glint_target_defaults(glint_baker)
target_include_directories(glint_baker PUBLIC include)
target_link_libraries(glint_baker PUBLIC glint_cubemap glint_base PRIVATE glint_image fmt::fmt)
# 8-lane vectors pass between the AVX2 tap loop and its helpers; GCC warns
# that such code would change the ABI without AVX, which cannot happen there.
set_source_files_properties(src/filter_fast.cpp PROPERTIES COMPILE_OPTIONS -Wno-psabi)

# glint_baker_vulkan: the `vulkan` method (importance sampling in a compute
# shader), apart from the baker so that the baker links no GPU code; its
# users set FilterOptions::vulkan to bake::filter_vulkan.
add_subdirectory(vulkan)
