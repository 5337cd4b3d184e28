// Independent CPU reference of docs/method.md §1–§5 with the conventions of
// §7, in double precision. It is written from the method and glint's
// documented decisions (docs/shading.md), not from the generated shaders, and
// it evaluates one pixel from the rasterised inputs of a draw (position,
// interpolated normal, UV), so a comparison checks shading math, not
// rasterisation.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "glint/base/block_members.hpp"
#include "glint/base/features.hpp"
#include "glint/cubemap/cube.hpp"

namespace glint::reference {

struct PointLight {
  glm::dvec3 position{0.0};
  glm::dvec3 diffuse{1.0};   // I_d per light
  glm::dvec3 specular{1.0};  // I_s per light
};

// The values a draw feeds into the variant: constants and parameters already
// resolved. Colours of textured terms are the factor; the texture comes from
// `texture`.
struct MaterialValues {
  std::array<glm::dvec3, 4> color{glm::dvec3(1.0), glm::dvec3(1.0), glm::dvec3(1.0), glm::dvec3(1.0)};
  std::array<double, 3> intensity{1.0, 1.0, 1.0};  // ambient, diffuse, specular
  double power = 16.0;
  double reflectance = 0.0;
  double gloss = 1.0;
};

// A reflection probe as a draw sees it (scene data, not material data): the
// capture point C, the proxy the corrections intersect, offset(d)'s distance,
// and for `depth` the captured inverse distance 1/|X - C| per direction (0
// where nothing was hit: the sky through a window).
// The Probe block's values (block_members.hpp) and the inverse-distance
// cube the depth correction reads. Unset, the proxy is the unit box and
// sphere around the origin.
struct ProbeValues : ProbeBlock {
  ProbeValues() : ProbeBlock{glm::dvec3(0.0), glm::dvec3(-1.0), glm::dvec3(1.0), 1.0, 1.0} {}
  explicit ProbeValues(const ProbeBlock& block) : ProbeBlock(block) {}
  const cube::Chain* inverse_distance = nullptr;  // depth; level 0 is read, channel r
};

struct Scene {
  glm::dvec3 eye{0.0, 0.0, 5.0};
  std::vector<PointLight> lights;
  const cube::Chain* environment = nullptr;  // needed when reflection is on
  ProbeValues probe;                         // needed by corrected variants
};

struct PixelInputs {
  glm::dvec3 position{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};  // interpolated, not yet normalised
  glm::dvec2 uv{0.0};
};

// Texture lookup of a textured term's colour at uv (linear RGB).
using TextureLookup = std::function<glm::dvec3(Term, const glm::dvec2&)>;

// The view and normal directions shade() uses at P, with its fallbacks for
// degenerate inputs (docs/shading.md); `has_eye`: the variant reads E.
struct SurfaceFrame {
  glm::dvec3 V, N;
};
SurfaceFrame surface_frame(const glm::dvec3& eye, const glm::dvec3& P, const glm::dvec3& normal, bool has_eye);
// §2: R = I − 2(N·I)N with I = −V, the mirror direction of the incident ray.
glm::dvec3 mirror_direction(const SurfaceFrame& s);

glm::dvec3 shade(const Features& f, const MaterialValues& m, const Scene& scene, const PixelInputs& px,
                 const TextureLookup& texture = {});

// §3 corrections, exposed for their own tests and for the distance blur.
// R is the unit mirror direction. `direction` is the lookup direction (any
// length > 0; R where the correction has no usable hit), `hit` the point X
// the corrected ray hits (world space), `t` = |X - P'| along R from the
// (clamped) start point P'. `at_infinity` is set where the lookup is R
// because the hit is infinitely far (depth: w = 0).
struct Corrected {
  glm::dvec3 direction{0.0, 0.0, 1.0};
  glm::dvec3 hit{0.0};
  double t = 0.0;
  bool at_infinity = false;
};
// offset(d): R' = (P - C) + d R (the original's eq. 10 read literally).
Corrected correct_offset(const glm::dvec3& P, const glm::dvec3& R, const glm::dvec3& C, double d);
// Far root of |P' + tR - C| = r, P' = P clamped into the ball.
Corrected correct_sphere(const glm::dvec3& P, const glm::dvec3& R, const glm::dvec3& C, double radius);
// Slab exit from P' = P clamped into the box; ±0 components are skipped.
Corrected correct_box(const glm::dvec3& P, const glm::dvec3& R, const glm::dvec3& C, const glm::dvec3& bmin,
                      const glm::dvec3& bmax);
// depth(steps): regula falsi on f(t) = |X - C| w(X - C) - 1 from the box
// bracket, w read bilinearly (seamless) from level 0, channel r, of
// probe.inverse_distance. Needs that cube.
Corrected correct_depth(const glm::dvec3& P, const glm::dvec3& R, const ProbeValues& probe, int steps);
// The correction a variant applies (R itself for `none`).
Corrected correct(const Features& f, const glm::dvec3& P, const glm::dvec3& R, const ProbeValues& probe);

// |X - P| / |X - C| of a hit (1 when |X - C| < 1e-6 or the hit is at
// infinity), and the level the distance-aware blur picks for it:
// g' = g - 0.2 log2(ratio), level = lod.level(g') (cube.hpp GlossLod; the
// linear layout: clamp((1 - g')(L - 1), 0, L - 1)).
double hit_ratio(const Corrected& c, const glm::dvec3& C);
double distance_blur_level(double gloss, const GlossLod& lod, double ratio);
inline double distance_blur_level(double gloss, int levels, double ratio) {
  return distance_blur_level(gloss, GlossLod::linear(levels), ratio);
}

// x^n with pow(0, 0) = 1 and n <= 0 giving 1 (docs/shading.md).
double lobe_power(double x, double n);

}  // namespace glint::reference
