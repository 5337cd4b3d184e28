# glint_baker: lat-long HDR → gloss-blurred cube mip chains (method.md §4).
add_library(glint_baker STATIC src/baker.cpp)
glint_target_defaults(glint_baker)
target_include_directories(glint_baker PUBLIC include)
target_link_libraries(glint_baker PUBLIC glint_cubemap PRIVATE glint_compiler PkgConfig::OIIO fmt::fmt)
