# glint-scenegen: the deterministic generator of scenes/bathroom.glb and its
# textures (docs/scene.md). Regenerate with `glint-scenegen scenes`.
add_executable(glint-scenegen main.cpp builder.cpp png.cpp)
glint_target_defaults(glint-scenegen)
target_link_libraries(glint-scenegen PRIVATE glint_base TinyGLTF::TinyGLTF)  # write discipline (atomic_file.hpp)
