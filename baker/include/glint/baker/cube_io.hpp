// Cube maps as ordinary image files, for artists and for checking a bake by
// eye: reading a level from a cross image or from six face files, and writing
// a chain as per-face EXRs, as cross EXRs, or as sRGB PNG previews. Inputs
// go through read_rgb_image, so they follow the baker's texel rule; outputs
// go through glint::image::write_image, so no half-written file is left behind.
//
// Cross layouts (cells of S×S, faces in Vulkan order and orientation,
// docs/method.md §7: each face is placed with s to the right and t down, which
// makes the unfolding continuous across every edge two cells share):
//
//   horizontal (4×3)        vertical (3×4)
//   .  +Y  .   .            .  +Y  .
//   -X +Z  +X  -Z           -X +Z  +X
//   .  -Y  .   .            .  -Y  .
//                           .  -Z  .     (-Z turned 180° to meet -Y)
//
// Unused cells are black with alpha 0.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "glint/baker/source.hpp"
#include "glint/base/atomic_file.hpp"
#include "glint/cubemap/cube.hpp"
#include "glint/base/image.hpp"

namespace glint::bake {

enum class CrossLayout { horizontal, vertical };

// The level laid out as a cross of (4S × 3S) or (3S × 4S) pixels; texels
// are copied bit for bit, alpha included.
glint::ImageRGBA cross_image(const cube::Level& level, CrossLayout layout);

// The cross layout of a w × h image of square cells: 4:3 horizontal, 3:4
// vertical; nothing for any other aspect.
std::optional<CrossLayout> cross_layout_of(int64_t width, int64_t height);

// The inverse of cross_image. The image must be exactly 4S × 3S
// (horizontal) or 3S × 4S (vertical) with S ≥ 1; otherwise the result is an
// empty level (size 0). Unused cells are ignored.
cube::Level level_from_cross(const glint::ImageRGBA& image, CrossLayout layout);

// Reads a cross image, the layout told by its aspect: 4:3 is horizontal,
// 3:4 vertical. Loaded texels have alpha 1; `negatives` is set to the number
// of texels whose negative channels were clamped.
bool load_cross(const std::filesystem::path& path, NegativeRule rule, cube::Level& out, size_t& negatives,
                std::string& error);

// True when `pattern` names six face files: it contains "{face}".
bool is_face_pattern(const std::string& pattern);

// The files load_environment(input) reads: none for a synthetic map, the
// six of a face pattern ("{face}" replaced by px, nx, py, ny, pz, nz), else
// `input` itself. What a build keys and checks before reading.
std::vector<std::string> environment_files(const std::string& input);

// Reads six square faces of one size from `pattern` with every "{face}"
// replaced by px, nx, py, ny, pz, nz (layers 0..5). Texels have alpha 1;
// `negatives` is the total over the six files.
bool load_faces(const std::string& pattern, NegativeRule rule, cube::Level& out, size_t& negatives, std::string& error);

// `dir`/level{l}_{face}.exr for every level and face (px nx py ny pz nz),
// linear float RGBA. The directory is created when missing.
bool write_face_exrs(const std::filesystem::path& dir, const cube::Chain& chain, std::string& error);

// `dir`/level{l}_cross.exr for every level, linear float RGBA.
bool write_cross_exrs(const std::filesystem::path& dir, const cube::Chain& chain, CrossLayout layout,
                      std::string& error);

// sRGB previews: `dir`/level{l}.png, each level's horizontal cross with
// colours × 2^exposure (write_image clamps to [0, 1] and sRGB-encodes; face
// cells are opaque, unused cells transparent), and `dir`/chain.png, every
// level's cross scaled up (nearest) to level 0's in a grid, left to right
// then top to bottom. chain.png tiles have faces of at most
// kChainPreviewFace pixels, so a large chain keeps its preview small.
inline constexpr int kChainPreviewFace = 256;
bool write_previews(const std::filesystem::path& dir, const cube::Chain& chain, double exposure, std::string& error);

// The same files added to `out` (the directory is created; nothing is renamed
// into place before out.commit()), for a command that writes all its outputs
// as one set, all or none.
bool add_face_exrs(const std::filesystem::path& dir, const cube::Chain& chain, OutputSet& out,
                   std::string& error);
bool add_cross_exrs(const std::filesystem::path& dir, const cube::Chain& chain, CrossLayout layout,
                    OutputSet& out, std::string& error);
bool add_previews(const std::filesystem::path& dir, const cube::Chain& chain, double exposure,
                  OutputSet& out, std::string& error);

}  // namespace glint::bake

namespace glint::bake {

// Any supported environment as cube level 0 with `size`² faces: a pattern
// with {face} reads six face files; an image of 4:3 or 3:4 square cells is a
// cross; anything else is a lat-long map. Conversion integrates over each
// output texel's footprint (latlong_to_cube / resample_cube) on `threads`
// workers. With `detail`, it also receives the environment at the finer
// face detail_size(size, max(source texel, useful_texel)) when that is
// finer than level 0 (FilterOptions::detail), and stays null otherwise: the
// source's own detail for the sharp lobes. With `latlong`, a lat-long input
// (a synthetic one included) is also handed back as read, and anything else
// leaves it empty (width 0).
bool load_environment(const std::string& input, NegativeRule rule, int size, cube::Level& level0, size_t& negatives,
                      std::string& error, int threads = 1, std::shared_ptr<const cube::Level>* detail = nullptr,
                      double useful_texel = 0.0, LatLong* latlong = nullptr);

}  // namespace glint::bake
