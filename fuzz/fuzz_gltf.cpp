// glTF loader: read_gltf on a temporary .glb (tinygltf for plain files,
// libdraco for Draco-compressed ones). Whatever it accepts must be
// internally consistent: every index inside its primitive's vertices.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "glint/runtime/gltf.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const fs::path path = [] {
    std::string tmpl = (fs::temp_directory_path() / "glint-fuzz-gltf-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) std::abort();
    return fs::path(tmpl) / "in.glb";
  }();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);

  glint::vk::GlbModel model;
  std::string error;
  if (!glint::vk::read_gltf(path, model, error)) return 0;
  for (const auto& mesh : model.meshes)
    for (const auto& prim : mesh)
      for (uint32_t i : prim.mesh.indices)
        if (i >= prim.mesh.positions.size()) __builtin_trap();
  return 0;
}
