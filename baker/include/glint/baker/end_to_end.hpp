// A chain judged end to end, as the shader sees it (docs/method.md, "How a
// chain is judged"): at directions R and gloss g, the chain's seamless
// trilinear lookup at the level the shader computes, against the exact
// convolution of the *source map* (not of level 0) at R with g's exponent.
// Beside each result, the floor of the layout: the same lookups into an
// exactly computed chain of the same face size and level count, which is
// what the format loses whatever the baker does. Texel tables (metrics.hpp)
// stay as diagnostics.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/baker/filter.hpp"
#include "glint/baker/source.hpp"
#include "glint/cubemap/cube.hpp"

namespace glint::bake {

// One lookup a material makes: direction R (unit) and gloss g in [0, 1).
struct Lookup {
  glm::dvec3 direction{0.0, 0.0, -1.0};
  double gloss = 0.0;
};

// The two direction sets: uniform over the sphere, and within `peak_degrees`
// of one of the map's `peak_texels` brightest texels (by luminance); gloss
// uniform in [0, 1). Deterministic for a seed, on every platform.
struct LookupSets {
  std::vector<Lookup> uniform, near_peak;
};
LookupSets make_lookups(const LatLong& source, size_t per_set, uint64_t seed, double peak_degrees = 3.0,
                        size_t peak_texels = 16);

// The exponent gloss g means (o.gloss); +inf at g ≥ 1, where the judge reads the mirror.
double gloss_exponent(double gloss, const FilterOptions& o);

// The exact convolution of the source at R with the normalised, solid-angle-
// weighted lobe of exponent n (the mirror: the source's bilinear value at R).
// The lobe is cut where its weight falls below 1e-7 of its peak, and only the
// rows and columns of the map inside that cone are summed.
glm::dvec3 convolve_source(const LatLong& source, const glm::dvec3& direction, const Lobe& lobe);
// convolve_source over `source` as FilterOptions::source_convolution (fit's
// sharp targets) takes it; the map must outlive the options.
decltype(FilterOptions::source_convolution) source_convolution_of(const LatLong& source);
// The same over every texel of the map with no cut-off: the brute-force
// reference the tests hold convolve_source to.
glm::dvec3 convolve_source_brute(const LatLong& source, const glm::dvec3& direction, const Lobe& lobe);
// convolve_source for every lookup, on o.threads workers.
std::vector<glm::dvec3> exact_lookups(const LatLong& source, const std::vector<Lookup>& lookups,
                                      const FilterOptions& o);

// The floor's chain: level 0 the source's footprint average (latlong_to_cube)
// and every texel of level ℓ ≥ 1 the exact convolution of the source at the
// texel's centre with level ℓ's lobe.
cube::Chain exact_center_chain(const LatLong& source, int size, int levels, const FilterOptions& o);

// The gloss bands results are reported in: [0, .25), [.25, .5), [.5, .75),
// [.75, .9), [.9, 1).
inline constexpr std::array<double, 6> kGlossBandEdges = {0.0, 0.25, 0.5, 0.75, 0.9, 1.0};
inline constexpr size_t kGlossBands = kGlossBandEdges.size() - 1;
size_t gloss_band(double gloss);

// Per band, with |·| the RGB norm: rel_rmse = sqrt(Σ|got − ref|²)/sqrt(Σ|ref|²)
// and p99 the 99th percentile of |got − ref| / (|ref| + 1e-3·rms|ref|).
struct BandError {
  size_t lookups = 0;
  double rel_rmse = 0.0, p99 = 0.0;
};
using BandErrors = std::array<BandError, kGlossBands>;

// The lookups of `chain` (layout.level, sample_trilinear) against `truth`
// (truth[k] belongs to lookups[k]).
BandErrors judge_chain(const cube::Chain& chain, const std::vector<Lookup>& lookups,
                       const std::vector<glm::dvec3>& truth, const Layout& layout);

// A chain and its layout's floor over both direction sets.
struct EndToEnd {
  BandErrors uniform, near_peak;              // the chain
  BandErrors floor_uniform, floor_near_peak;  // the exact chain of its layout
};
EndToEnd judge_end_to_end(const cube::Chain& chain, const LatLong& source, const LookupSets& lookups,
                          const FilterOptions& o);

// judge_end_to_end in parts, for callers that judge many chains of one map
// (the bake report): the truth depends only on the source and the lookups,
// the floor only on the source, the face size and the layout, so each is
// computed once and reused for every chain.
struct LookupTruth {
  LookupSets lookups;
  std::vector<glm::dvec3> uniform, near_peak;  // exact_lookups of each set
};
LookupTruth lookup_truth(const LatLong& source, LookupSets lookups, const FilterOptions& o);

struct LayoutFloor {
  Layout layout;
  cube::Chain chain;  // exact_center_chain of the layout's level count
  BandErrors uniform, near_peak;
};
// o.layout, or the linear layout of max_levels(size), names the layout.
LayoutFloor layout_floor(const LatLong& source, const LookupTruth& truth, int size, const FilterOptions& o);

// `chain` (of the floor's size and layout) against the truth, with the floor beside it.
EndToEnd judge_against(const cube::Chain& chain, const LookupTruth& truth, const LayoutFloor& floor);

}  // namespace glint::bake
