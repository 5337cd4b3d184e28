#include "glint/runtime/renderer.hpp"

#include <stdexcept>

#include <fmt/format.h>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

#include "glint/runtime/scene_renderer.hpp"
#include "vk_objects.hpp"

namespace glint::vk {

glm::mat4 Camera::view_proj(int width, int height) const {
  glm::mat4 view = glm::lookAtRH(glm::vec3(eye), glm::vec3(target), glm::vec3(up));
  glm::mat4 proj = glm::perspectiveRH_ZO(float(glm::radians(fov_degrees)), float(width) / float(height), float(near), float(far));
  proj[1][1] *= -1.0f;  // Vulkan's clip-space y points down
  return proj * view;
}

FrameValues frame_values(const Draw& d, const glm::mat4& view_proj) {
  FrameValues f;
  f.model = d.model;
  f.view_proj = view_proj;
  f.eye = d.eye();
  f.lights = d.lights;
  f.environment_lod = d.environment ? d.environment->gloss_lod() : GlossLod::linear(1);
  f.probe = d.probe;
  return f;
}

// One draw is a one-draw frame of a renderer that lives for this call, so
// there is a single drawing path; everything is uploaded and built again
// each call (a persistent Renderer keeps it).
Frame render(const Context& ctx, const Draw& d) {
  if (!d.mesh || d.mesh->indices.empty()) throw std::runtime_error("render: no mesh");
  detail::check_target(ctx, d.width, d.height);
  Renderer r(ctx);
  FrameDraw fd;
  fd.program = r.program(d.vertex, d.fragment, d.reflection);
  fd.mesh = r.upload(*d.mesh);
  fd.model = d.model;
  fd.material = d.material;
  fd.material_block = d.material_block;
  fd.lights = d.lights;
  fd.probe = d.probe;
  // Upload only what the variant samples; a missing input is reported by
  // render_frame, naming the sampler.
  static const char* kTerms[] = {"ambient", "diffuse", "specular", "emissive"};
  for (const auto& smp : d.reflection["samplers"]) {
    const std::string name = smp["name"];
    if (name == "environment" && d.environment && !fd.environment) fd.environment = r.upload(*d.environment);
    if (name == "probe_distance" && d.probe.inverse_distance && !fd.probe_distance)
      fd.probe_distance = r.upload(*d.probe.inverse_distance);
    for (size_t t = 0; t < 4; ++t)
      if (name == fmt::format("{}_texture", kTerms[t]) && d.textures[t] && !fd.textures[t])
        fd.textures[t] = r.upload(*d.textures[t]);
  }
  FrameDesc frame;
  frame.width = d.width;
  frame.height = d.height;
  frame.view_proj = d.camera.view_proj(d.width, d.height);
  frame.eye = d.eye();
  frame.aovs = d.aovs;
  frame.draws.push_back(std::move(fd));
  return r.render_frame(frame);
}

}  // namespace glint::vk
