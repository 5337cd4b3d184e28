// The GL route for the GLSL 330 and GLSL ES 300 outputs (docs/verification.md,
// "Facts the checks rely on"): a headless OpenGL ES 3 or desktop 3.3 core
// context on Mesa through EGL's surfaceless platform, drawing the
// cross-compiled shaders into a float framebuffer so their pixels can be
// verified like the Vulkan ones.
#pragma once

#include <memory>
#include <string>

#include "glint/runtime/renderer.hpp"

namespace glint::gl {

class Context {
 public:
  // es: OpenGL ES 3.0 context, else desktop OpenGL 3.3 core. nullptr and
  // `error` when EGL or the API is unavailable.
  static std::unique_ptr<Context> create(bool es, std::string& error);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  const std::string& renderer() const { return renderer_; }
  bool es() const { return es_; }

 private:
  Context() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  bool es_ = true;
  std::string renderer_;
};

// Draws `d` (geometry, camera, lights, material, textures, environment) with
// the GL shader pair; the uniform layout comes from `d.reflection` (std140,
// identical to the SPIR-V's). Returns the colour image, row 0 at the top
// like the Vulkan frame. Throws std::runtime_error on GL errors.
ImageRGBA render(const Context& ctx, const vk::Draw& d, const std::string& vertex, const std::string& fragment);

}  // namespace glint::gl
