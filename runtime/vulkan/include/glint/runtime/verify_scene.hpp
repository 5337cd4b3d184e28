// The standard scene a variant is verified in (tests and `glint verify`
// share it): a sphere inside the sample library's bathroom box, seen from
// inside the room, four coloured point lights, smooth procedural textures,
// the procedural cube test pattern, and a probe: the bathroom box
// (-1.5, 0, -2)..(1.5, 2.6, 2) captured at C = (0.1, 1.1, -0.2), with the
// inverse-distance cube of that box from C for `depth` variants.
#pragma once

#include <array>

#include "glint/runtime/renderer.hpp"

namespace glint::vk {

ImageRGBA procedural_texture(int size, int seed);

// The inverse distance 1/|X - C| (channel r; g, b = 0, a = 1) from C to the
// walls of the box [bmin, bmax] through every texel centre of a one-level
// size×size cube: what a capture of an empty box room would store.
cube::Chain box_inverse_distance(const glm::dvec3& bmin, const glm::dvec3& bmax, const glm::dvec3& C, int size);

// The verification probe: the bathroom box, C off its centre, a sphere
// proxy of radius 2.5 and offset(d) with d = 2 (inverse_distance unset).
reference::ProbeValues bathroom_probe();

struct VerificationScene {
  Mesh mesh = make_sphere(1.0f, 32, 16);
  cube::Chain environment = cube::make_test_pattern(32, 6);
  std::array<ImageRGBA, 4> textures{procedural_texture(32, 0), procedural_texture(32, 5), procedural_texture(32, 9),
                                    procedural_texture(32, 13)};
  int size = 48;
  reference::ProbeValues probe = bathroom_probe();
  cube::Chain probe_distance = box_inverse_distance(probe.box_min, probe.box_max, probe.center, 64);

  // A draw of the given modules with the given material values; its probe is
  // `probe` with `probe_distance` as the inverse-distance cube.
  Draw draw(const SpirvWords& vertex, const SpirvWords& fragment, const nlohmann::json& reflection,
            const reference::MaterialValues& material) const;
};

}  // namespace glint::vk
