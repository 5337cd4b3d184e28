// Internal to glint_runtime: the Vulkan object helpers the renderer builds
// from (buffers, images, uploads, samplers, render passes), each recorded in
// an Owner that destroys what it holds in reverse order. Not installed.
#pragma once

#include <functional>
#include <vector>

#include <glm/vec4.hpp>

#include "glint/runtime/context.hpp"

namespace glint::vk::detail {

constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// Owns Vulkan objects and destroys them in reverse order of creation. It does
// not wait for the device: whoever destroys an Owner makes sure the GPU is
// done with its objects (the renderer's frames are synchronous).
class Owner {
 public:
  explicit Owner(const Context& ctx) : ctx_(ctx) {}
  ~Owner() {
    for (auto it = cleanups_.rbegin(); it != cleanups_.rend(); ++it) (*it)();
  }
  Owner(const Owner&) = delete;
  Owner& operator=(const Owner&) = delete;
  void defer(std::function<void()> f) { cleanups_.push_back(std::move(f)); }
  VkDevice dev() const { return ctx_.device(); }
  const Context& ctx() const { return ctx_; }
  size_t size() const { return cleanups_.size(); }  // objects held (for leak counters)

 private:
  const Context& ctx_;
  std::vector<std::function<void()>> cleanups_;
};

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // set when created with `keep_mapped`
};

// A host-visible, coherent buffer of at least 16 bytes, filled from `data`
// when given; `keep_mapped` leaves it mapped until the Owner goes.
Buffer make_buffer(Owner& o, VkDeviceSize size, VkBufferUsageFlags usage, const void* data = nullptr,
                   bool keep_mapped = false);

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
};

Image make_image(Owner& o, VkFormat format, uint32_t w, uint32_t h, uint32_t levels, uint32_t layers,
                 VkImageUsageFlags usage, bool cube);

// Uploads float RGBA data (levels x layers slices, level-major, tightly
// packed) into a sampled image left in SHADER_READ_ONLY_OPTIMAL.
Image upload_texture(Owner& o, const std::vector<const std::vector<glm::vec4>*>& slices, uint32_t w, uint32_t h,
                     uint32_t levels, uint32_t layers, bool cube);

// Linear filtering; cubes clamp to the edge (seamless across faces in
// Vulkan), 2D textures repeat.
VkSampler make_sampler(Owner& o, bool cube, uint32_t levels);

// A render pass of `color_count` RGBA32F attachments plus a D32 depth
// buffer, all cleared; colours end in TRANSFER_SRC for the read-back.
VkRenderPass make_render_pass(Owner& o, uint32_t color_count);

// Throws when a w x h RGBA32F target is outside 1..8192 or this device's
// limits, or when the device cannot render to and filter RGBA32F.
void check_target(const Context& ctx, int w, int h);

}  // namespace glint::vk::detail
