// The whole scene path on mutated scene JSON and a mutated .glb together:
// load_scene (the glTF reader, its nesting scan and confined references,
// the node walk, material bindings), resolve_scene (every draw's material,
// lights, probe, textures and features) and the build planner (variant
// keys, probe face sizes, level masks, views).
// The input is the scene JSON, a NUL byte, then the .glb's bytes; without a
// NUL, the fixed one-triangle scene_parts/scene.glb is the geometry. The
// material file and texture are the fixed parts beside them.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "glint/probes/scene_setup.hpp"
#include "glint/scene/scene.hpp"
#include "glint/scene_build/plan.hpp"

namespace fs = std::filesystem;

#ifndef GLINT_FUZZ_SCENE_PARTS
#error "GLINT_FUZZ_SCENE_PARTS names the folder of the scene parts"
#endif

namespace {

void write(const fs::path& p, const uint8_t* data, size_t size) {
  std::FILE* f = std::fopen(p.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const fs::path dir = [] {
    std::string tmpl = (fs::temp_directory_path() / "glint-fuzz-scene-path-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) std::abort();
    for (const auto& e : fs::directory_iterator(GLINT_FUZZ_SCENE_PARTS))
      fs::copy_file(e.path(), fs::path(tmpl) / e.path().filename());
    fs::copy_file(fs::path(tmpl) / "scene.glb", fs::path(tmpl) / "fixed.glb");
    return fs::path(tmpl);
  }();
  const auto* nul = static_cast<const uint8_t*>(std::memchr(data, 0, size));
  const size_t json_size = nul ? size_t(nul - data) : size;
  write(dir / "in.scene.json", data, json_size);
  if (nul) write(dir / "scene.glb", nul + 1, size - json_size - 1);
  else fs::copy_file(dir / "fixed.glb", dir / "scene.glb", fs::copy_options::overwrite_existing);

  std::vector<std::string> errors;
  auto scene = glint::scene::load_scene(dir / "in.scene.json", errors);
  if (!scene) {
    if (errors.empty()) __builtin_trap();  // a refusal always says why
    return 0;
  }
  auto rs = glint::probes::resolve_scene(std::move(*scene), errors);
  if (!rs) {
    if (errors.empty()) __builtin_trap();
    return 0;
  }
  const glint::scene_build::BuildPlan plan = glint::scene_build::plan_build(*rs, {});
  // Every planned draw has a key among the package's, every probe a face.
  for (const auto& d : plan.draws)
    if (!plan.keys.count(d.key)) __builtin_trap();
  for (const auto& p : plan.probes)
    if (p.face_size < 1 || p.levels < 1 || p.baked.empty() || p.baked[0] != 0) __builtin_trap();
  return 0;
}
