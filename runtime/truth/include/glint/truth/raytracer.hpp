// Ground truth for reflections: a CPU ray tracer over world-space triangles,
// with Embree 3 for the intersections, and a Monte Carlo estimate of a
// lobe-weighted integral of traced radiance with its own standard error.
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
struct TriangleMesh {
  uint32_t id = 0;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;   // per vertex, world space
  std::vector<glm::vec2> uvs;       // per vertex (may be empty)
  std::vector<uint32_t> indices;
};

struct Hit {
  double t = 0.0;                   // distance along the unit direction
  glm::dvec3 position{0.0};
  glm::dvec3 normal{0.0, 1.0, 0.0}; // interpolated vertex normal, unit, not flipped
  glm::dvec2 uv{0.0};
  uint32_t mesh_id = 0;
  uint32_t triangle = 0;
};

class RayTracer {
 public:
  explicit RayTracer(const std::vector<TriangleMesh>& meshes);
  ~RayTracer();
  RayTracer(const RayTracer&) = delete;
  RayTracer& operator=(const RayTracer&) = delete;
  // Nearest hit with t in (t_min, inf); thread-safe.
  std::optional<Hit> trace(const glm::dvec3& origin, const glm::dvec3& unit_direction, double t_min) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct LobeEstimate {
  glm::dvec3 mean{0.0};
  glm::dvec3 standard_error{0.0};   // of the mean, per channel
  int samples = 0;
};

// ∫ max(R·ω, 0)^n L(ω) dω / ∫ max(R·ω, 0)^n dω by importance sampling the
// normalised lobe (cos θ = u^(1/(n+1))), restricted to the hemisphere around
// `normal` (samples below it are rejected and the rest renormalised).
// Deterministic for a given seed; n = 0 is the cosine-free hemisphere.
LobeEstimate integrate_lobe(const glm::dvec3& R, const glm::dvec3& normal, double n, int samples, uint64_t seed,
                            const std::function<glm::dvec3(const glm::dvec3& direction)>& radiance);

}  // namespace glint::truth
