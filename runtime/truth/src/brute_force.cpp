#include "glint/truth/brute_force.hpp"

#include <cmath>

#include "triangle.hpp"

namespace glint::truth {

std::optional<Hit> trace_brute_force(const std::vector<TriangleMesh>& meshes, const glm::dvec3& origin,
                                     const glm::dvec3& direction, double t_min) {
  double length = glm::length(direction);
  if (!(length > 0.0) || !std::isfinite(length)) return std::nullopt;
  const glm::dvec3 dir = direction / length;
  if (!(t_min > 0.0)) t_min = 0.0;
  std::optional<Hit> best;
  for (const TriangleMesh& mesh : meshes) {
    for (size_t tri = 0; tri * 3 + 2 < mesh.indices.size(); ++tri) {
      uint32_t i0 = mesh.indices[3 * tri], i1 = mesh.indices[3 * tri + 1], i2 = mesh.indices[3 * tri + 2];
      if (i0 >= mesh.positions.size() || i1 >= mesh.positions.size() || i2 >= mesh.positions.size()) continue;
      const glm::vec3 &a = mesh.positions[i0], &b = mesh.positions[i1], &c = mesh.positions[i2];
      if (!detail::usable(a, b, c)) continue;
      auto h = detail::intersect(glm::dvec3(a), glm::dvec3(b), glm::dvec3(c), origin, dir);
      if (!h || !(h->t > t_min) || h->b1 < 0.0 || h->b2 < 0.0 || h->b1 + h->b2 > 1.0) continue;
      if (best && h->t >= best->t) continue;
      Hit hit;
      hit.t = h->t;
      hit.position = origin + h->t * dir;
      hit.barycentric = {h->b1, h->b2};
      hit.mesh_id = mesh.id;
      hit.triangle = uint32_t(tri);
      best = hit;
    }
  }
  return best;
}

}  // namespace glint::truth
