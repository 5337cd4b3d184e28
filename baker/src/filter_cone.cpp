// `cone`: at each output texel's centre, the lobe-weighted mean of every
// level-0 texel inside the lobe's cut-off cone, at full source resolution —
// the brute-force baseline the fast methods are measured against (cmft's
// approach).
#include <cmath>

#include <glm/geometric.hpp>

#include "cap.hpp"
#include "filter_common.hpp"

namespace glint::bake {

cube::Chain filter_cone(const cube::Level& level0, int levels, const FilterOptions& o) {
  const double quality = o.quality > 0 ? o.quality : default_quality(Method::cone);
  const double eps = std::pow(10.0, -quality);
  const cube::Level& src = filter_source(level0, o);
  const int n0 = src.size;
  return filter_per_texel(level0, levels, o, [&](const Lobe& lobe, int, int n, int f, int i, int j) {
    const glm::dvec3 r = glm::normalize(cube::texel_direction(f, n, i, j));
    const cube::FaceCoord nearest = cube::face_coord(r);
    auto nearest_texel = [&] {
      return glm::dvec3(src.at(nearest.face, std::min(n0 - 1, int(nearest.s * n0)),
                                  std::min(n0 - 1, int(nearest.t * n0))));
    };
    if (lobe.is_mirror()) return nearest_texel();
    const double c0 = lobe.cutoff_cos(eps);
    glm::dvec3 sum(0.0);
    double wsum = 0.0;
    for_each_cap_row(n0, r, c0, [&](int face, int row, int i0, int i1) {
      const FaceFrame& fr = face_frames()[size_t(face)];
      const double tc = (2.0 * row + 1.0) / n0 - 1.0;
      const double a = glm::dot(r, fr.ma) + tc * glm::dot(r, fr.tv), b = glm::dot(r, fr.su), q = 1.0 + tc * tc;
      const glm::vec4* values = &src.faces[size_t(face)][size_t(row) * size_t(n0)];
      for (int col = i0; col <= i1; ++col) {
        const double sc = (2.0 * col + 1.0) / n0 - 1.0;
        const double inv = 1.0 / std::sqrt(q + sc * sc);
        const double c = (a + b * sc) * inv;
        if (c < c0) continue;
        // Solid angle of a texel ∝ 1/|d|³ on the face plane.
        const double w = std::exp(lobe.log_weight(c)) * inv * inv * inv;
        sum += w * glm::dvec3(values[col]);
        wsum += w;
      }
    });
    // A lobe narrower than the texels between it and its nearest centre.
    return wsum > 0.0 ? sum / wsum : nearest_texel();
  });
}

}  // namespace glint::bake
