// Headless Vulkan context: instance (optionally with the Khronos validation
// layer), device selection by name or index, one graphics queue, a command
// pool, and helpers for memory types and one-shot submissions. Runs on any
// Vulkan 1.1+ device; lavapipe is the one everywhere here.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace glint::vk {

struct ContextOptions {
  bool validation = false;  // enable VK_LAYER_KHRONOS_validation and record its messages
  std::string device;       // "" = first device; a decimal index; or a substring of the name
};

class Context {
 public:
  // nullptr with `error` set when no usable device exists; the message
  // names the package to install when there is no driver at all.
  static std::unique_ptr<Context> create(const ContextOptions& options, std::string& error);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  const std::string& device_name() const { return device_name_; }
  bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }

  // Validation-layer warnings and errors seen so far (tests require none).
  const std::vector<std::string>& validation_messages() const { return messages_; }

  // Index of a memory type allowed by `type_bits` with all of `flags`.
  uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const;

  // Records into a fresh command buffer, submits, and waits.
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const;

  // Names of every device the loader reports, for --device and errors.
  static std::vector<std::string> list_devices(std::string& error);

 private:
  Context() = default;
  static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT type,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  std::string device_name_;
  std::vector<std::string> messages_;
};

// Throws std::runtime_error naming the call when a Vulkan call fails.
void check(VkResult r, const char* what);

// Records a layout transition of the colour mips 0..levels-1 and layers
// 0..layers-1 of `image`.
void image_barrier(VkCommandBuffer cb, VkImage image, VkImageLayout from, VkImageLayout to, VkAccessFlags src_access,
                   VkAccessFlags dst_access, VkPipelineStageFlags src_stage, VkPipelineStageFlags dst_stage,
                   uint32_t levels, uint32_t layers);

}  // namespace glint::vk
