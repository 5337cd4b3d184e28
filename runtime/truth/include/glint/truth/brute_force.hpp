// A reference intersector with no acceleration structure: every triangle is
// tested in double precision (Möller–Trumbore). Orders of magnitude slower
// than RayTracer; it exists to cross-check it and as the benchmark baseline.
#pragma once

#include <optional>
#include <vector>

#include "glint/truth/raytracer.hpp"

namespace glint::truth {

// Same contract as RayTracer::trace (nearest hit with t in (t_min, inf),
// degenerate and non-finite triangles never hit), but only t, position,
// barycentric, mesh_id and triangle are filled in, and a triangle with an
// index out of range is skipped instead of thrown on. Not watertight: a ray
// exactly through a shared edge may hit either triangle, or (rarely) neither.
std::optional<Hit> trace_brute_force(const std::vector<TriangleMesh>& meshes, const glm::dvec3& origin,
                                     const glm::dvec3& direction, double t_min);

}  // namespace glint::truth
