// Independent CPU reference of shared/method.md §1–§5 with the conventions of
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

#include "glint/compiler/features.hpp"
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
  glm::dvec3 probe_center{0.0};
  double sphere_radius = 1.0;
  glm::dvec3 box_min{-1.0}, box_max{1.0};
};

// A reflection probe as a draw sees it (scene data, not material data): the
// capture point C, the proxy the corrections intersect, offset(d)'s distance,
// and for `depth` the captured inverse distance 1/|X - C| per direction (0
// where nothing was hit: the sky through a window).
struct ProbeValues {
  glm::dvec3 center{0.0};                      // C
  glm::dvec3 box_min{-1.0}, box_max{1.0};      // box and depth proxies
  double radius = 1.0;                         // sphere proxy
  double offset_distance = 1.0;                // d of offset(d)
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

glm::dvec3 shade(const Features& f, const MaterialValues& m, const Scene& scene, const PixelInputs& px,
                 const TextureLookup& texture = {});

// §3 corrections, exposed for their own tests. R is the unit mirror
// direction; the result is a lookup direction (any length > 0).
glm::dvec3 correct_sphere(const glm::dvec3& P, const glm::dvec3& R, const glm::dvec3& C, double radius);
glm::dvec3 correct_box(const glm::dvec3& P, const glm::dvec3& R, const glm::dvec3& C, const glm::dvec3& bmin,
                       const glm::dvec3& bmax);

// x^n with pow(0, 0) = 1 and n <= 0 giving 1 (docs/shading.md).
double lobe_power(double x, double n);

}  // namespace glint::reference
