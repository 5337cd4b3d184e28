// Cube-map baker (docs/method.md §4, §7): environment sources → cube level
// 0 (area-integrated, never nearest) → gloss-blurred mip chain. See
// source.hpp (inputs), lobe.hpp (the blur lobes), filter.hpp (the methods),
// pyramid.hpp (downsampled sources) and docs/baking.md.
#pragma once

#include "glint/baker/filter.hpp"
#include "glint/baker/lobe.hpp"
#include "glint/baker/pyramid.hpp"
#include "glint/baker/source.hpp"
