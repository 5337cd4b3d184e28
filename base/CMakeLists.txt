# glint_base: the floor every other library stands on (docs/architecture.md,
# "Layers"): feature axes and variant keys, content hashes, the gloss table,
# the uniform-block member table, the binding model and the target table, the
# package manifest's records, atomic output files, input files, the thread
# pool, the plain image type, diagnostics and depfiles. It depends on the
# standard library, nlohmann_json and GLM (both header-only) and nothing of
# glint's: xxHash is compiled in from its header, so the consumer library
# above it installs with nothing else.
add_library(glint_base STATIC
  src/features.cpp
  src/gltf_values.cpp
  src/suggest.cpp
  src/hash.cpp
  src/gloss.cpp
  src/block_members.cpp
  src/bindings.cpp
  src/targets.cpp
  src/manifest.cpp
  src/atomic_file.cpp
  src/files.cpp
  src/thread_pool.cpp
  src/diagnostics.cpp
  src/depfile.cpp
  src/names.cpp
  src/budget.cpp)
add_library(glint::base ALIAS glint_base)
glint_target_defaults(glint_base)
set_target_properties(glint_base PROPERTIES EXPORT_NAME base)
target_include_directories(glint_base PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(glint_base PUBLIC nlohmann_json::nlohmann_json glm::glm PRIVATE Threads::Threads)
