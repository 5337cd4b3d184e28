# glint-scenegen: the deterministic generator of scenes/bathroom.glb, its
# textures and the composed bathroom's room and products in scenes/composed/
# (docs/scene.md). Regenerate with `glint-scenegen scenes`.
add_executable(glint-scenegen main.cpp bathroom.cpp builder.cpp composed.cpp png.cpp textures.cpp)
glint_target_defaults(glint-scenegen)
target_link_libraries(glint-scenegen PRIVATE glint_base TinyGLTF::TinyGLTF)  # write discipline (atomic_file.hpp)
