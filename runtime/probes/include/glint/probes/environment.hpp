// The scene's environment map (docs/scene.md, "Environment"): baked into a
// cube chain once per build, it is what a ray that escapes the geometry
// sees in a capture, in the truth and behind a view, and what a reflective
// draw without a probe reflects.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/base/image.hpp"
#include "glint/baker/filter.hpp"
#include "glint/cubemap/cube.hpp"
#include "glint/runtime/renderer.hpp"
#include "glint/scene/scene.hpp"

namespace glint::probes {

struct BakedEnvironment {
  cube::Chain chain;     // level 0 from the map, the filter's levels baked
  size_t negatives = 0;  // texels with a negative channel, clamped to 0
  double seconds = 0.0;  // the bake
};

// Reads the map (any format glint bake reads) as `face_size`² faces and
// bakes `levels` levels with `filter` (its level mask and layout); false
// with `error` naming the file.
std::optional<BakedEnvironment> bake_environment(const scene::Environment& env, int face_size, int levels,
                                                 const bake::FilterOptions& filter, std::string& error);

// The environment's content hash, what a capture records it saw: its
// label and the bytes of every file it reads (none for a synthetic map);
// nothing, with `error`, when a file does not read.
std::optional<std::string> environment_hash(const scene::Environment& env, std::string& error);

// The scene's environment as captures and the truth see it (level 0 at its
// face size): nothing when the scene has none, false with `error` when it
// does not read.
bool background_of(const scene::Scene& scene, std::optional<BakedEnvironment>& out, std::string& error);

// What the environment shows along `dir`: level 0, bilinear; black without one.
glm::dvec3 environment_radiance(const cube::Chain* env, const glm::dvec3& dir);

// The world direction through the centre of pixel (x, y) (row 0 at the top)
// of a w×h image from `camera`, as Camera::view_proj projects it.
glm::dvec3 view_ray(const vk::Camera& camera, int width, int height, int x, int y);

// Every pixel no draw covered (`draw` per pixel, -1 for none) takes the
// environment seen through it; its alpha becomes 1.
void fill_background(ImageRGBA& color, const std::vector<int>& draw, const vk::Camera& camera, const cube::Chain& env);

}  // namespace glint::probes
