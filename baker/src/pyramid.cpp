#include "glint/baker/pyramid.hpp"

#include <glm/vec3.hpp>

namespace glint::bake {

cube::Chain box_pyramid(const cube::Level& level0) {
  const int n0 = level0.size;
  const int levels = cube::max_levels(n0);
  cube::Chain chain = cube::make_chain(n0, levels);
  chain.levels[0] = level0;
  for (int p = 1; p < levels; ++p) {
    cube::Level& out = chain.levels[size_t(p)];
    const int m = out.size;
    std::vector<glm::dvec4> sum(size_t(m) * size_t(m));
    for (int f = 0; f < 6; ++f) {
      std::fill(sum.begin(), sum.end(), glm::dvec4(0.0));
      for (int j = 0; j < n0; ++j)
        for (int i = 0; i < n0; ++i) {
          const double w = cube::texel_solid_angle(n0, i, j);
          const glm::vec4& v = level0.at(f, i, j);
          sum[size_t(j * m / n0) * size_t(m) + size_t(i * m / n0)] += glm::dvec4(w * glm::dvec3(v), w);
        }
      for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i) {
          const glm::dvec4& s = sum[size_t(j) * size_t(m) + size_t(i)];
          out.at(f, i, j) = glm::vec4(glm::vec3(glm::dvec3(s) / s.w), 1.0f);
        }
    }
  }
  return chain;
}

}  // namespace glint::bake
