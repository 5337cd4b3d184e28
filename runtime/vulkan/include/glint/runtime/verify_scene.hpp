// The standard scene a variant is verified in (tests and `glint verify`
// share it): a sphere inside the sample library's bathroom box, seen from
// inside the room, four coloured point lights, smooth procedural textures
// and the procedural cube test pattern.
#pragma once

#include <array>

#include "glint/runtime/renderer.hpp"

namespace glint::vk {

ImageRGBA procedural_texture(int size, int seed);

struct VerificationScene {
  Mesh mesh = make_sphere(1.0f, 32, 16);
  cube::Chain environment = cube::make_test_pattern(32, 6);
  std::array<ImageRGBA, 4> textures{procedural_texture(32, 0), procedural_texture(32, 5), procedural_texture(32, 9),
                                    procedural_texture(32, 13)};
  int size = 48;

  // A draw of the given modules with the given material values.
  Draw draw(const SpirvWords& vertex, const SpirvWords& fragment, const nlohmann::json& reflection,
            const reference::MaterialValues& material) const;
};

}  // namespace glint::vk
