// Scene loader: load_scene on a temporary scene file beside fixed parts (a
// one-triangle scene.glb, a material file m.glint and a 2x2 texture t.png,
// copied from the seed corpus's parts/ folder at start-up), so the fuzzer
// works on the JSON and its cross-checks, not on reading files.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "glint/scene/scene.hpp"

namespace fs = std::filesystem;

#ifndef GLINT_FUZZ_SCENE_PARTS
#error "GLINT_FUZZ_SCENE_PARTS names the folder of the scene parts"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const fs::path path = [] {
    std::string tmpl = (fs::temp_directory_path() / "glint-fuzz-scene-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) std::abort();
    for (const auto& e : fs::directory_iterator(GLINT_FUZZ_SCENE_PARTS))
      fs::copy_file(e.path(), fs::path(tmpl) / e.path().filename());
    return fs::path(tmpl) / "in.scene.json";
  }();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);

  std::vector<std::string> errors;
  const auto scene = glint::scene::load_scene(path, errors);
  if (!scene && errors.empty()) __builtin_trap();  // a refusal always says why
  return 0;
}
