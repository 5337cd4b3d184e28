// Ground truth for reflections: a CPU ray tracer over world-space triangles,
// with Embree 3 for the intersections, and a Monte Carlo estimate of a
// lobe-weighted integral of traced radiance with its own standard error.
//
// What it is for: a probe's cube map is rasterised from its capture point C,
// and a corrected lookup only approximates what a mirror at P really sees.
// The truth traces the reflected ray from P itself, so the two can be compared.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace glint::truth {

// World-space triangles of one draw; `id` comes back in hits.
// `normals` and `uvs` are per vertex and may each be empty (then a hit gets
// the face normal, resp. uv 0); if present they must match `positions` in size.
// `indices` holds three per triangle, each < positions.size().
struct TriangleMesh {
  uint32_t id = 0;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;   // per vertex, world space
  std::vector<glm::vec2> uvs;       // per vertex (may be empty)
  std::vector<uint32_t> indices;
};

struct Hit {
  double t = 0.0;                   // distance along the unit direction
  glm::dvec3 position{0.0};         // origin + t * unit direction
  glm::dvec3 normal{0.0, 1.0, 0.0}; // interpolated vertex normal, unit, not flipped
  glm::dvec3 face_normal{0.0, 1.0, 0.0};  // unit, (p1 - p0) x (p2 - p0): counter-clockwise is the front
  glm::dvec2 uv{0.0};
  glm::dvec2 barycentric{0.0};      // (b1, b2): position = (1-b1-b2) p0 + b1 p1 + b2 p2
  uint32_t mesh_id = 0;             // TriangleMesh::id
  uint32_t triangle = 0;            // index of the triangle in its mesh's `indices` / 3
};

// One static scene, built once (Embree, high-quality BVH, robust mode), then
// traced from any number of threads at once.
//
// Input rules, all defined behaviour:
// - a triangle with a non-finite vertex is skipped (it can never be hit);
// - zero-area triangles are skipped (a ray cannot hit them either way);
// - a mesh with no triangles left adds nothing; an empty list gives a scene
//   where every ray misses.
// Malformed input (an index out of range, indices not a multiple of three,
// normals/uvs whose count differs from positions) throws std::invalid_argument.
// An error reported by Embree throws std::runtime_error naming the call and
// Embree's error code; nothing is printed.
class RayTracer {
 public:
  explicit RayTracer(const std::vector<TriangleMesh>& meshes);
  ~RayTracer();
  RayTracer(const RayTracer&) = delete;
  RayTracer& operator=(const RayTracer&) = delete;

  // Nearest hit with t in (t_min, inf); a negative t_min counts as 0 (hits
  // behind the origin are never reported). The direction is normalised here (its
  // length does not matter); a zero or non-finite direction or origin misses.
  // t is found by Embree in single precision, then re-solved in double on the
  // hit triangle, so that t, position and barycentrics are double accurate.
  // Thread-safe.
  std::optional<Hit> trace(const glm::dvec3& origin, const glm::dvec3& unit_direction, double t_min) const;

  // Triangles in the BVH (after skipping the degenerate ones) and skipped.
  size_t triangle_count() const;
  size_t skipped_triangle_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct LobeEstimate {
  glm::dvec3 mean{0.0};
  glm::dvec3 standard_error{0.0};   // of the mean, per channel
  int samples = 0;                  // directions drawn
  int accepted = 0;                 // of those, above the surface (ω·normal > 0)
};

// Monte Carlo estimate of the lobe-weighted mean radiance
//
//   ∫ w(ω) L(ω) dω / ∫ w(ω) dω,   w(ω) = max(R·ω, 0)^n · [ω·normal > 0],
//
// i.e. the normalised Phong lobe about R restricted to the upper hemisphere
// of `normal` and renormalised there (max(x,0)^0 is 1 for x > 0, so n = 0 is
// the uniform distribution over R's hemisphere, cut by the surface).
//
// Method: directions are drawn from the normalised lobe about R,
// cos θ = u^(1/(n+1)), φ = 2πu' (u, u' from a PCG32 stream fixed by `seed`),
// in an orthonormal basis about R (Duff et al. 2017) that is exact for every
// unit R including ±X, ±Y, ±Z. Directions with ω·normal ≤ 0 are rejected and
// the radiance of the rest is averaged (weight/pdf is constant, so this is
// the ratio estimator of the restricted integral). `standard_error` is the
// sample standard deviation of the accepted radiances over √accepted.
//
// Defined edge cases:
// - no direction accepted (the lobe lies below the surface): the result is
//   L(R), standard error 0, accepted = 0 — a definition, not an estimate;
// - one direction accepted: its radiance, standard error +inf (unknown);
// - n = +inf: the mirror limit, exactly L(R), standard error 0, samples = 1.
//   Finite huge n (1e6) samples a lobe ~1e-3 rad wide and so tends to L(R).
// Invalid arguments throw std::invalid_argument: n < 0 or NaN, samples < 1,
// a zero or non-finite R or normal. R and normal need not be unit length.
// The result depends only on the arguments (never on threads or timing).
LobeEstimate integrate_lobe(const glm::dvec3& R, const glm::dvec3& normal, double n, int samples, uint64_t seed,
                            const std::function<glm::dvec3(const glm::dvec3& direction)>& radiance);

}  // namespace glint::truth
