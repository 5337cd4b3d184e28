// `vulkan`: the importance sampler of filter_importance.cpp (the algorithm is
// described there) in a compute shader, in float. The box pyramid goes up as
// one RGBA32F cube image with all its mips, read through a trilinear
// samplerCube (Vulkan cube sampling is seamless); each output level is one
// dispatch, one invocation per texel, into a host-visible storage buffer
// that is read back into the chain. Exponents from 1e30 up (and +inf) take
// the mirror path: cos θ rounds to 1 long before, in float and in double.
#include <algorithm>
#include <cstring>
#include <exception>
#include <functional>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "glint/baker_vulkan/filter_vulkan.hpp"
#include "glint/baker/pyramid.hpp"
#include "glint/compiler/shader_tools.hpp"
#include "glint/runtime/context.hpp"

namespace glint::bake {
namespace {

constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr uint32_t kGroup = 8;  // local size in x and y; z is the face

constexpr const char* kShader = R"(#version 450
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = 0) uniform samplerCube source;
layout(set = 0, binding = 1, std430) writeonly buffer Texels { vec4 texels[]; };
layout(push_constant) uniform Params {
  int n;        // output face size
  int size;     // level-0 face size S
  int kind;     // 0 phong, 1 blinn
  int samples;  // N
  int mirror;   // exponent +inf (or >= 1e30)
  float exponent;
  float lod_max;
} p;

const float kPi = 3.14159265358979;

vec3 face_direction(int f, float s, float t) {
  float sc = 2.0 * s - 1.0, tc = 2.0 * t - 1.0;
  if (f == 0) return vec3(1.0, -tc, -sc);
  if (f == 1) return vec3(-1.0, -tc, sc);
  if (f == 2) return vec3(sc, 1.0, tc);
  if (f == 3) return vec3(sc, -1.0, -tc);
  if (f == 4) return vec3(sc, -tc, 1.0);
  return vec3(-sc, -tc, -1.0);
}

// frac(0.5 + k*alpha/2^32) in fixed point, 24 bits: exact in float.
float offset24(uint k, uint alpha) { return float((0x80000000u + k * alpha) >> 8) * (1.0 / 16777216.0); }

// 1 - e^x for x <= 0 without the cancellation near 0 (GLSL has no expm1):
// 1 - cos(theta) of a narrow lobe is tiny and sets sin(theta).
float one_minus_exp(float x) {
  if (x > -0.0625) return -x * (1.0 + x * (0.5 + x * (1.0 / 6.0 + x * (1.0 / 24.0 + x * (1.0 / 120.0)))));
  return 1.0 - exp(x);
}

void main() {
  int i = int(gl_GlobalInvocationID.x), j = int(gl_GlobalInvocationID.y), f = int(gl_GlobalInvocationID.z);
  if (i >= p.n || j >= p.n) return;
  float n = float(p.n), s0 = float(p.size), count = float(p.samples);
  float log2_omega_p = log2(4.0 * kPi / (6.0 * s0 * s0));
  float log2_count = log2(count);
  // log2 of the normaliser, pdf(1); log pdf(c) = that + log weight(c).
  float log2_norm = p.kind == 0 ? log2((p.exponent + 1.0) / (2.0 * kPi)) : log2((p.exponent + 2.0) / (8.0 * kPi));
  vec3 sum = vec3(0.0);
  float area_sum = 0.0;
  for (int k = 0; k < p.samples; ++k) {
    uint uk = uint(k);
    vec3 raw = face_direction(f, (float(i) + offset24(uk, 3242174889u)) / n,
                                 (float(j) + offset24(uk, 2447445414u)) / n);
    float q = inversesqrt(dot(raw, raw));
    vec3 r = raw * q;
    float area = q * q * q;  // solid angle per unit of face plane
    area_sum += area;
    if (p.mirror != 0) {
      sum += area * textureLod(source, r, 0.0).rgb;
      continue;
    }
    float log_v = log((float(p.samples - k) - 0.5) / count);  // v = 1 - u1 in (0, 1]
    float one_minus_c, log_w;
    if (p.kind == 0) {  // cos(theta) = v^(1/(n+1))
      float a = log_v / (p.exponent + 1.0);
      one_minus_c = one_minus_exp(a);
      log_w = p.exponent * a;
    } else {  // cos(theta/2) = v^(1/(n+2)), cos(theta) = 2 cos^2(theta/2) - 1
      float h = log_v / (p.exponent + 2.0);
      one_minus_c = 2.0 * one_minus_exp(2.0 * h);
      log_w = p.exponent * h;
    }
    float c = 1.0 - one_minus_c;
    float sin_t = sqrt(max(one_minus_c * (2.0 - one_minus_c), 0.0));
    float phi = 2.0 * kPi * float(bitfieldReverse(uk) >> 8) * (1.0 / 16777216.0);
    // Duff et al. 2017; the sign is copysign(1, r.z), -0 included.
    float sgn = uintBitsToFloat((floatBitsToUint(r.z) & 0x80000000u) | 0x3f800000u);
    float a = -1.0 / (sgn + r.z);
    float xy = r.x * r.y * a;
    vec3 tx = vec3(1.0 + sgn * r.x * r.x * a, sgn * xy, -sgn * r.x);
    vec3 bx = vec3(xy, sgn + r.y * r.y * a, -r.y);
    vec3 w = sin_t * cos(phi) * tx + sin_t * sin(phi) * bx + c * r;
    float log2_pdf = log2_norm + log_w * 1.4426950408889634;
    float lod = clamp(0.5 * (-log2_count - log2_pdf - log2_omega_p) + 1.0, 0.0, p.lod_max);
    sum += area * textureLod(source, w, lod).rgb;
  }
  texels[(f * p.n + j) * p.n + i] = vec4(sum / area_sum, 1.0);
}
)";

// Mirrors the push-constant block above, member for member.
struct Params {
  int32_t n, size, kind, samples, mirror;
  float exponent, lod_max;
};

// Destroys what was created, in reverse order, on every path out.
class Owned {
 public:
  explicit Owned(VkDevice device) : device_(device) {}
  ~Owned() {
    vkDeviceWaitIdle(device_);
    for (auto it = undo_.rbegin(); it != undo_.rend(); ++it) (*it)();
  }
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  void add(std::function<void()> f) { undo_.push_back(std::move(f)); }

 private:
  VkDevice device_;
  std::vector<std::function<void()>> undo_;
};

// Allocates into a slot from memory_slot.
void allocate(const vk::Context& ctx, VkDeviceMemory& slot, const VkMemoryRequirements& req,
              VkMemoryPropertyFlags flags) {
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = ctx.memory_type(req.memoryTypeBits, flags);
  vk::check(vkAllocateMemory(ctx.device(), &ai, nullptr, &slot), "vkAllocateMemory");
}

// A memory handle freed after everything added to `own` later: taken before
// the buffer or image it backs, so that one is destroyed first.
VkDeviceMemory& memory_slot(VkDevice dev, Owned& own) {
  auto slot = std::make_shared<VkDeviceMemory>(VkDeviceMemory(VK_NULL_HANDLE));
  own.add([dev, slot] {
    if (*slot) vkFreeMemory(dev, *slot, nullptr);
  });
  return *slot;
}

struct HostBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
};

// Host-visible and coherent, mapped for its whole life.
HostBuffer host_buffer(const vk::Context& ctx, Owned& own, VkDeviceSize size, VkBufferUsageFlags usage) {
  HostBuffer b;
  VkDevice dev = ctx.device();
  VkDeviceMemory& mem = memory_slot(dev, own);
  VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bi.size = size;
  bi.usage = usage;
  vk::check(vkCreateBuffer(dev, &bi, nullptr, &b.buffer), "vkCreateBuffer");
  VkBuffer buf = b.buffer;
  own.add([dev, buf] { vkDestroyBuffer(dev, buf, nullptr); });
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(dev, b.buffer, &req);
  allocate(ctx, mem, req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  b.memory = mem;
  vk::check(vkBindBufferMemory(dev, b.buffer, b.memory, 0), "vkBindBufferMemory");
  vk::check(vkMapMemory(dev, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped), "vkMapMemory");
  VkDeviceMemory m = b.memory;
  own.add([dev, m] { vkUnmapMemory(dev, m); });
  return b;
}


// The cube image with every pyramid level as a mip, ready for sampling.
VkImageView upload_pyramid(const vk::Context& ctx, Owned& own, const cube::Chain& pyramid) {
  VkDevice dev = ctx.device();
  const uint32_t size = uint32_t(pyramid.size()), mips = uint32_t(pyramid.level_count());
  VkDeviceMemory& mem = memory_slot(dev, own);
  VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ci.flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
  ci.imageType = VK_IMAGE_TYPE_2D;
  ci.format = kFormat;
  ci.extent = {size, size, 1};
  ci.mipLevels = mips;
  ci.arrayLayers = 6;
  ci.samples = VK_SAMPLE_COUNT_1_BIT;
  ci.tiling = VK_IMAGE_TILING_OPTIMAL;
  ci.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage image;
  vk::check(vkCreateImage(dev, &ci, nullptr, &image), "vkCreateImage");
  own.add([dev, image] { vkDestroyImage(dev, image, nullptr); });
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(dev, image, &req);
  allocate(ctx, mem, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  vk::check(vkBindImageMemory(dev, image, mem, 0), "vkBindImageMemory");

  VkDeviceSize bytes = 0;
  for (const auto& lv : pyramid.levels)
    bytes += VkDeviceSize(6) * VkDeviceSize(lv.size) * VkDeviceSize(lv.size) * sizeof(glm::vec4);
  HostBuffer staging = host_buffer(ctx, own, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  std::vector<VkBufferImageCopy> regions;
  VkDeviceSize offset = 0;
  for (uint32_t l = 0; l < mips; ++l) {
    const cube::Level& lv = pyramid.levels[l];
    for (uint32_t f = 0; f < 6; ++f) {
      const size_t face_bytes = lv.faces[f].size() * sizeof(glm::vec4);
      std::memcpy(static_cast<char*>(staging.mapped) + offset, lv.faces[f].data(), face_bytes);
      VkBufferImageCopy r{};
      r.bufferOffset = offset;
      r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, f, 1};
      r.imageExtent = {uint32_t(lv.size), uint32_t(lv.size), 1};
      regions.push_back(r);
      offset += face_bytes;
    }
  }
  ctx.submit_and_wait([&](VkCommandBuffer cb) {
    vk::image_barrier(cb, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
                  VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, mips, 6);
    vkCmdCopyBufferToImage(cb, staging.buffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, uint32_t(regions.size()),
                           regions.data());
    vk::image_barrier(cb, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                  VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                  VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, mips, 6);
  });

  VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vi.image = image;
  vi.viewType = VK_IMAGE_VIEW_TYPE_CUBE;
  vi.format = kFormat;
  vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, mips, 0, 6};
  VkImageView view;
  vk::check(vkCreateImageView(dev, &vi, nullptr, &view), "vkCreateImageView");
  own.add([dev, view] { vkDestroyImageView(dev, view, nullptr); });
  return view;
}

// Why this device cannot run the filter, or "" when it can.
std::string unsupported(const vk::Context& ctx, uint32_t size, VkDeviceSize out_bytes) {
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(ctx.physical_device(), &props);
  if (size > props.limits.maxImageDimensionCube)
    return fmt::format("cube faces of {} exceed the limit of {} on '{}'", size, props.limits.maxImageDimensionCube,
                       ctx.device_name());
  if (out_bytes > props.limits.maxStorageBufferRange)
    return fmt::format("an output level of {} bytes exceeds the storage-buffer limit of {} on '{}'", out_bytes,
                       props.limits.maxStorageBufferRange, ctx.device_name());
  VkFormatProperties fp;
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), kFormat, &fp);
  const VkFormatFeatureFlags need =
      VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  if ((fp.optimalTilingFeatures & need) != need)
    return fmt::format("'{}' cannot linearly filter RGBA32F images", ctx.device_name());
  return {};
}

// Levels 1.. of the chain; throws vk::check's errors, returns others.
std::string run(const vk::Context& ctx, const cube::Level& level0, int levels, const FilterOptions& o,
                cube::Chain& chain) {
  const int size = level0.size;
  const VkDeviceSize out_bytes = VkDeviceSize(6) * VkDeviceSize(cube::level_size(size, 1)) *
                                 VkDeviceSize(cube::level_size(size, 1)) * sizeof(glm::vec4);
  if (std::string why = unsupported(ctx, uint32_t(size), out_bytes); !why.empty()) return why;
  static const SpirvResult spirv = compile_glsl_to_spirv(kShader, Stage::compute);
  if (!spirv.ok) return "the importance-sampling compute shader does not compile: " + spirv.log;

  VkDevice dev = ctx.device();
  Owned own(dev);
  const cube::Chain pyramid = box_pyramid(level0);
  VkImageView source = upload_pyramid(ctx, own, pyramid);
  HostBuffer out = host_buffer(ctx, own, out_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);

  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.magFilter = si.minFilter = VK_FILTER_LINEAR;
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  si.maxLod = float(pyramid.level_count() - 1);
  VkSampler sampler;
  vk::check(vkCreateSampler(dev, &si, nullptr, &sampler), "vkCreateSampler");
  own.add([dev, sampler] { vkDestroySampler(dev, sampler, nullptr); });

  VkDescriptorSetLayoutBinding bindings[2] = {
      {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
      {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
  VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  li.bindingCount = 2;
  li.pBindings = bindings;
  VkDescriptorSetLayout set_layout;
  vk::check(vkCreateDescriptorSetLayout(dev, &li, nullptr, &set_layout), "vkCreateDescriptorSetLayout");
  own.add([dev, set_layout] { vkDestroyDescriptorSetLayout(dev, set_layout, nullptr); });
  VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(Params)};
  VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  pli.setLayoutCount = 1;
  pli.pSetLayouts = &set_layout;
  pli.pushConstantRangeCount = 1;
  pli.pPushConstantRanges = &push;
  VkPipelineLayout layout;
  vk::check(vkCreatePipelineLayout(dev, &pli, nullptr, &layout), "vkCreatePipelineLayout");
  own.add([dev, layout] { vkDestroyPipelineLayout(dev, layout, nullptr); });

  VkShaderModuleCreateInfo mi{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  mi.codeSize = spirv.words.size() * sizeof(uint32_t);
  mi.pCode = spirv.words.data();
  VkShaderModule module;
  vk::check(vkCreateShaderModule(dev, &mi, nullptr, &module), "vkCreateShaderModule");
  own.add([dev, module] { vkDestroyShaderModule(dev, module, nullptr); });
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  ci.stage.module = module;
  ci.stage.pName = "main";
  ci.layout = layout;
  VkPipeline pipeline;
  vk::check(vkCreateComputePipelines(dev, VK_NULL_HANDLE, 1, &ci, nullptr, &pipeline), "vkCreateComputePipelines");
  own.add([dev, pipeline] { vkDestroyPipeline(dev, pipeline, nullptr); });

  VkDescriptorPoolSize pool_sizes[2] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}};
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.maxSets = 1;
  dpi.poolSizeCount = 2;
  dpi.pPoolSizes = pool_sizes;
  VkDescriptorPool pool;
  vk::check(vkCreateDescriptorPool(dev, &dpi, nullptr, &pool), "vkCreateDescriptorPool");
  own.add([dev, pool] { vkDestroyDescriptorPool(dev, pool, nullptr); });  // frees its set too
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pool;
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &set_layout;
  VkDescriptorSet set;
  vk::check(vkAllocateDescriptorSets(dev, &ai, &set), "vkAllocateDescriptorSets");
  VkDescriptorImageInfo image_info{sampler, source, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkDescriptorBufferInfo buffer_info{out.buffer, 0, out_bytes};
  VkWriteDescriptorSet writes[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
  writes[0].dstSet = writes[1].dstSet = set;
  writes[0].dstBinding = 0;
  writes[0].descriptorCount = 1;
  writes[0].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  writes[0].pImageInfo = &image_info;
  writes[1].dstBinding = 1;
  writes[1].descriptorCount = 1;
  writes[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  writes[1].pBufferInfo = &buffer_info;
  vkUpdateDescriptorSets(dev, 2, writes, 0, nullptr);

  size_t total = 0, done = 0;
  for (int l = 1; l < levels; ++l)
    if (o.filters(l)) total += size_t(6) * size_t(cube::level_size(size, l)) * size_t(cube::level_size(size, l));
  const int samples = o.samples > 0 ? o.samples : default_samples();
  for (int l = 1; l < levels; ++l) {
    if (!o.filters(l)) continue;  // a placeholder: filter_chain fills it
    const int n = cube::level_size(size, l);
    const Lobe lobe = level_lobe(l, levels, o);
    Params params{n, size, lobe.kind == LobeKind::phong ? 0 : 1, samples, lobe.exponent < 1e30 ? 0 : 1,
                  float(std::min(lobe.exponent, 1e30)), float(pyramid.level_count() - 1)};
    // One submission per level: progress between levels, and no single
    // submission long enough to trip a driver's watchdog.
    ctx.submit_and_wait([&](VkCommandBuffer cb) {
      vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
      vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
      vkCmdPushConstants(cb, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(Params), &params);
      const uint32_t groups = (uint32_t(n) + kGroup - 1) / kGroup;
      vkCmdDispatch(cb, groups, groups, 6);
      // The shader's writes must be visible to the host reads below.
      VkMemoryBarrier host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
      host.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
      host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
      vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &host, 0,
                           nullptr, 0, nullptr);
    });
    cube::Level& lv = chain.levels[size_t(l)];
    const auto* texels = static_cast<const glm::vec4*>(out.mapped);
    for (int f = 0; f < 6; ++f)
      std::copy_n(texels + size_t(f) * size_t(n) * size_t(n), size_t(n) * size_t(n), lv.faces[size_t(f)].begin());
    done += size_t(6) * size_t(n) * size_t(n);
    if (o.progress) o.progress(done, total);
  }
  return {};
}

}  // namespace

FilterResult filter_vulkan(const cube::Level& level0, int levels, const FilterOptions& o) {
  FilterResult result;
  if (level0.size < 1 || levels < 1) return {{}, "vulkan: empty input"};
  std::string error;
  std::unique_ptr<vk::Context> ctx = vk::Context::create({o.validation, o.device}, error);
  if (!ctx) return {{}, error};
  result.chain = cube::make_chain(level0.size, levels);
  result.chain.levels[0] = level0;
  try {
    result.error = run(*ctx, level0, levels, o, result.chain);
  } catch (const std::exception& e) {
    result.error = e.what();  // a failed Vulkan call, or out of memory
  }
  if (!result.error.empty()) result.chain = {};
  result.validation_messages = ctx->validation_messages();
  return result;
}

}  // namespace glint::bake
