// glint-scenegen: writes the bathroom scene's geometry (scenes/bathroom.glb)
// and its generated textures, and the parts of the composed bathroom (a room
// plus separate product files, composed.hpp), deterministically, so the
// committed files can be reproduced byte for byte (docs/scene.md, "The
// bathroom scene").
//
//   glint-scenegen OUT_DIR     writes OUT_DIR/bathroom.glb, tile_albedo.png,
//                              steel_brush.png, and OUT_DIR/composed/room.glb,
//                              basin.glb, tap.gltf, tap.bin, cabinet.glb
//
// All of them are one output set (glint's write discipline): all or none.
// Metres, +Y up, right-handed (the products: their own units, composed.hpp).
// The room is the box (-1.5, 0, -2)..(1.5, 2.6, 2).
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "bathroom.hpp"
#include "builder.hpp"
#include "composed.hpp"
#include "glint/base/atomic_file.hpp"
#include "png.hpp"
#include "textures.hpp"

namespace {

using namespace glint::scenegen;

// bathroom.glb and its textures.
bool bathroom_files(std::vector<GeneratedFile>& files, std::string& error) {
  Builder b;
  add_bathroom(b, true);
  const std::string glb = b.write_glb();
  if (glb.empty()) {
    error = "cannot encode bathroom.glb";
    return false;
  }
  const int tile_px = 32, brush_px = 64;
  files.push_back({"bathroom.glb", glb});
  files.push_back({"tile_albedo.png", encode_png_rgb8(tile_px, tile_px, tile_albedo(tile_px))});
  files.push_back({"steel_brush.png", encode_png_rgb8(brush_px, brush_px, steel_brush(brush_px))});
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr,
                 "usage: glint-scenegen OUT_DIR\n"
                 "  writes OUT_DIR/bathroom.glb, tile_albedo.png, steel_brush.png and\n"
                 "  OUT_DIR/composed/room.glb, basin.glb, tap.gltf, tap.bin, cabinet.glb\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::vector<GeneratedFile> files;
  std::string error;
  if (!bathroom_files(files, error) || !composed_files(files, error)) {
    std::fprintf(stderr, "glint-scenegen: %s\n", error.c_str());
    return 1;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir / "composed", ec);
  if (ec) {
    std::fprintf(stderr, "glint-scenegen: cannot create %s: %s\n", (dir / "composed").string().c_str(),
                 ec.message().c_str());
    return 1;
  }
  // The scenes and their textures as one set (glint's write discipline): all or none.
  glint::OutputSet out;
  for (const auto& f : files)
    if (!out.add(dir / f.name, f.bytes, error)) {
      std::fprintf(stderr, "glint-scenegen: %s\n", error.c_str());
      return 1;
    }
  if (!out.commit(error)) {
    std::fprintf(stderr, "glint-scenegen: %s\n", error.c_str());
    return 1;
  }
  return 0;
}
