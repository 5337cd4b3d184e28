// Environment sources for the baker: lat-long (equirectangular) HDR maps read
// through glint's image interface (glint/image/image_file.hpp) and their
// area-integrated conversion to cube level 0 (docs/method.md §7). Every reader applies the same texel rule: NaN/Inf is
// refused naming the first pixel; negative channels (DWAB ringing, common in
// real maps) are clamped to 0 and counted, or refused with NegativeRule::error.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/cubemap/cube.hpp"

namespace glint::bake {

enum class NegativeRule { clamp, error };


// An RGB float image as read from disk, already checked by the texel rule.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<glm::vec3> pixels;  // row 0 first (for a lat-long map: +Y)
  size_t negatives_clamped = 0;   // texels with a negative channel, set to 0
  size_t negative_values = 0;     // channel values below 0 among them
};

// A lat-long (equirectangular) map is such an image, at least 2 wide.
using LatLong = RgbImage;

// Reads any format the image module reads (OpenImageIO's) with at least three channels (extra channels
// are dropped), refusing images larger than `max_pixels`.
bool read_rgb_image(const std::filesystem::path& path, NegativeRule rule, RgbImage& out, std::string& error,
                    size_t max_pixels = size_t(1) << 28);  // image::kMaxImagePixels

// Reads an EXR/HDR lat-long map (any width:height; 2:1 is usual).
bool load_latlong(const std::filesystem::path& path, NegativeRule rule, LatLong& out, std::string& error);
// The same check for an image already read (`path` names it in the error).
bool check_latlong(const RgbImage& image, const std::filesystem::path& path, std::string& error);

// Bilinear lookup of a lat-long map at a direction: u wraps around, v clamps
// at the poles (the mirror's value of the source).
glm::dvec3 sample_latlong(const LatLong& src, const glm::dvec3& dir);

// Level 0 of a cube with `size`² faces: each texel averages samples² bilinear
// lat-long lookups spread over its footprint, weighted by solid angle.
// samples = 0 picks enough to cover the source's own texels (at least 2), so
// downsampling a large map never aliases. Rows run on `threads` workers (0:
// the core count); the result does not depend on the count.
cube::Level latlong_to_cube(const LatLong& src, int size, int samples = 0, int threads = 1);

// The face size of the detail cube under a level 0 of `size`²: size·2^k for
// the least k ≥ 0 whose face-centre texel (2/face rad) is no wider than
// `texel` radians, capped at `max_face`. `size` itself means no detail.
int detail_size(int size, double texel, int max_face = 1024);

// The detail cube of a lat-long map under a level 0 of `size`²
// (FilterOptions::detail): the map converted at detail_size(size, max(its
// texel, useful_texel)), its texel being min(2π/width, π/height); null when
// that is no finer than level 0.
std::shared_ptr<const cube::Level> latlong_detail(const LatLong& src, int size, double useful_texel, int threads = 1);

// Resamples a cube level to another face size the same way (seamless
// bilinear lookups over each output footprint); the identity when sizes match.
cube::Level resample_cube(const cube::Level& src, int size, int samples = 0, int threads = 1);

}  // namespace glint::bake
