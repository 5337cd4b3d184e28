// Pre-downsampled source pyramids for the fast filters. Level p of a pyramid
// over an S² cube has max(1, S >> p)² faces; each of its texels covers the
// level-0 texels whose index maps onto it (i·m/S), so sizes need not be
// powers of two.
#pragma once

#include "glint/cubemap/cube.hpp"

namespace glint::bake {

// Solid-angle-weighted box averages of level 0, every level down to 1²: the
// mip-filtered source that importance sampling reads with trilinear lookups
// (GPU Gems 3, ch. 20). Level 0 is a copy of `level0`.
cube::Chain box_pyramid(const cube::Level& level0);

}  // namespace glint::bake
