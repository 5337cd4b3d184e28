// Draws a list of scene draws into one frame (colour, and optionally the
// AOVs the reference and the truth shade from) with one view-projection:
// a camera view or a cube face. Thin over the persistent vk::Renderer, so
// pipelines, meshes and cube maps are created once per run, not per frame.
#pragma once

#include <memory>
#include <vector>

#include <glm/mat4x4.hpp>

#include "glint/base/image.hpp"
#include "glint/probes/scene_setup.hpp"
#include "glint/probes/variants.hpp"
#include "glint/runtime/context.hpp"

namespace glint::probes {

struct FrameView {
  glm::mat4 view_proj{1.0f};  // Vulkan clip space
  glm::dvec3 eye{0.0};        // the shading eye E
  int width = 0, height = 0;
  bool aovs = false;
};

struct DrawItem {
  const SceneDraw* draw = nullptr;
  const CompiledVariant* variant = nullptr;
  const cube::Chain* environment = nullptr;  // reflective variants
  reference::ProbeValues probe;              // corrected variants
};

struct SceneFrame {
  ImageRGBA color;
  ImageRGBA position;        // xyz world position, w = coverage
  ImageRGBA normal;          // interpolated world normal
  ImageRGBA uv;
  std::vector<int> draw;     // per pixel: index into the draw list, -1 = background
  double seconds = 0.0;      // wall time of the frame on the device, read-back included
};

class FrameRenderer {
 public:
  explicit FrameRenderer(const vk::Context& ctx);
  ~FrameRenderer();
  SceneFrame render(const std::vector<DrawItem>& draws, const FrameView& view);
  // Drops the device copy of a chain whose contents changed (a new bounce).
  void forget(const cube::Chain* chain);
  const vk::Context& context() const { return ctx_; }

 private:
  const vk::Context& ctx_;
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace glint::probes
