# glint_scene: scene files (docs/scene.md): .glb geometry with node transforms,
# material bindings checked by the compiler front end, lights, probes, views
# and textures.
add_library(glint_scene STATIC
  src/json_fields.cpp
  src/bindings.cpp
  src/composition.cpp
  src/geometry.cpp
  src/loader_bindings.cpp
  src/loader_sections.cpp
  src/materials.cpp
  src/textures.cpp
  src/scene.cpp)
glint_target_defaults(glint_scene)
target_include_directories(glint_scene PUBLIC include)
target_link_libraries(glint_scene PUBLIC glint_runtime glint_cubemap glint_compiler glint_baker nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt glint_image)
