// Double-precision triangle helpers shared by the Embree tracer (to re-solve
// a hit exactly) and the brute-force reference.
#pragma once

#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace glint::truth::detail {

// A triangle that can be hit: finite vertices and a non-zero area.
inline bool usable(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  for (const glm::vec3& p : {a, b, c})
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  glm::dvec3 n = glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
  return glm::dot(n, n) > 0.0;
}

struct TriangleHit {
  double t, b1, b2;
};

// Möller–Trumbore: the ray's plane crossing in barycentrics (b1, b2), not
// restricted to the triangle or to t > 0; nullopt for a ray parallel to it.
inline std::optional<TriangleHit> intersect(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                                            const glm::dvec3& origin, const glm::dvec3& dir) {
  const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
  const glm::dvec3 pvec = glm::cross(dir, e2);
  const double det = glm::dot(e1, pvec);
  if (!(std::abs(det) > 1e-300)) return std::nullopt;
  const double inv = 1.0 / det;
  const glm::dvec3 tvec = origin - p0;
  const glm::dvec3 qvec = glm::cross(tvec, e1);
  TriangleHit h{glm::dot(e2, qvec) * inv, glm::dot(tvec, pvec) * inv, glm::dot(dir, qvec) * inv};
  if (!std::isfinite(h.t) || !std::isfinite(h.b1) || !std::isfinite(h.b2)) return std::nullopt;
  return h;
}

}  // namespace glint::truth::detail
