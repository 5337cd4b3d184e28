// The bathroom (docs/scene.md, "The bathroom scene"): the room's shell, its
// fittings and its ceiling light, laid out into a Builder. bathroom.glb has
// all of it; the composed scene's room (composed.hpp) has all but the basin
// and the tap, which it ships as separate products made from basin() and tap().
//
// Metres, +Y up, right-handed. The room is the box (-1.5, 0, -2)..(1.5, 2.6, 2).
#pragma once

#include "builder.hpp"

namespace glint::scenegen {

// The basin, its pedestal's foot at the origin, about the y axis.
Part basin();
// The tap, its foot at the origin (on the basin's rim in the room).
Part tap();

// The room's nodes, materials and light into `b` (groups "room" and
// "fittings", then the light "ceiling_light"); with_basin_and_tap adds the
// basin node (material "ceramic") and the tap as its child.
void add_bathroom(Builder& b, bool with_basin_and_tap);

}  // namespace glint::scenegen
