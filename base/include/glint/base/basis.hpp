// An orthonormal basis (t, b, n) around a unit vector n, for sampling lobes
// about a direction: Duff et al., "Building an Orthonormal Basis, Revisited"
// (JCGT 2017); exact at n = ±Z as well. Shared by the baker's importance
// sampler and the ray tracer's lobe integrals.
#pragma once

#include <cmath>

#include <glm/vec3.hpp>

namespace glint {

inline void orthonormal_basis(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double c = n.x * n.y * a;
  t = {1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

}  // namespace glint
