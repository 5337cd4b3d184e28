// The generated textures: 8-bit sRGB RGB pixels, row 0 (the top row) first,
// for encode_png_rgb8 (png.hpp). All deterministic (fixed LCGs, no clock).
#pragma once

#include <cstdint>
#include <vector>

namespace glint::scenegen {

// One glazed tile, grout on its border (scenes/tile_albedo.png).
std::vector<uint8_t> tile_albedo(int size);
// Brushed streaks along u (scenes/steel_brush.png).
std::vector<uint8_t> steel_brush(int size);
// Warm oak grain running along v (the cabinet's doors, composed/cabinet.glb).
std::vector<uint8_t> wood_grain(int size);

}  // namespace glint::scenegen
