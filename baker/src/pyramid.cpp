#include "glint/baker/pyramid.hpp"

#include <glm/vec3.hpp>

namespace glint::bake {

cube::Chain box_pyramid(const cube::Level& level0) {
  const int n0 = level0.size;
  const int levels = cube::max_levels(n0);
  cube::Chain chain = cube::make_chain(n0, levels);
  chain.levels[0] = level0;
  // One pass over level 0: each texel's solid angle comes from one face's
  // table, and its weighted value is added to the texel covering it on every
  // level.
  std::vector<std::vector<glm::dvec4>> sums(static_cast<size_t>(levels));
  for (int p = 1; p < levels; ++p) {
    const size_t m = size_t(chain.levels[size_t(p)].size);
    sums[size_t(p)].assign(6 * m * m, glm::dvec4(0.0));
  }
  const std::vector<double> solid_angle = cube::face_solid_angles(n0);
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n0; ++j)
      for (int i = 0; i < n0; ++i) {
        const double w = solid_angle[size_t(j) * size_t(n0) + size_t(i)];
        const glm::dvec4 v(w * glm::dvec3(level0.at(f, i, j)), w);
        for (int p = 1; p < levels; ++p) {
          const int m = chain.levels[size_t(p)].size;
          sums[size_t(p)][(size_t(f) * size_t(m) + size_t(j * m / n0)) * size_t(m) + size_t(i * m / n0)] += v;
        }
      }
  for (int p = 1; p < levels; ++p) {
    cube::Level& out = chain.levels[size_t(p)];
    const int m = out.size;
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i) {
          const glm::dvec4& s = sums[size_t(p)][(size_t(f) * size_t(m) + size_t(j)) * size_t(m) + size_t(i)];
          out.at(f, i, j) = glm::vec4(glm::vec3(glm::dvec3(s) / s.w), 1.0f);
        }
  }
  return chain;
}

}  // namespace glint::bake
