// Mip-chain filters (docs/method.md §4, §7): level ℓ ≥ 1 is level 0 convolved with
// the normalised, solid-angle-weighted lobe of level ℓ's exponent. Each method
// trades run time for error; `glint bake --report` measures both.
//   exact       every output texel, integrated over its footprint, against
//               every level-0 texel, in double precision: the ground truth.
//   cone        every level-0 texel inside the lobe's cut-off cone, at the
//               output texel's centre (what cmft does): the baseline.
//   fast        the cut-off cone over a pre-downsampled pyramid level whose
//               texels are `quality` times narrower than the lobe, with each
//               coarse texel placed at its energy centroid: ~constant taps.
//   importance  `samples` lobe-distributed directions per texel read with
//               mip-filtered trilinear lookups (GPU Gems 3, ch. 20).
//   vulkan      importance sampling in a Vulkan compute shader
//               (glint_baker_vulkan, FilterOptions::vulkan).
//   fit         texels solved for (least squares, CGLS) so that the shader's
//               trilinear lookups, blends included, match the convolution
//               (fit.hpp).
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/baker/lobe.hpp"
#include "glint/cubemap/cube.hpp"

namespace glint::bake {

enum class Method { exact, cone, fast, importance, vulkan, fit };
// Every method, in the order reports list them: parse_method and the bake
// report's sweep iterate over this, so a new method is listed here once.
inline constexpr Method kMethods[] = {Method::exact, Method::cone, Method::fast, Method::importance, Method::vulkan,
                                      Method::fit};
const char* method_name(Method m);
std::optional<Method> parse_method(const std::string& name);

struct FilterOptions;
struct FilterResult;
// A method implemented outside the baker (the vulkan method).
using FilterFunction = std::function<FilterResult(const cube::Level& level0, int levels, const FilterOptions& o)>;

struct FilterOptions {
  Method method = Method::fast;
  LobeKind lobe = LobeKind::phong;
  GlossMapping gloss;  // n = 2^(scale·g + bias)
  // cone: the lobe is cut where its weight falls below 10^-quality.
  // fast: pyramid texels are at most 1/quality of the lobe's width
  // (1/sqrt(phong_equivalent)) on level 1, finer where that is cheap; its
  // lobes are cut at 1e-5.
  // fit: lod steps per level the blends are fitted at (1: each level alone).
  // 0 picks the method's default (see default_quality).
  double quality = 0.0;
  int samples = 0;   // importance / vulkan: lobe samples per texel (0: default)
  int threads = 0;   // 0: core count; results do not depend on it
  std::string device;  // vulkan: as --device
  bool validation = false;  // vulkan: run under the Khronos validation layer (tests)
  // vulkan: its implementation, glint_baker_vulkan's filter_vulkan
  // (glint/baker_vulkan/filter_vulkan.hpp). Unset: the method reports that
  // it is not available, so the baker itself links no GPU code.
  FilterFunction vulkan;
  // fit: the convolution of the original environment at a direction, where
  // the caller has it (the lat-long source: end_to_end.hpp convolve_source).
  // The fit's targets and start for lobes narrower than kFitSourceTexels
  // level-0 texels then come from it instead of from level 0, whose texels
  // have moved every light to a texel centre. Unset: level 0 throughout.
  std::function<glm::dvec3(const glm::dvec3& direction, const Lobe& lobe)> source_convolution;
  std::function<void(size_t done, size_t total)> progress;  // called from worker threads, serialised
  // Which levels are filtered (index = level; level 0 is always the input).
  // Empty: all. A level outside the mask is not filtered but filled by a 2×2
  // box reduction of the level above (a placeholder no draw samples).
  std::vector<bool> level_mask;
  // The exponent of each level (lobe.hpp). Unset: the linear layout of the
  // chain's level count under `gloss`. Set: its level count
  // must be the chain's.
  std::optional<Layout> layout;
  // A finer cube of the same environment, or null. Its face is level 0's
  // times a power of two (detail_size picks it). `fast` and `cone` read it
  // instead of level 0 for the blurred levels, so narrow lobes see the
  // source's own detail when the source is finer than level 0; level 0
  // itself stays the input. `exact` (the reference for level 0's own
  // convolution, and too slow for more texels), `importance` and `vulkan`
  // (whose samples only turn finer detail into noise) read level 0.
  std::shared_ptr<const cube::Level> detail;
  bool filters(int level) const { return level_mask.empty() || (size_t(level) < level_mask.size() && level_mask[size_t(level)]); }
};

// What baking a chain of `face_size`² faces takes at its peak, for the
// memory budget (budget.hpp): 64 bytes a level-0 texel and 32 MiB besides.
// Measured: 49 bytes a texel from 512² to 2048² (glint bake, fast, texel
// layout, peak RSS), rounded up.
uint64_t bake_bytes(int face_size);

// The levels a mask filters, level 0 included: what KTX2's
// `glint.levels_baked` lists.
std::vector<int> baked_levels(const FilterOptions& o, int levels);

// Level `above` halved by averaging 2×2 texel blocks (a 1×1 level stays).
cube::Level box_reduce(const cube::Level& above);

double default_quality(Method m);
int default_samples();

// The lobe of level `level` of a `levels` chain under these options.
Lobe level_lobe(int level, int levels, const FilterOptions& o);
// o.layout, or the linear layout of `levels` levels.
Layout chain_layout(const FilterOptions& o, int levels);
// The KTX2 key/values that record how a chain of `layout` was made: its
// gloss table (cube::set_gloss_key_values), lobe, method and layout kind.
std::map<std::string, std::string> chain_key_values(const FilterOptions& o, const Layout& layout);

struct FilterResult {
  cube::Chain chain;
  std::string error;  // set (and chain empty) when the method could not run
  // vulkan with o.validation: the layer's warnings and errors (tests want none).
  // `= {}` so that `{chain, error}` initialisers need not name it.
  std::vector<std::string> validation_messages = {};
};

// What fast and cone read for the blurred levels: *o.detail when set, else
// level0.
const cube::Level& filter_source(const cube::Level& level0, const FilterOptions& o);

// The finest texel worth reading for the blurred levels of `layout`: half
// the sharpest blurred lobe's width (1/sqrt(phong_equivalent)), since no
// method samples finer than that at its default quality; 0 when every level
// is the mirror.
double finest_useful_texel(const Layout& layout, LobeKind lobe);

// Builds levels 1..levels-1 from level 0 with o.method (reading
// filter_source). Error when o.detail's face is not level 0's times a power
// of two.
FilterResult filter_chain(const cube::Level& level0, int levels, const FilterOptions& o);

// The individual methods (filter_chain dispatches to them).
cube::Chain filter_exact(const cube::Level& level0, int levels, const FilterOptions& o);
cube::Chain filter_cone(const cube::Level& level0, int levels, const FilterOptions& o);
cube::Chain filter_fast(const cube::Level& level0, int levels, const FilterOptions& o);
cube::Chain filter_importance(const cube::Level& level0, int levels, const FilterOptions& o);
cube::Chain filter_fit(const cube::Level& level0, int levels, const FilterOptions& o);

// Exact values of chosen output texels (on o.threads workers): the
// reference for sizes where a full exact chain is unaffordable.
struct TexelRef {
  int level = 0, face = 0, i = 0, j = 0;
};
std::vector<glm::dvec3> exact_texels(const cube::Level& level0, int levels, const std::vector<TexelRef>& texels,
                                     const FilterOptions& o);

}  // namespace glint::bake
