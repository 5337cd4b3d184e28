#include "composed.hpp"

#include <array>

#include "bathroom.hpp"
#include "builder.hpp"
#include "png.hpp"
#include "textures.hpp"

namespace glint::scenegen {
namespace {

// --- The cabinet (centimetres) -------------------------------------------------
//
// The carcass is 41 cm deep; the doors stand 2 mm proud of its front (no
// shared plane to z-fight) and the handles' bars reach z = 45, so the whole
// cabinet is 60 × 50 × 45.
constexpr float kBodyFront = 41.0f, kDoorBack = 41.2f, kDoorFront = 43.0f, kBarZ = 44.4f, kBarRadius = 0.6f;

Part carcass() {
  Part p;
  p.box_outside({-30, 0, 0}, {30, 50, kBodyFront});
  return p;
}

// A door panel from x0 to x1, with unit UVs on each face (the grain once).
Part door(float x0, float x1) {
  Part p;
  p.panel({x0, 0.5f, kDoorBack}, {x1, 49.5f, kDoorFront});
  return p;
}

// A vertical bar handle at x on two posts; the posts start inside the door
// and end inside the bar.
Part handle(float x) {
  Part p;
  p.cylinder({x, 34, kBarZ}, {x, 46, kBarZ}, kBarRadius, 16);
  for (float y : {35.0f, 45.0f}) p.cylinder({x, y, kDoorFront - 0.2f}, {x, y, kBarZ}, 0.4f, 12);
  return p;
}

Pbr pbr(std::array<double, 4> base_color, double metallic, double roughness) {
  Pbr p;
  p.base_color = base_color;
  p.metallic = metallic;
  p.roughness = roughness;
  return p;
}

std::string cabinet_glb() {
  Builder b("cabinet");
  const int grain_px = 64;
  const int grain = b.png_texture("oak_grain", encode_png_rgb8(grain_px, grain_px, wood_grain(grain_px)));
  Pbr oak_pbr = pbr({1.0, 1.0, 1.0, 1.0}, 0.0, 0.7), handle_pbr = pbr({0.9, 0.9, 0.9, 1.0}, 1.0, 0.15);
  oak_pbr.base_color_texture = grain;
  handle_pbr.emissive = std::array<double, 3>{0.0, 0.0, 0.0};
  const int lacquer = b.material("lacquer", pbr({0.10, 0.25, 0.60, 1.0}, 0.0, 0.4));
  const int oak = b.material("oak", oak_pbr);
  const int metal = b.material("handle", handle_pbr);
  b.node(-1, "body", carcass(), lacquer);
  b.node(-1, "door_left", door(-29.8f, -0.2f), oak);
  b.node(-1, "door_right", door(0.2f, 29.8f), oak);
  b.node(-1, "handle_left", handle(-4.0f), metal);
  b.node(-1, "handle_right", handle(4.0f), metal);
  return b.write_glb();
}

// --- The room and the other products ---------------------------------------------

std::string room_glb() {
  Builder b("room");
  add_bathroom(b, false);
  return b.write_glb();
}

std::string basin_glb() {
  Builder b("basin");
  const int ceramic = b.material("ceramic");
  b.node(-1, "bowl", basin(), ceramic);
  return b.write_glb();
}

Builder::Gltf tap_gltf() {
  Builder b("tap", 1000.0f);  // the metre tap, written in millimetres
  const int chrome = b.material("chrome");
  b.node(-1, "spout", tap(), chrome);
  return b.write_gltf("tap.bin");
}

}  // namespace

bool composed_files(std::vector<GeneratedFile>& files, std::string& error) {
  const Builder::Gltf tap = tap_gltf();
  const std::vector<GeneratedFile> made = {{"composed/room.glb", room_glb()},
                                           {"composed/basin.glb", basin_glb()},
                                           {"composed/tap.gltf", tap.json},
                                           {"composed/tap.bin", tap.bin},
                                           {"composed/cabinet.glb", cabinet_glb()}};
  for (const auto& f : made)
    if (f.bytes.empty()) {
      error = "cannot encode " + f.name;
      return false;
    }
  files.insert(files.end(), made.begin(), made.end());
  return true;
}

}  // namespace glint::scenegen
