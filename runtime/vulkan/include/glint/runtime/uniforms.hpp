// Fills uniform blocks from a variant's reflection JSON: member names and
// offsets come from the compiled module, so no hand-kept struct can drift
// from the shader.
#pragma once

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "glint/cubemap/cube.hpp"
#include "glint/reference/shading.hpp"

namespace glint::vk {

struct FrameValues {
  glm::mat4 model{1.0f};
  glm::mat4 view_proj{1.0f};
  glm::dvec3 eye{0.0};
  std::vector<reference::PointLight> lights;
  GlossLod environment_lod = GlossLod::linear(1);  // the bound environment's (cube.hpp)
  reference::ProbeValues probe;  // the Probe block (docs/binding-model.md)
};

// Bytes of one uniform block (`block` is an entry of "uniform_blocks").
// Every member the block declares must be known; an unknown one is an error
// (returned in `error`), never silently left zero.
std::vector<unsigned char> fill_block(const nlohmann::json& block, const FrameValues& frame,
                                      const reference::MaterialValues& material, std::string& error);

}  // namespace glint::vk
