// A linear float RGBA image, row 0 first: the one 2D image type shared by the
// renderer, the scene's textures, the capture pass, the baker's views and
// the ray tracer. It lives in the floor, below all of them.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec4.hpp>

namespace glint {

struct ImageRGBA {
  int width = 0, height = 0;
  std::vector<glm::vec4> pixels;  // row 0 first
  glm::vec4& at(int x, int y) { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
  const glm::vec4& at(int x, int y) const { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
};

}  // namespace glint
