#include "vk_objects.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace glint::vk::detail {

Buffer make_buffer(Owner& o, VkDeviceSize size, VkBufferUsageFlags usage, const void* data, bool keep_mapped) {
  Buffer b;
  b.size = std::max<VkDeviceSize>(size, 16);
  VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bi.size = b.size;
  bi.usage = usage;
  VkDevice dev = o.dev();
  check(vkCreateBuffer(dev, &bi, nullptr, &b.buffer), "vkCreateBuffer");
  VkBuffer buf = b.buffer;
  o.defer([dev, buf] { vkDestroyBuffer(dev, buf, nullptr); });
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(dev, b.buffer, &req);
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = o.ctx().memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                                   VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  check(vkAllocateMemory(dev, &ai, nullptr, &b.memory), "vkAllocateMemory");
  VkDeviceMemory mem = b.memory;
  o.defer([dev, mem] { vkFreeMemory(dev, mem, nullptr); });
  check(vkBindBufferMemory(dev, b.buffer, b.memory, 0), "vkBindBufferMemory");
  if (data || keep_mapped) {
    void* p;
    check(vkMapMemory(dev, b.memory, 0, VK_WHOLE_SIZE, 0, &p), "vkMapMemory");
    if (data) std::memcpy(p, data, size);
    if (keep_mapped) {
      b.mapped = p;
      o.defer([dev, mem] { vkUnmapMemory(dev, mem); });
    } else {
      vkUnmapMemory(dev, b.memory);
    }
  }
  return b;
}

Image make_image(Owner& o, VkFormat format, uint32_t w, uint32_t h, uint32_t levels, uint32_t layers,
                 VkImageUsageFlags usage, bool cube) {
  Image img;
  VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ci.flags = cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0;
  ci.imageType = VK_IMAGE_TYPE_2D;
  ci.format = format;
  ci.extent = {w, h, 1};
  ci.mipLevels = levels;
  ci.arrayLayers = layers;
  ci.samples = VK_SAMPLE_COUNT_1_BIT;
  ci.tiling = VK_IMAGE_TILING_OPTIMAL;
  ci.usage = usage;
  ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkDevice dev = o.dev();
  check(vkCreateImage(dev, &ci, nullptr, &img.image), "vkCreateImage");
  VkImage im = img.image;
  o.defer([dev, im] { vkDestroyImage(dev, im, nullptr); });
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(dev, img.image, &req);
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = o.ctx().memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  VkDeviceMemory mem;
  check(vkAllocateMemory(dev, &ai, nullptr, &mem), "vkAllocateMemory");
  o.defer([dev, mem] { vkFreeMemory(dev, mem, nullptr); });
  check(vkBindImageMemory(dev, img.image, mem, 0), "vkBindImageMemory");
  VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vi.image = img.image;
  vi.viewType = cube ? VK_IMAGE_VIEW_TYPE_CUBE : VK_IMAGE_VIEW_TYPE_2D;
  vi.format = format;
  const bool depth = format == kDepthFormat;
  vi.subresourceRange = {VkImageAspectFlags(depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0,
                         levels, 0, layers};
  check(vkCreateImageView(dev, &vi, nullptr, &img.view), "vkCreateImageView");
  VkImageView view = img.view;
  o.defer([dev, view] { vkDestroyImageView(dev, view, nullptr); });
  return img;
}

Image upload_texture(Owner& o, const std::vector<const std::vector<glm::vec4>*>& slices, uint32_t w, uint32_t h,
                     uint32_t levels, uint32_t layers, bool cube) {
  Image img = make_image(o, kColorFormat, w, h, levels, layers,
                         VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, cube);
  std::vector<glm::vec4> all;
  std::vector<VkBufferImageCopy> regions;
  for (uint32_t l = 0; l < levels; ++l)
    for (uint32_t f = 0; f < layers; ++f) {
      const auto& slice = *slices[l * layers + f];
      VkBufferImageCopy r{};
      r.bufferOffset = all.size() * sizeof(glm::vec4);
      r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, f, 1};
      r.imageExtent = {std::max(1u, w >> l), std::max(1u, h >> l), 1};
      regions.push_back(r);
      all.insert(all.end(), slice.begin(), slice.end());
    }
  // The staging buffer lives only as long as the upload.
  Owner staging_owner(o.ctx());
  Buffer staging = make_buffer(staging_owner, all.size() * sizeof(glm::vec4), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, all.data());
  o.ctx().submit_and_wait([&](VkCommandBuffer cb) {
    image_barrier(cb, img.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
                  VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                  levels, layers);
    vkCmdCopyBufferToImage(cb, staging.buffer, img.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           uint32_t(regions.size()), regions.data());
    image_barrier(cb, img.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                  VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                  VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, levels, layers);
  });
  return img;
}

VkSampler make_sampler(Owner& o, bool cube, uint32_t levels) {
  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.magFilter = si.minFilter = VK_FILTER_LINEAR;
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  const VkSamplerAddressMode mode = cube ? VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE : VK_SAMPLER_ADDRESS_MODE_REPEAT;
  si.addressModeU = si.addressModeV = si.addressModeW = mode;
  si.maxLod = float(levels);
  VkSampler sampler;
  VkDevice dev = o.dev();
  check(vkCreateSampler(dev, &si, nullptr, &sampler), "vkCreateSampler");
  o.defer([dev, sampler] { vkDestroySampler(dev, sampler, nullptr); });
  return sampler;
}

namespace {

// A single-sample attachment cleared at the start of the pass.
VkAttachmentDescription attachment(VkFormat format, VkAttachmentStoreOp store, VkImageLayout final_layout) {
  VkAttachmentDescription a{};
  a.format = format;
  a.samples = VK_SAMPLE_COUNT_1_BIT;
  a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  a.storeOp = store;
  a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  a.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  a.finalLayout = final_layout;
  return a;
}

}  // namespace

VkRenderPass make_render_pass(Owner& o, uint32_t color_count) {
  std::vector<VkAttachmentDescription> atts;
  std::vector<VkAttachmentReference> refs;
  for (uint32_t i = 0; i < color_count; ++i) {
    atts.push_back(attachment(kColorFormat, VK_ATTACHMENT_STORE_OP_STORE, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL));
    refs.push_back({i, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
  }
  atts.push_back(
      attachment(kDepthFormat, VK_ATTACHMENT_STORE_OP_DONT_CARE, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL));
  VkAttachmentReference depth_ref{color_count, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = color_count;
  sub.pColorAttachments = refs.data();
  sub.pDepthStencilAttachment = &depth_ref;
  // In: the previous frame's read-back copy and depth use of the same images
  // are done before this frame clears them. Out: the read-back copy waits
  // for the colour writes.
  VkSubpassDependency deps[2] = {};
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT;
  deps[0].srcAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                          VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  deps[1].srcSubpass = 0;
  deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkRenderPassCreateInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rp.attachmentCount = uint32_t(atts.size());
  rp.pAttachments = atts.data();
  rp.subpassCount = 1;
  rp.pSubpasses = &sub;
  rp.dependencyCount = 2;
  rp.pDependencies = deps;
  VkRenderPass pass;
  VkDevice dev = o.dev();
  check(vkCreateRenderPass(dev, &rp, nullptr, &pass), "vkCreateRenderPass");
  o.defer([dev, pass] { vkDestroyRenderPass(dev, pass, nullptr); });
  return pass;
}

void check_target(const Context& ctx, int w, int h) {
  if (w <= 0 || h <= 0 || w > 8192 || h > 8192)
    throw std::runtime_error(fmt::format("render: size {}x{} outside 1..8192", w, h));
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(ctx.physical_device(), &props);
  const auto& lim = props.limits;
  const uint32_t max_w = std::min(lim.maxImageDimension2D, lim.maxFramebufferWidth);
  const uint32_t max_h = std::min(lim.maxImageDimension2D, lim.maxFramebufferHeight);
  if (uint32_t(w) > max_w || uint32_t(h) > max_h)
    throw std::runtime_error(fmt::format("{}x{} exceeds this device's limit of {}x{}", w, h, max_w, max_h));
  VkFormatProperties fp;
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), kColorFormat, &fp);
  const VkFormatFeatureFlags need = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
                                    VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  if ((fp.optimalTilingFeatures & need) != need)
    throw std::runtime_error("this device cannot render to and linearly filter RGBA32F images, which verification needs");
}

}  // namespace glint::vk::detail
