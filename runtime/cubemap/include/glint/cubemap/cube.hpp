// Cube-map conventions shared by the CPU reference, the renderer and the
// baker (docs/method.md §4 and §7): Vulkan face order and face-local
// coordinates, texel centres and solid angles, the lat-long mapping, mip
// sizes, and seamless bilinear/trilinear sampling of a float cube chain.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "glint/base/gloss.hpp"

namespace glint::cube {

// Layer order +X, -X, +Y, -Y, +Z, -Z (Vulkan / OpenGL).
enum Face : int { pos_x = 0, neg_x = 1, pos_y = 2, neg_y = 3, pos_z = 4, neg_z = 5 };

struct FaceCoord {
  int face = 0;
  double s = 0.5;  // [0, 1] across the face, Vulkan's major-axis table
  double t = 0.5;
};

// Face selection and (s, t) of a direction, per the Vulkan specification's
// cube map face selection table. Ties between axes go to x, then y. A zero
// vector maps to the centre of +X.
FaceCoord face_coord(const glm::dvec3& dir);

// The (unnormalised) direction through (s, t) of `face`; s, t may leave
// [0, 1], which extends the face plane (used for seamless filtering).
glm::dvec3 direction(int face, double s, double t);

// Centre of texel (i, j) of an S×S face: s = (i + 0.5)/S, t = (j + 0.5)/S.
glm::dvec3 texel_direction(int face, int size, int i, int j);

// Solid angle of texel (i, j) of an S×S face (docs/method.md §4); the texels of
// all six faces sum to 4π.
double texel_solid_angle(int size, int i, int j);
// texel_solid_angle for every texel of a size² face (the same on all six),
// row-major: one arctangent per texel corner, shared by the four texels
// that meet there, instead of four per texel; the values are identical.
std::vector<double> face_solid_angles(int size);

// Lat-long (equirectangular) mapping of docs/method.md §7: u, v in [0, 1],
// v = 0 is the top row (+Y), the centre looks at -Z, u = 0.75 at +X.
glm::dvec3 latlong_direction(double u, double v);
void latlong_uv(const glm::dvec3& dir, double& u, double& v);
// Its two halves, bit-identical to latlong_uv's: u depends on x and z only,
// so a converter may reuse it along a cube face's columns.
double latlong_u(const glm::dvec3& dir);
double latlong_v(const glm::dvec3& dir);

// Face size of mip level `level` of a chain whose level 0 has `size`.
inline int level_size(int size, int level) { return std::max(1, size >> level); }
// log2(size) + 1: the most levels a chain of this size can have.
int max_levels(int size);

// One mip level: six square RGBA float faces, row j = 0 first.
struct Level {
  int size = 0;
  std::array<std::vector<glm::vec4>, 6> faces;
  glm::vec4& at(int face, int i, int j) { return faces[size_t(face)][size_t(j) * size_t(size) + size_t(i)]; }
  const glm::vec4& at(int face, int i, int j) const {
    return faces[size_t(face)][size_t(j) * size_t(size) + size_t(i)];
  }
};

struct Chain {
  std::vector<Level> levels;
  // Set from a file's glint.level_exponents (ktx2.hpp); unset: the linear
  // layout of level_count().
  std::optional<GlossLod> lod;
  int size() const { return levels.empty() ? 0 : levels[0].size; }
  int level_count() const { return int(levels.size()); }
  GlossLod gloss_lod() const { return lod ? *lod : GlossLod::linear(level_count()); }
};

Chain make_chain(int size, int levels);

// A level whose every texel is (rgb, 1) (white furnaces, clears).
Level constant_level(int size, const glm::vec3& rgb);

// ∫ L dω of one channel over the sphere: Σ texel · solid angle. Filtering
// with a normalised lobe keeps it.
double level_energy(const Level& level, int channel);

// One texel a lookup reads, and its weight.
struct Tap {
  int face = 0, i = 0, j = 0;
  double weight = 0.0;
};
// The texels a seamless bilinear lookup into an S² level reads: the four
// around dir, a texel beyond a face edge taken from the neighbouring face
// (found by re-selecting the face of the extended plane's direction), and a
// texel beyond a corner, where none exists, as the mean of the three that
// meet there (like common seamless filtering, and llvmpipe). So 4 to 12
// taps; the weights sum to 1. sample_bilinear is Σ weight·texel over them,
// and the baker's fitted levels (filter_fit.cpp) invert exactly this.
struct BilinearTaps {
  std::array<Tap, 12> taps{};
  int count = 0;
};
BilinearTaps bilinear_taps(int size, const glm::dvec3& dir);

// Seamless bilinear lookup in one level (bilinear_taps).
glm::dvec4 sample_bilinear(const Level& level, const glm::dvec3& dir);

// The two levels a trilinear lookup at `lod` blends, as a linear-mipmap
// sampler does: lod clamped to [0, levels − 1] (a non-finite lod is 0),
// value = (1 − f)·level l0 + f·level l1.
struct LevelBlend {
  int l0 = 0, l1 = 0;
  double f = 0.0;
};
LevelBlend trilinear_levels(int levels, double lod);

// Trilinear: bilinear in the two levels around `lod` (trilinear_levels).
glm::dvec4 sample_trilinear(const Chain& chain, double lod, const glm::dvec3& dir);

// Procedural test environment: each face has its own colour, grid lines every
// eighth of the face, a gradient along s and t, and a brightness that falls
// with the level, so wrong faces, flips and wrong levels all show.
Chain make_test_pattern(int size, int levels);
glm::dvec4 test_pattern_texel(int face, int level, int level_count, double s, double t, int size);

}  // namespace glint::cube
