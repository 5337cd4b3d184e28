// Offscreen renderer: one draw of one compiled variant into a float colour
// target, plus a second pass of the same geometry that writes the AOVs
// (world position, interpolated normal, UV, coverage) the CPU reference
// shades from. Draws, targets and inputs are plain values.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include "glint/compiler/shader_tools.hpp"
#include "glint/cubemap/cube.hpp"
#include "glint/base/image.hpp"
#include "glint/reference/shading.hpp"
#include "glint/runtime/context.hpp"
#include "glint/runtime/mesh.hpp"
#include "glint/runtime/uniforms.hpp"

namespace glint::vk {

using glint::ImageRGBA;

struct Camera {
  glm::dvec3 eye{0.0, 0.0, 3.0};
  glm::dvec3 target{0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fov_degrees = 45.0;
  // Clip planes in metres; a scene view sets them from the scene's bounds.
  double near = 0.05, far = 100.0;
  // Vulkan clip space (y down, depth 0..1) for a width/height viewport.
  glm::mat4 view_proj(int width, int height) const;
};

struct Draw {
  const Mesh* mesh = nullptr;
  glm::mat4 model{1.0f};
  Camera camera;
  // The eye E the shading uses; unset: the camera's. Set apart from the
  // camera only to test degenerate views (an eye on the surface).
  std::optional<glm::dvec3> shading_eye;
  glm::dvec3 eye() const { return shading_eye.value_or(camera.eye); }
  int width = 64, height = 64;
  std::vector<reference::PointLight> lights;
  // The compiled variant: its two SPIR-V modules and its reflection JSON.
  SpirvWords vertex, fragment;
  nlohmann::json reflection;
  reference::MaterialValues material;
  // The Material block packed ahead (from a package); unset: from `material`.
  std::optional<std::vector<unsigned char>> material_block;
  // The probe the draw's corrected reflection uses: C, the proxy, and the
  // inverse-distance cube for `depth` (bound as `probe_distance`).
  reference::ProbeValues probe;
  std::array<const ImageRGBA*, 4> textures{};  // per Term, for textured inputs
  const cube::Chain* environment = nullptr;
  bool aovs = true;  // also draw the AOV pass (verification and --aov need it)
};

// A rendered frame, row 0 first. The AOV images (empty without the AOV
// pass) come from a second pass over the same draws with the same depth
// test, so each covered pixel holds the nearest draw's values.
struct Frame {
  ImageRGBA color;     // the variant's output; alpha 0 where nothing was drawn
  ImageRGBA position;  // xyz world position, w = coverage (1 or 0)
  ImageRGBA normal;    // xyz interpolated (unnormalised) world normal, w = coverage
  // xy texture coordinates; z = index of the draw in its frame + 1, exact as
  // a float up to 2^24 draws (0 = background; 1 for vk::render); w = coverage.
  ImageRGBA uv;
};

// The per-draw uniform values of `d` with the given clip-space transform
// (Vulkan's from Camera::view_proj, or another API's).
FrameValues frame_values(const Draw& d, const glm::mat4& view_proj);

// Renders one draw: a one-draw frame of a Renderer (scene_renderer.hpp)
// made for this call, so every object is built again. Throws
// std::runtime_error on a Vulkan failure or when the reflection asks for
// something the renderer cannot provide.
Frame render(const Context& ctx, const Draw& draw);

}  // namespace glint::vk
