#include "glint/runtime/renderer.hpp"

#include <cstring>
#include <functional>
#include <map>
#include <stdexcept>

#include <fmt/format.h>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

#include "glint/compiler/reflection.hpp"
#include "glint/runtime/uniforms.hpp"

namespace glint::vk {

glm::mat4 Camera::view_proj(int width, int height) const {
  glm::mat4 view = glm::lookAtRH(glm::vec3(eye), glm::vec3(target), glm::vec3(up));
  glm::mat4 proj = glm::perspectiveRH_ZO(float(glm::radians(fov_degrees)), float(width) / float(height), 0.05f, 100.0f);
  proj[1][1] *= -1.0f;  // Vulkan's clip-space y points down
  return proj * view;
}

FrameValues frame_values(const Draw& d, const glm::mat4& view_proj) {
  FrameValues f;
  f.model = d.model;
  f.view_proj = view_proj;
  f.eye = d.eye();
  f.lights = d.lights;
  f.environment_levels = d.environment ? d.environment->level_count() : 1;
  f.probe = d.probe;
  return f;
}

namespace {

using json = nlohmann::json;
constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// Owns every Vulkan object of one render and destroys them in reverse order.
class Scope {
 public:
  explicit Scope(const Context& ctx) : ctx_(ctx) {}
  ~Scope() {
    vkDeviceWaitIdle(ctx_.device());
    for (auto it = cleanups_.rbegin(); it != cleanups_.rend(); ++it) (*it)();
  }
  void defer(std::function<void()> f) { cleanups_.push_back(std::move(f)); }
  VkDevice dev() const { return ctx_.device(); }
  const Context& ctx() const { return ctx_; }

 private:
  const Context& ctx_;
  std::vector<std::function<void()>> cleanups_;
};

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
};

Buffer make_buffer(Scope& s, VkDeviceSize size, VkBufferUsageFlags usage, const void* data = nullptr) {
  Buffer b;
  b.size = std::max<VkDeviceSize>(size, 16);
  VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bi.size = b.size;
  bi.usage = usage;
  check(vkCreateBuffer(s.dev(), &bi, nullptr, &b.buffer), "vkCreateBuffer");
  VkDevice dev = s.dev();
  VkBuffer buf = b.buffer;
  s.defer([dev, buf] { vkDestroyBuffer(dev, buf, nullptr); });
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(s.dev(), b.buffer, &req);
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = s.ctx().memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                                  VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  check(vkAllocateMemory(s.dev(), &ai, nullptr, &b.memory), "vkAllocateMemory");
  VkDeviceMemory mem = b.memory;
  s.defer([dev, mem] { vkFreeMemory(dev, mem, nullptr); });
  check(vkBindBufferMemory(s.dev(), b.buffer, b.memory, 0), "vkBindBufferMemory");
  if (data) {
    void* p;
    check(vkMapMemory(s.dev(), b.memory, 0, size, 0, &p), "vkMapMemory");
    std::memcpy(p, data, size);
    vkUnmapMemory(s.dev(), b.memory);
  }
  return b;
}

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
};

Image make_image(Scope& s, VkFormat format, uint32_t w, uint32_t h, uint32_t levels, uint32_t layers,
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
  check(vkCreateImage(s.dev(), &ci, nullptr, &img.image), "vkCreateImage");
  VkDevice dev = s.dev();
  VkImage im = img.image;
  s.defer([dev, im] { vkDestroyImage(dev, im, nullptr); });
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(s.dev(), img.image, &req);
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = s.ctx().memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  VkDeviceMemory mem;
  check(vkAllocateMemory(s.dev(), &ai, nullptr, &mem), "vkAllocateMemory");
  s.defer([dev, mem] { vkFreeMemory(dev, mem, nullptr); });
  check(vkBindImageMemory(s.dev(), img.image, mem, 0), "vkBindImageMemory");
  VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vi.image = img.image;
  vi.viewType = cube ? VK_IMAGE_VIEW_TYPE_CUBE : VK_IMAGE_VIEW_TYPE_2D;
  vi.format = format;
  const bool depth = format == kDepthFormat;
  vi.subresourceRange = {VkImageAspectFlags(depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0,
                         levels, 0, layers};
  check(vkCreateImageView(s.dev(), &vi, nullptr, &img.view), "vkCreateImageView");
  VkImageView view = img.view;
  s.defer([dev, view] { vkDestroyImageView(dev, view, nullptr); });
  return img;
}


// Uploads float RGBA data (levels x layers, tightly packed) into a sampled image.
Image upload_texture(Scope& s, const std::vector<std::vector<glm::vec4>>& slices, uint32_t size_w, uint32_t size_h,
                     uint32_t levels, uint32_t layers, bool cube) {
  Image img = make_image(s, kColorFormat, size_w, size_h, levels, layers,
                         VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, cube);
  std::vector<glm::vec4> all;
  std::vector<VkBufferImageCopy> regions;
  for (uint32_t l = 0; l < levels; ++l)
    for (uint32_t f = 0; f < layers; ++f) {
      const auto& slice = slices[l * layers + f];
      VkBufferImageCopy r{};
      r.bufferOffset = all.size() * sizeof(glm::vec4);
      r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, f, 1};
      r.imageExtent = {std::max(1u, size_w >> l), std::max(1u, size_h >> l), 1};
      regions.push_back(r);
      all.insert(all.end(), slice.begin(), slice.end());
    }
  Buffer staging = make_buffer(s, all.size() * sizeof(glm::vec4), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, all.data());
  s.ctx().submit_and_wait([&](VkCommandBuffer cb) {
    image_barrier(cb, img.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
            VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, levels,
            layers);
    vkCmdCopyBufferToImage(cb, staging.buffer, img.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           uint32_t(regions.size()), regions.data());
    image_barrier(cb, img.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
            VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
            VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, levels, layers);
  });
  return img;
}

VkSampler make_sampler(Scope& s, bool cube, uint32_t levels) {
  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.magFilter = si.minFilter = VK_FILTER_LINEAR;
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  const VkSamplerAddressMode mode = cube ? VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE : VK_SAMPLER_ADDRESS_MODE_REPEAT;
  si.addressModeU = si.addressModeV = si.addressModeW = mode;
  si.maxLod = float(levels);
  VkSampler sampler;
  check(vkCreateSampler(s.dev(), &si, nullptr, &sampler), "vkCreateSampler");
  VkDevice dev = s.dev();
  s.defer([dev, sampler] { vkDestroySampler(dev, sampler, nullptr); });
  return sampler;
}

VkShaderModule make_module(Scope& s, const SpirvWords& words) {
  VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  ci.codeSize = words.size() * 4;
  ci.pCode = words.data();
  VkShaderModule m;
  check(vkCreateShaderModule(s.dev(), &ci, nullptr, &m), "vkCreateShaderModule");
  VkDevice dev = s.dev();
  s.defer([dev, m] { vkDestroyShaderModule(dev, m, nullptr); });
  return m;
}

VkShaderStageFlags stages_of(const json& entry) {
  VkShaderStageFlags f = 0;
  for (const auto& st : entry["stages"]) f |= st == "vert" ? VK_SHADER_STAGE_VERTEX_BIT : VK_SHADER_STAGE_FRAGMENT_BIT;
  return f;
}

// One render target set: colour attachments (RGBA32F), a depth buffer, the
// render pass and framebuffer, and host buffers to read the colours back.
struct Target {
  std::vector<Image> colors;
  std::vector<Buffer> readback;
  VkRenderPass pass = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
};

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

Target make_target(Scope& s, uint32_t w, uint32_t h, uint32_t color_count) {
  Target t;
  std::vector<VkAttachmentDescription> atts;
  std::vector<VkAttachmentReference> refs;
  std::vector<VkImageView> views;
  for (uint32_t i = 0; i < color_count; ++i) {
    t.colors.push_back(make_image(s, kColorFormat, w, h, 1, 1,
                                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, false));
    t.readback.push_back(make_buffer(s, VkDeviceSize(w) * h * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT));
    atts.push_back(attachment(kColorFormat, VK_ATTACHMENT_STORE_OP_STORE, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL));
    refs.push_back({i, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
    views.push_back(t.colors.back().view);
  }
  Image depth = make_image(s, kDepthFormat, w, h, 1, 1, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, false);
  atts.push_back(attachment(kDepthFormat, VK_ATTACHMENT_STORE_OP_DONT_CARE, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL));
  views.push_back(depth.view);
  VkAttachmentReference depth_ref{color_count, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = color_count;
  sub.pColorAttachments = refs.data();
  sub.pDepthStencilAttachment = &depth_ref;
  VkSubpassDependency dep{};
  dep.srcSubpass = 0;
  dep.dstSubpass = VK_SUBPASS_EXTERNAL;
  dep.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dep.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  dep.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  dep.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkRenderPassCreateInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rp.attachmentCount = uint32_t(atts.size());
  rp.pAttachments = atts.data();
  rp.subpassCount = 1;
  rp.pSubpasses = &sub;
  rp.dependencyCount = 1;
  rp.pDependencies = &dep;
  check(vkCreateRenderPass(s.dev(), &rp, nullptr, &t.pass), "vkCreateRenderPass");
  VkDevice dev = s.dev();
  VkRenderPass pass = t.pass;
  s.defer([dev, pass] { vkDestroyRenderPass(dev, pass, nullptr); });
  VkFramebufferCreateInfo fi{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fi.renderPass = t.pass;
  fi.attachmentCount = uint32_t(views.size());
  fi.pAttachments = views.data();
  fi.width = w;
  fi.height = h;
  fi.layers = 1;
  check(vkCreateFramebuffer(s.dev(), &fi, nullptr, &t.framebuffer), "vkCreateFramebuffer");
  VkFramebuffer fb = t.framebuffer;
  s.defer([dev, fb] { vkDestroyFramebuffer(dev, fb, nullptr); });
  return t;
}

struct Pipeline {
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> sets;
  std::vector<uint32_t> vertex_locations;  // vertex inputs the shader reads
};

// Builds a pipeline and its descriptor sets for one shader pair, entirely
// from the pair's reflection JSON.
Pipeline make_pipeline(Scope& s, const Draw& d, const SpirvWords& vs, const SpirvWords& fs, const json& refl,
                       const Target& target, uint32_t color_count,
                       const std::function<void(const json&, VkDescriptorImageInfo&)>& bind_sampler) {
  Pipeline p;
  VkDevice dev = s.dev();
  const int set_count = [&] {
    int n = 0;
    for (const char* kind : {"uniform_blocks", "samplers"})
      for (const auto& e : refl[kind]) n = std::max(n, e["set"].get<int>() + 1);
    return n;
  }();
  // Descriptor pool sized for this pipeline alone.
  uint32_t ubo_count = uint32_t(refl["uniform_blocks"].size()), sampler_count = uint32_t(refl["samplers"].size());
  std::vector<VkDescriptorPoolSize> sizes;
  if (ubo_count) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, ubo_count});
  if (sampler_count) sizes.push_back({VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, sampler_count});
  VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pi.maxSets = uint32_t(std::max(set_count, 1));
  pi.poolSizeCount = uint32_t(sizes.size());
  pi.pPoolSizes = sizes.data();
  VkDescriptorPool pool;
  check(vkCreateDescriptorPool(dev, &pi, nullptr, &pool), "vkCreateDescriptorPool");
  s.defer([dev, pool] { vkDestroyDescriptorPool(dev, pool, nullptr); });

  std::vector<VkDescriptorSetLayout> layouts;
  for (int set = 0; set < set_count; ++set) {
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (const auto& b : refl["uniform_blocks"])
      if (b["set"] == set)
        bindings.push_back({b["binding"], VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages_of(b), nullptr});
    for (const auto& b : refl["samplers"])
      if (b["set"] == set)
        bindings.push_back({b["binding"], VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, stages_of(b), nullptr});
    VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    li.bindingCount = uint32_t(bindings.size());
    li.pBindings = bindings.data();
    VkDescriptorSetLayout l;
    check(vkCreateDescriptorSetLayout(dev, &li, nullptr, &l), "vkCreateDescriptorSetLayout");
    s.defer([dev, l] { vkDestroyDescriptorSetLayout(dev, l, nullptr); });
    layouts.push_back(l);
  }
  VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  pli.setLayoutCount = uint32_t(layouts.size());
  pli.pSetLayouts = layouts.data();
  check(vkCreatePipelineLayout(dev, &pli, nullptr, &p.layout), "vkCreatePipelineLayout");
  VkPipelineLayout pl = p.layout;
  s.defer([dev, pl] { vkDestroyPipelineLayout(dev, pl, nullptr); });
  p.sets.resize(layouts.size());
  if (!layouts.empty()) {
    VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    ai.descriptorPool = pool;
    ai.descriptorSetCount = uint32_t(layouts.size());
    ai.pSetLayouts = layouts.data();
    check(vkAllocateDescriptorSets(dev, &ai, p.sets.data()), "vkAllocateDescriptorSets");
  }

  // Uniform values, written through the reflection's offsets.
  const FrameValues frame = frame_values(d, d.camera.view_proj(d.width, d.height));
  std::vector<VkDescriptorBufferInfo> buffer_infos(ubo_count);
  std::vector<VkDescriptorImageInfo> image_infos(sampler_count);
  std::vector<VkWriteDescriptorSet> writes;
  size_t bi = 0, ii = 0;
  for (const auto& b : refl["uniform_blocks"]) {
    std::string error;
    std::vector<unsigned char> bytes = fill_block(b, frame, d.material, error);
    if (!error.empty()) throw std::runtime_error(error);
    Buffer ub = make_buffer(s, bytes.size(), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, bytes.data());
    buffer_infos[bi] = {ub.buffer, 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = p.sets[b["set"].get<size_t>()];
    w.dstBinding = b["binding"];
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    w.pBufferInfo = &buffer_infos[bi++];
    writes.push_back(w);
  }
  for (const auto& smp : refl["samplers"]) {
    bind_sampler(smp, image_infos[ii]);
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = p.sets[smp["set"].get<size_t>()];
    w.dstBinding = smp["binding"];
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w.pImageInfo = &image_infos[ii++];
    writes.push_back(w);
  }
  vkUpdateDescriptorSets(dev, uint32_t(writes.size()), writes.data(), 0, nullptr);

  // Vertex inputs: only the attributes the shader declares, one buffer each.
  std::vector<VkVertexInputBindingDescription> vb;
  std::vector<VkVertexInputAttributeDescription> va;
  // Attributes are matched by name, since a round-tripped module (HLSL or
  // GLSL 330 through glslang) may number its inputs differently.
  for (const auto& in : refl["vertex_inputs"]) {
    const uint32_t loc = in["location"];
    const std::string name = in["name"];
    auto ends_with = [&](std::string_view suffix) {
      return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    uint32_t attr = ends_with("position") ? 0u : ends_with("normal") ? 1u : ends_with("uv") ? 2u : 99u;
    if (attr == 99u) throw std::runtime_error(fmt::format("unknown vertex input '{}'", name));
    uint32_t binding = uint32_t(vb.size());
    vb.push_back({binding, attr == 2 ? 8u : 12u, VK_VERTEX_INPUT_RATE_VERTEX});
    va.push_back({loc, binding, attr == 2 ? VK_FORMAT_R32G32_SFLOAT : VK_FORMAT_R32G32B32_SFLOAT, 0});
    p.vertex_locations.push_back(attr);
  }
  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vi.vertexBindingDescriptionCount = uint32_t(vb.size());
  vi.pVertexBindingDescriptions = vb.data();
  vi.vertexAttributeDescriptionCount = uint32_t(va.size());
  vi.pVertexAttributeDescriptions = va.data();
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkViewport viewport{0, 0, float(d.width), float(d.height), 0, 1};
  VkRect2D scissor{{0, 0}, {uint32_t(d.width), uint32_t(d.height)}};
  VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = 1;
  vp.pViewports = &viewport;
  vp.scissorCount = 1;
  vp.pScissors = &scissor;
  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.cullMode = VK_CULL_MODE_NONE;  // both sides: winding never hides a test
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  rs.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  ds.depthTestEnable = VK_TRUE;
  ds.depthWriteEnable = VK_TRUE;
  ds.depthCompareOp = VK_COMPARE_OP_LESS;
  std::vector<VkPipelineColorBlendAttachmentState> blend(color_count);
  for (auto& b : blend) b.colorWriteMask = 0xf;
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = color_count;
  cb.pAttachments = blend.data();
  VkPipelineShaderStageCreateInfo st[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                           {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  st[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  st[0].module = make_module(s, vs);
  st[0].pName = "main";
  st[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  st[1].module = make_module(s, fs);
  st[1].pName = "main";
  VkGraphicsPipelineCreateInfo gi{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  gi.stageCount = 2;
  gi.pStages = st;
  gi.pVertexInputState = &vi;
  gi.pInputAssemblyState = &ia;
  gi.pViewportState = &vp;
  gi.pRasterizationState = &rs;
  gi.pMultisampleState = &ms;
  gi.pDepthStencilState = &ds;
  gi.pColorBlendState = &cb;
  gi.layout = p.layout;
  gi.renderPass = target.pass;
  check(vkCreateGraphicsPipelines(dev, VK_NULL_HANDLE, 1, &gi, nullptr, &p.pipeline), "vkCreateGraphicsPipelines");
  VkPipeline pipe = p.pipeline;
  s.defer([dev, pipe] { vkDestroyPipeline(dev, pipe, nullptr); });
  return p;
}

// The AOV pass: same transform as every variant, writing the rasterised
// inputs the reference shades from.
const std::pair<SpirvWords, SpirvWords>& aov_shaders() {
  static const std::pair<SpirvWords, SpirvWords> modules = [] {
    const char* vs = R"(#version 450
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(set = 0, binding = 0, std140) uniform Transform { mat4 model; mat4 view_proj; mat4 normal_matrix; } transform;
layout(location = 0) out vec3 v_position;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec2 v_uv;
void main() {
    vec4 world = transform.model * vec4(in_position, 1.0);
    v_position = world.xyz;
    v_normal = mat3(transform.normal_matrix) * in_normal;
    v_uv = in_uv;
    gl_Position = transform.view_proj * world;
})";
    const char* fs = R"(#version 450
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv;
layout(location = 0) out vec4 out_position;
layout(location = 1) out vec4 out_normal;
layout(location = 2) out vec4 out_uv;
void main() {
    out_position = vec4(v_position, 1.0);
    out_normal = vec4(v_normal, 1.0);
    out_uv = vec4(v_uv, 0.0, 1.0);
})";
    auto v = compile_glsl_to_spirv(vs, Stage::vertex);
    auto f = compile_glsl_to_spirv(fs, Stage::fragment);
    if (!v.ok || !f.ok) throw std::runtime_error("AOV shaders failed to compile: " + v.log + f.log);
    return std::pair{v.words, f.words};
  }();
  return modules;
}

ImageRGBA read_image(Scope& s, const Buffer& b, int w, int h) {
  ImageRGBA img;
  img.width = w;
  img.height = h;
  img.pixels.resize(size_t(w) * size_t(h));
  void* p;
  check(vkMapMemory(s.dev(), b.memory, 0, VkDeviceSize(w) * h * 16, 0, &p), "vkMapMemory");
  std::memcpy(img.pixels.data(), p, img.pixels.size() * 16);
  vkUnmapMemory(s.dev(), b.memory);
  return img;
}

}  // namespace

Frame render(const Context& ctx, const Draw& d) {
  if (!d.mesh || d.mesh->indices.empty()) throw std::runtime_error("render: no mesh");
  if (d.width <= 0 || d.height <= 0 || d.width > 8192 || d.height > 8192)
    throw std::runtime_error(fmt::format("render: size {}x{} outside 1..8192", d.width, d.height));
  {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(ctx.physical_device(), &props);
    const auto& lim = props.limits;
    if (uint32_t(d.width) > std::min(lim.maxImageDimension2D, lim.maxFramebufferWidth) ||
        uint32_t(d.height) > std::min(lim.maxImageDimension2D, lim.maxFramebufferHeight))
      throw std::runtime_error(fmt::format("{}x{} exceeds this device's limit of {}x{}", d.width, d.height,
                                           std::min(lim.maxImageDimension2D, lim.maxFramebufferWidth),
                                           std::min(lim.maxImageDimension2D, lim.maxFramebufferHeight)));
    if (d.environment && uint32_t(d.environment->size()) > lim.maxImageDimensionCube)
      throw std::runtime_error(fmt::format("cube faces of {} exceed this device's limit of {}", d.environment->size(),
                                           lim.maxImageDimensionCube));
    VkFormatProperties fp;
    vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), kColorFormat, &fp);
    const VkFormatFeatureFlags need = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
                                      VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
    if ((fp.optimalTilingFeatures & need) != need)
      throw std::runtime_error("this device cannot render to and linearly filter RGBA32F images, which verification needs");
  }
  Scope s(ctx);
  const uint32_t w = uint32_t(d.width), h = uint32_t(d.height);

  // Textures and environment, uploaded once for this draw.
  std::map<std::string, std::pair<VkImageView, VkSampler>> samplers;
  static const char* kTerms[] = {"ambient", "diffuse", "specular", "emissive"};
  for (const auto& smp : d.reflection["samplers"]) {
    const std::string name = smp["name"];
    if (name == "environment" || name == "probe_distance") {
      const cube::Chain* chain = name == "environment" ? d.environment : d.probe.inverse_distance;
      if (!chain) throw std::runtime_error(fmt::format("the variant samples {} but none was given", name));
      const cube::Chain& env = *chain;
      std::vector<std::vector<glm::vec4>> slices;
      for (const auto& lv : env.levels)
        for (const auto& face : lv.faces) slices.push_back(face);
      Image img = upload_texture(s, slices, uint32_t(env.size()), uint32_t(env.size()), uint32_t(env.level_count()), 6, true);
      samplers[name] = {img.view, make_sampler(s, true, uint32_t(env.level_count()))};
      continue;
    }
    bool found = false;
    for (int t = 0; t < 4 && !found; ++t)
      if (name == fmt::format("{}_texture", kTerms[t])) {
        const ImageRGBA* tex = d.textures[size_t(t)];
        if (!tex) throw std::runtime_error(fmt::format("the variant samples {} but no texture was given", name));
        Image img = upload_texture(s, {tex->pixels}, uint32_t(tex->width), uint32_t(tex->height), 1, 1, false);
        samplers[name] = {img.view, make_sampler(s, false, 1)};
        found = true;
      }
    if (!found) throw std::runtime_error(fmt::format("unknown sampler '{}' in reflection", name));
  }
  auto bind = [&](const json& smp, VkDescriptorImageInfo& info) {
    auto& [view, sampler] = samplers.at(smp["name"].get<std::string>());
    info = {sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  };

  // Geometry: one buffer per attribute, so each pipeline binds what it reads.
  const Mesh& m = *d.mesh;
  Buffer attr[3] = {
      make_buffer(s, m.positions.size() * 12, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, m.positions.data()),
      make_buffer(s, m.normals.size() * 12, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, m.normals.data()),
      make_buffer(s, m.uvs.size() * 8, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, m.uvs.data())};
  Buffer index = make_buffer(s, m.indices.size() * 4, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, m.indices.data());

  Target shaded = make_target(s, w, h, 1);
  Pipeline variant = make_pipeline(s, d, d.vertex, d.fragment, d.reflection, shaded, 1, bind);
  Target aov;
  Pipeline aov_pipe;
  if (d.aovs) {
    aov = make_target(s, w, h, 3);
    const auto& [aov_vs, aov_fs] = aov_shaders();
    aov_pipe = make_pipeline(s, d, aov_vs, aov_fs, reflect_variant(aov_vs, aov_fs), aov, 3, bind);
  }

  ctx.submit_and_wait([&](VkCommandBuffer cb) {
    auto pass = [&](const Target& t, const Pipeline& p, uint32_t colors) {
      std::vector<VkClearValue> clears(colors + 1);
      for (uint32_t i = 0; i < colors; ++i) clears[i].color = {{0, 0, 0, 0}};
      clears[colors].depthStencil = {1.0f, 0};
      VkRenderPassBeginInfo bi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
      bi.renderPass = t.pass;
      bi.framebuffer = t.framebuffer;
      bi.renderArea = {{0, 0}, {w, h}};
      bi.clearValueCount = uint32_t(clears.size());
      bi.pClearValues = clears.data();
      vkCmdBeginRenderPass(cb, &bi, VK_SUBPASS_CONTENTS_INLINE);
      vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, p.pipeline);
      if (!p.sets.empty())
        vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout, 0, uint32_t(p.sets.size()),
                                p.sets.data(), 0, nullptr);
      for (uint32_t b = 0; b < p.vertex_locations.size(); ++b) {
        VkDeviceSize zero = 0;
        vkCmdBindVertexBuffers(cb, b, 1, &attr[p.vertex_locations[b]].buffer, &zero);
      }
      vkCmdBindIndexBuffer(cb, index.buffer, 0, VK_INDEX_TYPE_UINT32);
      vkCmdDrawIndexed(cb, uint32_t(m.indices.size()), 1, 0, 0, 0);
      vkCmdEndRenderPass(cb);
      for (uint32_t i = 0; i < colors; ++i) {
        VkBufferImageCopy r{};
        r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        r.imageExtent = {w, h, 1};
        vkCmdCopyImageToBuffer(cb, t.colors[i].image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, t.readback[i].buffer, 1, &r);
      }
    };
    pass(shaded, variant, 1);
    if (d.aovs) pass(aov, aov_pipe, 3);
    // Make the copies visible to the host reads below (a fence alone does not).
    VkMemoryBarrier host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &host, 0, nullptr, 0, nullptr);
  });

  Frame f;
  f.color = read_image(s, shaded.readback[0], d.width, d.height);
  if (d.aovs) {
    f.position = read_image(s, aov.readback[0], d.width, d.height);
    f.normal = read_image(s, aov.readback[1], d.width, d.height);
    f.uv = read_image(s, aov.readback[2], d.width, d.height);
  }
  return f;
}

}  // namespace glint::vk
