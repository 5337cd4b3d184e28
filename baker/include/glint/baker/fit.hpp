// The `fit` method's least-squares problem (docs/baking.md "fit"): texels
// chosen so that the shader's lookups, not the texels themselves, match the
// convolution. Centre values and footprint averages are samples of the
// convolution; a bilinear lookup between them is not the convolution between
// them. The fit takes as unknowns x every texel of levels 1..L−1 and
// minimises
//   Σ_s w_s |trilinear(x, lod_s, d_s) − y_s|²
// over samples s at lods spread over the range the shader reaches from level
// 1 on (so the blends between levels are fitted too, not only the levels), and directions
// on a sub-grid of each lod's finer level and near level 0's brightest texels
// (where the lights' own lobes are), y_s the convolution at d_s with
// the exponent the shader's lod means, w_s the sample's share of solid angle
// and gloss. The lookup is cube::bilinear_taps / trilinear_levels, the one
// definition the renderer samples with. Solved by CGLS from the centre
// values, with texels that go negative clamped to 0 and held there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/baker/filter.hpp"
#include "glint/cubemap/cube.hpp"

namespace glint::bake {

// One term of the fit's sum.
struct FitSample {
  glm::dvec3 direction{0.0, 0.0, -1.0};
  double lod = 0.0;     // the fractional level the shader samples
  double weight = 0.0;  // solid angle × gloss interval this sample stands for
  glm::dvec3 target{0.0};
  bool near_peak = false;  // one of the directions near the brightest texels
};

// Lod steps per level (FilterOptions::quality for fit); 1 fits each level on
// its own at its own lod.
inline constexpr double kFitDefaultSteps = 4.0;
// Sample directions per texel edge of the finer level of each lod.
inline constexpr int kFitSubgrid = 2;
// Lobes narrower than this many level-0 texels take their targets from
// FilterOptions::source_convolution where it is set.
inline constexpr double kFitSourceTexels = 4.0;
// Besides a sub-grid over the sphere, each lod has directions near level 0's
// brightest texels (by luminance), where lookups see a light's own lobe: the
// fit counts the error there, relative to the centre values', kFitPeakShare
// times as much as the error over the sphere (the end-to-end judge has a
// near-peak set beside its uniform one). Per lod, kFitPeakDirections
// directions, spread over the kFitPeakTexels brightest texels, uniformly
// within kFitPeakDegrees of each.
inline constexpr int kFitPeakTexels = 16;
inline constexpr int kFitPeakDirections = 512;
inline constexpr double kFitPeakDegrees = 3.0;
inline constexpr double kFitPeakShare = 0.5;
// Wider lobes (and all, without a source) read `fast`'s centroid pyramid at
// texels of at most 1/kFitPyramidQuality of the lobe's width.
inline constexpr double kFitPyramidQuality = 2.0;

// The convolution the fit aims at, at each query's direction with its lobe
// (the rules above), on o.threads workers.
std::vector<glm::dvec3> fit_targets(const cube::Level& level0, const std::vector<glm::dvec3>& directions,
                                    const std::vector<Lobe>& lobes, const FilterOptions& o);

// The samples of a `levels` chain from level0 under o (layout, lobe, quality:
// lod steps per level), targets on o.threads workers (fit_targets). Lods
// j/steps from 1 up to the lod of gloss 0: the blends of the mirror (level
// 0, the input) with level 1 are not fitted. The sub-grid samples of every
// lod come first, then the near-peak ones (deterministic: a fixed seed).
std::vector<FitSample> fit_samples(const cube::Level& level0, int levels, const FilterOptions& o);

// The fit's start: at the centre of each texel of levels 1..L−1, the same
// convolution as the targets (fit_targets).
cube::Chain fit_start(const cube::Level& level0, int levels, const FilterOptions& o);

// Scales the weights of each lod's sub-grid samples, and apart from them its
// near-peak samples, so that the start's error there, Σ w|lookup −
// y|², equals the lod's share of gloss and solid angle: the fit then
// minimises the sum over lods of (its error / the start's), so a lod with
// large absolute errors (the blend of the mirror with level 1 next to a
// light) cannot buy its gain with another lod's loss in proportion to its
// brightness. A start error under 1e-3 relative counts as 1e-3 (a constant
// environment).
void balance_fit_weights(std::vector<FitSample>& samples, const cube::Chain& start, int threads);

// The weighted system A·x ≈ b: row s is sqrt(w_s)·(the lookup's taps on the
// unknowns), b_s = sqrt(w_s)·(y_s − the lookup's part from level 0, which
// stays the input). Unknowns are numbered level by level, then face, row,
// column. Both CSR (rows) and CSC (columns) so that A·p and Aᵀ·r are each
// a gather: threaded, and summed in a fixed order.
struct FitSystem {
  int levels = 0;
  std::vector<int> level_size;       // per level
  std::vector<size_t> level_offset;  // first unknown of each level (level 0: none)
  size_t unknowns = 0;
  std::vector<uint32_t> row_start, row_col;  // CSR
  std::vector<double> row_val;
  std::vector<uint32_t> col_start, col_row;  // CSC
  std::vector<double> col_val;
  std::vector<glm::dvec3> rhs;
  size_t rows() const { return rhs.size(); }
};
FitSystem fit_system(const cube::Level& level0, int levels, const std::vector<FitSample>& samples);

// The unknowns of a chain's levels 1..L−1, and back into a chain (texels as
// (rgb, 1); level 0 is left as it is).
std::vector<glm::dvec3> fit_unknowns(const FitSystem& s, const cube::Chain& chain);
void fit_store(const FitSystem& s, const std::vector<glm::dvec3>& x, cube::Chain& chain);

struct FitSolveOptions {
  int iterations = 60;       // CGLS iterations per pass at most
  double tolerance = 1e-5;   // stop when |Aᵀr| falls below this fraction of its start, per channel
  bool non_negative = true;  // clamp texels that go negative to 0 and refit the rest
  int passes = 3;            // CGLS passes when non_negative
  int threads = 0;
};
struct FitSolution {
  std::vector<glm::dvec3> x;
  double start_residual = 0.0, residual = 0.0;  // Σ|Ax − b|² (all channels)
  int iterations = 0;                           // over all passes
  size_t clamped = 0;                           // channel values held at 0
};
FitSolution solve_fit(const FitSystem& s, std::vector<glm::dvec3> x0, const FitSolveOptions& so);

// Σ|Ax − b|² over all channels.
double fit_residual(const FitSystem& s, const std::vector<glm::dvec3>& x, int threads);

}  // namespace glint::bake
