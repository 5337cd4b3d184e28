// The --layout option of the commands that bake a chain (bake, capture):
// which exponent each level holds (docs/baking.md "Layouts").
#pragma once

#include <string>

#include "glint/baker/lobe.hpp"

namespace glint::cli {

// "linear": `levels` levels (0: down to 1²); "texel" (anything else): at
// most `levels` (0: down to gloss 0).
bake::Layout choose_layout(const std::string& name, int size, int levels, const GlossMapping& gloss, bake::LobeKind lobe,
                           double texels = bake::kLayoutTexels);

inline constexpr const char* kLayoutHelp =
    "texel (default: level 1 as sharp as --texels texels per lobe allow, exponents falling in equal steps to gloss 0 "
    "on the 2x2 level) or linear "
    "(gloss linear in the level, down to 1x1: the original layout, and cmft's)";

}  // namespace glint::cli
