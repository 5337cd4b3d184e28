// Cube-map baker (shared/method.md §4, §7): a lat-long HDR map → cube level 0
// (area-integrated, never nearest) → gloss-blurred mip chain with the
// normalised, solid-angle-weighted Phong lobe max(R·ω, 0)^n,
// n = 2^(scale·g + bias), g = 1 − ℓ/(L−1).
//
// Methods: `exact` integrates every output texel over every level-0 texel
// in double precision — the ground truth, for small sizes. (The faster
// methods of the baker issue are open work.)
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/cubemap/cube.hpp"

namespace glint::bake {

struct LatLong {
  int width = 0, height = 0;
  std::vector<glm::vec3> pixels;  // row 0 = top (+Y)
  size_t negatives_clamped = 0;   // texels with a negative channel, set to 0
};

enum class NegativeRule { clamp, error };

// Reads an EXR/HDR lat-long map through OpenImageIO. NaN/Inf texels are
// rejected naming the first; negative texels are clamped to 0 and counted,
// or rejected with NegativeRule::error.
bool load_latlong(const std::filesystem::path& path, NegativeRule rule, LatLong& out, std::string& error);

// Level 0 of a cube with `size`² faces: each texel is the average of
// `samples`² bilinear lat-long lookups spread over its footprint.
cube::Level latlong_to_cube(const LatLong& src, int size, int samples = 4);

struct FilterOptions {
  double gloss_scale = 10.0;
  double gloss_bias = 1.0;
  int threads = 0;  // 0: core count; results do not depend on it
  std::function<void(size_t done, size_t total)> progress;
};

// Phong exponent of level `level` of `levels` (§7). Level 0 is the mirror
// (infinite exponent); an exponent past double range is +inf, which means
// the mirror as well.
double level_exponent(int level, int levels, double scale, double bias);

// Builds levels 1..levels-1 from level 0 by exact integration.
cube::Chain filter_exact(const cube::Level& level0, int levels, const FilterOptions& options);

}  // namespace glint::bake
