#include "bathroom.hpp"

#include <cmath>

namespace glint::scenegen {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kTile = 0.15f;  // tile edge (m): tile UVs are metres / kTile

// --- Room ------------------------------------------------------------------

// A wall of the room with an optional rectangular hole (for the mirror,
// which lies exactly in the wall's plane and so must not overlap it).
Part wall_back() {  // z = -2, facing +z; hole where the mirror is
  Part p;
  const float x0 = -1.5f, x1 = 1.5f, y0 = 0.0f, y1 = 2.6f, hx0 = -0.45f, hx1 = 0.45f, hy0 = 1.1f, hy1 = 1.9f;
  const glm::vec3 n(0, 0, 1);
  auto rect = [&](float a0, float b0, float a1, float b1) {
    p.quad({a0, b0, -2}, {a1, b0, -2}, {a1, b1, -2}, {a0, b1, -2}, n, kTile, Uv::xy);
  };
  rect(x0, y0, x1, hy0);   // below the hole
  rect(x0, hy1, x1, y1);   // above
  rect(x0, hy0, hx0, hy1); // left of it
  rect(hx1, hy0, x1, hy1); // right of it
  return p;
}

Part floor_part() {
  Part p;
  p.quad({-1.5f, 0, 2}, {1.5f, 0, 2}, {1.5f, 0, -2}, {-1.5f, 0, -2}, {0, 1, 0}, kTile, Uv::xz);
  return p;
}
Part ceiling() {
  Part p;
  p.quad({-1.5f, 2.6f, -2}, {1.5f, 2.6f, -2}, {1.5f, 2.6f, 2}, {-1.5f, 2.6f, 2}, {0, -1, 0}, 1.0f, Uv::xz);
  return p;
}
Part wall_left() {  // x = -1.5, facing +x
  Part p;
  p.quad({-1.5f, 0, 2}, {-1.5f, 0, -2}, {-1.5f, 2.6f, -2}, {-1.5f, 2.6f, 2}, {1, 0, 0}, kTile, Uv::zy);
  return p;
}
Part wall_right() {  // x = +1.5, facing -x
  Part p;
  p.quad({1.5f, 0, -2}, {1.5f, 0, 2}, {1.5f, 2.6f, 2}, {1.5f, 2.6f, -2}, {-1, 0, 0}, 1.0f, Uv::zy);
  return p;
}
Part wall_front() {  // z = +2, facing -z
  Part p;
  p.quad({1.5f, 0, 2}, {-1.5f, 0, 2}, {-1.5f, 2.6f, 2}, {1.5f, 2.6f, 2}, {0, 0, -1}, kTile, Uv::xy);
  return p;
}

// --- Fittings (object space; their nodes place them) ------------------------

// The mirror: a quad in its node's z = 0 plane, facing +z; the node puts it
// at z = -2 exactly, in the back wall's plane.
Part mirror() {
  Part p;
  p.quad({-0.45f, -0.4f, 0}, {0.45f, -0.4f, 0}, {0.45f, 0.4f, 0}, {-0.45f, 0.4f, 0}, {0, 0, 1}, 0.0f, Uv::unit);
  return p;
}

// Bathtub: an open box with a cavity, against the left wall; flat faces.
Part bathtub() {
  Part p;
  const float x0 = -0.35f, x1 = 0.35f, z0 = -0.85f, z1 = 0.85f, h = 0.55f, rim = 0.07f, bottom = 0.08f;
  p.box_outside({x0, 0, z0}, {x1, h, z1});
  p.box_inside({x0 + rim, bottom, z0 + rim}, {x1 - rim, h, z1 - rim});
  p.frame_top({x0, h, z0}, {x1, h, z1}, rim);
  return p;
}

// Towel rail: two bars along the node's x axis with brackets to the wall
// (the wall is at the node's z = 0, the bars stand off towards +z).
Part towel_rail() {
  Part p;
  for (float y : {0.0f, 0.2f}) p.cylinder({-0.4f, y, 0.08f}, {0.4f, y, 0.08f}, 0.012f, 20);
  for (float x : {-0.4f, 0.4f}) p.cylinder({x, -0.03f, 0.0f}, {x, -0.03f, 0.095f}, 0.01f, 16);
  for (float x : {-0.4f, 0.4f}) p.cylinder({x, -0.03f, 0.08f}, {x, 0.23f, 0.08f}, 0.012f, 20);
  return p;
}

// Brushed-steel panel: 0.8 m square, 4 mm off the right wall, facing -x.
Part steel_panel() {
  Part p;
  const float x = 1.5f - 0.004f;
  p.quad({x, 0.9f, 0.8f}, {x, 0.9f, 1.6f}, {x, 1.7f, 1.6f}, {x, 1.7f, 0.8f}, {-1, 0, 0}, 0.0f, Uv::unit);
  return p;
}

Part lamp_bar() {  // above the mirror, against the back wall
  Part p;
  p.box_outside({-0.3f, 1.98f, -2.0f}, {0.3f, 2.04f, -1.93f});
  return p;
}

Part ceiling_lamp() {
  Part p;
  p.sphere({0, 0, 0}, 0.1f, 24, 12);
  return p;
}

}  // namespace

// --- The products (their own files in the composed scene) -------------------

// Basin: a pedestal and a bowl, surfaces of revolution about the node's y axis.
Part basin() {
  Part p;
  // (radius, height) profiles from bottom to top, outside then over the rim
  // and down the inside: smooth normals from the profile's tangents.
  p.lathe({{0.13f, 0.0f}, {0.10f, 0.03f}, {0.08f, 0.12f}, {0.07f, 0.40f}, {0.07f, 0.62f}}, 32);  // pedestal
  p.lathe({{0.0f, 0.60f},
           {0.10f, 0.62f},
           {0.18f, 0.67f},
           {0.23f, 0.74f},
           {0.26f, 0.82f},
           {0.27f, 0.86f},
           {0.25f, 0.875f},
           {0.235f, 0.86f},
           {0.22f, 0.80f},
           {0.17f, 0.74f},
           {0.09f, 0.705f},
           {0.0f, 0.70f}},
          48);
  return p;
}

// Tap: a vertical spout standing on the basin's rim and a horizontal arm
// reaching over the bowl (towards +z), both capped cylinders.
Part tap() {
  Part p;
  p.cylinder({0, 0, 0}, {0, 0.15f, 0}, 0.016f, 24);
  p.cylinder({0, 0.13f, -0.01f}, {0, 0.13f, 0.15f}, 0.012f, 24);
  p.cylinder({0, 0.17f, 0}, {0, 0.15f, 0}, 0.03f, 24);  // handle disc on top
  return p;
}

// --- Layout -------------------------------------------------------------------

void add_bathroom(Builder& b, bool with_basin_and_tap) {
  const int tile = b.material("tile"), plaster = b.material("plaster"), mirror_m = b.material("mirror"),
            chrome = b.material("chrome"), steel = b.material("steel"), enamel = b.material("enamel");
  const int ceramic = with_basin_and_tap ? b.material("ceramic") : -1;
  const int lamp = b.material("lamp");

  const int room = b.group("room");
  b.node(room, "floor", floor_part(), tile);
  b.node(room, "ceiling", ceiling(), plaster);
  b.node(room, "wall_back", wall_back(), tile);
  b.node(room, "wall_left", wall_left(), tile);
  b.node(room, "wall_right", wall_right(), plaster);
  b.node(room, "wall_front", wall_front(), tile);

  const int fittings = b.group("fittings");
  b.node(fittings, "mirror", mirror(), mirror_m, {0.0, 1.5, -2.0});
  if (with_basin_and_tap) {
    const int basin_node = b.node(fittings, "basin", basin(), ceramic, {0.0, 0.0, -1.72});
    // The tap stands on the basin's rim at its back; a child of the basin, so
    // the hierarchy composes (basin translation + tap translation).
    b.node(basin_node, "tap", tap(), chrome, {0.0, 0.87, -0.245});
  }
  b.node(fittings, "bathtub", bathtub(), enamel, {-1.15, 0.0, 1.05});
  // The rail is modelled along x against a wall at z = 0; a quarter turn
  // about y (-90 degrees) puts it along z on the right wall x = 1.5.
  const double s = std::sin(-kPi / 4), c = std::cos(-kPi / 4);
  b.node(fittings, "towel_rail", towel_rail(), chrome, {1.5, 1.1, -0.6}, {0.0, s, 0.0, c});
  b.node(fittings, "steel_panel", steel_panel(), steel);
  b.node(fittings, "lamp", lamp_bar(), lamp);
  b.node(fittings, "ceiling_lamp", ceiling_lamp(), lamp, {0.0, 2.45, 0.0});

  // One KHR_lights_punctual point light under the ceiling lamp; the scene
  // file lists the others.
  b.point_light("ceiling_light", {1.0, 0.97, 0.92}, 0.45, {0.0, 2.3, 0.0});
}

}  // namespace glint::scenegen
