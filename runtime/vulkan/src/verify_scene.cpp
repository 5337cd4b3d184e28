#include "glint/runtime/verify_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace glint::vk {

ImageRGBA procedural_texture(int size, int seed) {
  ImageRGBA t{size, size, std::vector<glm::vec4>(size_t(size) * size_t(size))};
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      t.at(x, y) = glm::vec4(0.5f + 0.4f * std::sin(0.4f * float(x + seed)), 0.5f + 0.4f * std::cos(0.3f * float(y)),
                             0.3f + 0.2f * std::sin(0.2f * float(x + y)), 1.0f);
  return t;
}

cube::Chain box_inverse_distance(const glm::dvec3& bmin, const glm::dvec3& bmax, const glm::dvec3& C, int size) {
  cube::Chain chain = cube::make_chain(size, 1);
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        const glm::dvec3 d = glm::normalize(cube::texel_direction(f, size, i, j));
        double t = INFINITY;
        for (int a = 0; a < 3; ++a) {
          if (d[a] > 0.0) t = std::min(t, (bmax[a] - C[a]) / d[a]);
          if (d[a] < 0.0) t = std::min(t, (bmin[a] - C[a]) / d[a]);
        }
        // C on a wall looks at it from distance 0: store the largest finite value.
        const double w = t > 0.0 ? 1.0 / t : double(std::numeric_limits<float>::max());
        chain.levels[0].at(f, i, j) = glm::vec4(float(w), 0.0f, 0.0f, 1.0f);
      }
  return chain;
}

reference::ProbeValues bathroom_probe() {
  reference::ProbeValues p;
  p.center = {0.1, 1.1, -0.2};  // inside the room, off its centre
  p.box_min = {-1.5, 0.0, -2.0};
  p.box_max = {1.5, 2.6, 2.0};
  p.radius = 2.5;
  p.offset_distance = 2.0;
  return p;
}

Draw VerificationScene::draw(const SpirvWords& vertex, const SpirvWords& fragment, const nlohmann::json& reflection,
                             const reference::MaterialValues& material) const {
  Draw d;
  d.mesh = &mesh;
  d.model = glm::mat4(0.6f);
  d.model[3] = glm::vec4(0.0f, 1.2f, 0.0f, 1.0f);
  d.camera.eye = {0.2, 1.4, 1.8};
  d.camera.target = {0.0, 1.2, 0.0};
  d.width = d.height = size;
  d.lights = {{{1.0, 2.2, 1.0}, {1.0, 0.9, 0.8}, {1.0, 1.0, 1.0}},
              {{-1.2, 0.5, 0.8}, {0.2, 0.3, 0.9}, {0.5, 0.5, 0.9}},
              {{0.0, 2.5, -1.5}, {0.6, 0.6, 0.6}, {0.3, 0.3, 0.3}},
              {{1.4, 0.2, -0.5}, {0.8, 0.2, 0.2}, {0.9, 0.4, 0.4}}};
  d.vertex = vertex;
  d.fragment = fragment;
  d.reflection = reflection;
  d.material = material;
  d.probe = probe;
  d.probe.inverse_distance = &probe_distance;
  for (size_t t = 0; t < 4; ++t) d.textures[t] = &textures[t];
  d.environment = &environment;
  return d;
}

}  // namespace glint::vk
