// Error of a baked mip chain against its reference (the `exact` method, or
// exact values of a texel subset where a full exact chain is unaffordable):
// the numbers `glint bake --report` sets against run time. Colour error is
// the Euclidean norm of the RGB difference; alpha is ignored. All sums are
// in double precision.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/baker/filter.hpp"
#include "glint/cubemap/cube.hpp"

namespace glint::bake {

// Over the compared texels, with |·| the RGB Euclidean norm:
//   rel_rmse = sqrt(Σ|got − ref|²) / sqrt(Σ|ref|²)
//   max_rel  = max |got − ref| / (|ref| + floor),  floor = 1e-3 · rms|ref|
// The floor keeps a black texel beside bright ones from turning a tiny
// absolute error into an unbounded relative one: errors below a thousandth
// of the level's typical brightness stay small. With an all-black reference
// both are 0 when `got` matches and +inf otherwise; a NaN in `got` gives NaN.
struct ErrorStats {
  double rel_rmse = 0, max_rel = 0;
  size_t texels = 0;  // texels compared
};

// Every texel of two levels; throws std::invalid_argument unless both have
// the same face size (and faces of size² texels).
ErrorStats compare_level(const cube::Level& got, const cube::Level& ref);

// The texels of `where` on `level` (entries of other levels are skipped)
// against their reference values `ref` (ref[k] belongs to where[k], as
// exact_texels returns them). Throws std::invalid_argument when the lengths
// differ or an entry of `level` lies outside `got`.
ErrorStats compare_texels(const cube::Chain& got, const std::vector<TexelRef>& where,
                          const std::vector<glm::dvec3>& ref, int level);

// Overall error of a chain from its per-level errors: rel_rmse is the root
// of the mean of the per-level rel_rmse² (each level weighs the same
// whatever its texel count, since each is a gloss a material can pick; a
// texel-weighted RMSE would be almost all level 0), max_rel the largest
// per-level max_rel, texels the total. Entries with texels == 0 (levels not
// compared) are left out; a compared level 0 (the mirror gloss, which the
// filters copy) counts like the others.
ErrorStats combine(const std::vector<ErrorStats>& per_level);

// A deterministic subset of the texels of a chain with `size`² level-0
// faces and `levels` levels, for exact_texels: on each level
// min(per_level, 6·s²) texels (s the level's face size). Each face's four
// corner texels and the texels at its four edge midpoints (both texels of
// an even edge's middle pair), where seam handling goes wrong, come first:
// corners, then midpoints, in case per_level cannot hold them all. The rest
// are spread uniformly at random with a generator of our own (the same
// subset on every platform for the same seed). Sorted by (level, face, j, i)
// — memory order — without duplicates.
std::vector<TexelRef> reference_subset(int size, int levels, int per_level, uint64_t seed);

}  // namespace glint::bake
