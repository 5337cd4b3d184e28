#include "glint/runtime/scene_renderer.hpp"

#include <cstring>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include <fmt/format.h>

#include "glint/compiler/reflection.hpp"
#include "glint/runtime/uniforms.hpp"
#include "vk_objects.hpp"

namespace glint::vk {

using json = nlohmann::json;
using namespace detail;

glm::mat4 cube_face_view_proj(int face, const glm::dvec3& center, double near, double far) {
  // The face table is linear in (sc, tc): direction = M + sc S + tc T with
  // M the major axis. Clip = (S.d, T.d, depth, M.d) for d = P - C puts
  // ndc (x, y) = (sc, tc), and Vulkan's viewport maps those to pixel
  // centres (i + 0.5, j + 0.5) with row 0 first: exactly texel_direction.
  const glm::dvec3 m = cube::direction(face, 0.5, 0.5);
  const glm::dvec3 s = cube::direction(face, 1.0, 0.5) - m;
  const glm::dvec3 t = cube::direction(face, 0.5, 1.0) - m;
  // Depth z/w maps major-axis distance near -> 0, far -> 1.
  const double a = far / (far - near), b = -far * near / (far - near);
  glm::dmat4 v(0.0);  // column-major: v[column][row]
  for (int k = 0; k < 3; ++k) {
    v[k][0] = s[k];
    v[k][1] = t[k];
    v[k][2] = a * m[k];
    v[k][3] = m[k];
  }
  v[3][0] = -glm::dot(s, center);
  v[3][1] = -glm::dot(t, center);
  v[3][2] = -a * glm::dot(m, center) + b;
  v[3][3] = -glm::dot(m, center);
  return glm::mat4(v);
}

namespace {

enum Kind : int { kShaded = 0, kAov = 1, kKinds = 2 };
constexpr uint32_t kColorCount[kKinds] = {1, 3};

uint64_t hash_words(const SpirvWords& a, const SpirvWords& b) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bit
  auto mix = [&](uint32_t w) {
    for (int i = 0; i < 4; ++i) {
      h ^= (w >> (8 * i)) & 0xffu;
      h *= 1099511628211ull;
    }
  };
  mix(uint32_t(a.size()));
  for (uint32_t w : a) mix(w);
  mix(uint32_t(b.size()));
  for (uint32_t w : b) mix(w);
  return h;
}

VkShaderStageFlags stages_of(const json& entry) {
  VkShaderStageFlags f = 0;
  for (const auto& st : entry["stages"]) f |= st == "vert" ? VK_SHADER_STAGE_VERTEX_BIT : VK_SHADER_STAGE_FRAGMENT_BIT;
  return f;
}

// The AOV pass: the same transform as every variant, writing the rasterised
// inputs the reference shades from, and the draw index (push constant) + 1
// in uv.z so 0 stays background.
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
layout(push_constant) uniform AovDraw { uint index; } aov_draw;
layout(location = 0) out vec4 out_position;
layout(location = 1) out vec4 out_normal;
layout(location = 2) out vec4 out_uv;
void main() {
    out_position = vec4(v_position, 1.0);
    out_normal = vec4(v_normal, 1.0);
    out_uv = vec4(v_uv, float(aov_draw.index + 1u), 1.0);
})";
    auto v = compile_glsl_to_spirv(vs, Stage::vertex);
    auto f = compile_glsl_to_spirv(fs, Stage::fragment);
    if (!v.ok || !f.ok) throw std::runtime_error("AOV shaders failed to compile: " + v.log + f.log);
    return std::pair{v.words, f.words};
  }();
  return modules;
}

struct MeshGpu {
  std::unique_ptr<Owner> owner;
  Buffer attr[3];  // position, normal, uv: one buffer each, so a pipeline binds what it reads
  Buffer index;
  uint32_t index_count = 0;
};

struct ImageGpu {
  std::unique_ptr<Owner> owner;
  Image image;
  VkSampler sampler = VK_NULL_HANDLE;
  int levels = 1;
  GlossLod lod;  // cubes: the shader's environment_lod
};

enum class Source { texture, environment, probe_distance };
struct SamplerSlot {
  uint32_t set = 0, binding = 0;
  Source source = Source::texture;
  int term = 0;
  std::string name;
};
struct BlockSlot {
  uint32_t set = 0, binding = 0;
  uint32_t size = 0;
  json block;
};

struct ProgramGpu {
  SpirvWords vs, fs;
  uint64_t hash = 0;
  std::unique_ptr<Owner> owner;
  std::vector<VkDescriptorSetLayout> set_layouts;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  std::vector<BlockSlot> blocks;
  std::vector<SamplerSlot> samplers;
  std::vector<uint32_t> vertex_locations, vertex_attrs;  // per binding: shader location, mesh stream
  bool draw_index = false;                              // the AOV program's push constant
  std::array<VkPipeline, kKinds> pipelines{};
};

struct TargetGpu {
  std::unique_ptr<Owner> owner;
  std::array<std::vector<Image>, kKinds> colors;
  std::array<std::vector<Buffer>, kKinds> readback;
  std::array<VkFramebuffer, kKinds> framebuffers{};
};

VkDeviceSize align_up(VkDeviceSize v, VkDeviceSize a) { return (v + a - 1) / a * a; }

}  // namespace

struct Renderer::Impl {
  explicit Impl(const Context& c) : ctx(c), base(c) {}
  const Context& ctx;
  Owner base;  // render passes: outlive everything below
  std::array<VkRenderPass, kKinds> passes{};
  VkDeviceSize ubo_alignment = 256;
  uint32_t max_cube = 0;
  uint32_t next_id = 1;
  std::unordered_map<uint32_t, MeshGpu> meshes;
  std::unordered_map<uint32_t, ImageGpu> textures, cubes;
  std::vector<std::unique_ptr<ProgramGpu>> programs;  // handle id = index + 1
  std::unordered_multimap<uint64_t, uint32_t> program_by_hash;
  ProgramHandle aov_program;
  std::map<std::pair<int, int>, TargetGpu> targets;
  // Per-frame descriptor pool (reset every frame) and uniform buffer (one
  // slice per block per draw), grown when a frame outgrows them.
  std::unique_ptr<Owner> pool_owner;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  uint32_t pool_sets = 0, pool_ubos = 0, pool_samplers = 0;
  std::unique_ptr<Owner> ubo_owner;
  Buffer ubo;
  mutable RendererStats stats;

  ProgramGpu& program_of(ProgramHandle h, size_t draw) {
    if (!h || h.id > programs.size()) throw std::runtime_error(fmt::format("render_frame: draw {} has no program", draw));
    return *programs[h.id - 1];
  }
  TargetGpu& target(int w, int h);
  VkPipeline pipeline(ProgramGpu& p, Kind kind);
  // render_frame's steps: resolve the draws' handles, size the per-frame
  // pool and uniform buffer, write the descriptor sets, record the passes.
  struct Resolved;
  struct FramePlan;
  std::vector<Resolved> resolve(const FrameDesc& f);
  void reserve(const FramePlan& plan);
  void write_descriptors(const FrameDesc& f, FramePlan& plan);
  void record(VkCommandBuffer cb, const FramePlan& plan, const TargetGpu& target, uint32_t w, uint32_t h) const;
  ImageGpu make_image_gpu(const std::vector<const std::vector<glm::vec4>*>& slices, uint32_t w, uint32_t h,
                          uint32_t levels, uint32_t layers, bool cube);
};

Renderer::Renderer(const Context& ctx) : impl_(std::make_unique<Impl>(ctx)) {
  for (int k = 0; k < kKinds; ++k) impl_->passes[size_t(k)] = make_render_pass(impl_->base, kColorCount[k]);
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(ctx.physical_device(), &props);
  impl_->ubo_alignment = std::max<VkDeviceSize>(props.limits.minUniformBufferOffsetAlignment, 16);
  impl_->max_cube = props.limits.maxImageDimensionCube;
}

Renderer::~Renderer() {
  vkDeviceWaitIdle(impl_->ctx.device());
  impl_.reset();
}

const RendererStats& Renderer::stats() const {
  const Impl& im = *impl_;
  size_t n = im.base.size() + (im.pool_owner ? im.pool_owner->size() : 0) + (im.ubo_owner ? im.ubo_owner->size() : 0);
  for (const auto& [id, m] : im.meshes) n += m.owner->size();
  for (const auto& [id, t] : im.textures) n += t.owner->size();
  for (const auto& [id, c] : im.cubes) n += c.owner->size();
  for (const auto& p : im.programs) n += p->owner->size();
  for (const auto& [size, t] : im.targets) n += t.owner->size();
  im.stats.live_objects = n;
  return im.stats;
}
const Context& Renderer::context() const { return impl_->ctx; }

MeshHandle Renderer::upload(const Mesh& m) {
  if (m.indices.empty()) throw std::runtime_error("upload: the mesh has no triangles");
  for (uint32_t i : m.indices)
    if (i >= m.positions.size()) throw std::runtime_error("upload: a mesh index is out of range");
  MeshGpu g;
  g.owner = std::make_unique<Owner>(impl_->ctx);
  Owner& o = *g.owner;
  g.attr[0] = make_buffer(o, m.positions.size() * 12, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, m.positions.data());
  g.attr[1] = make_buffer(o, m.normals.size() * 12, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, m.normals.data());
  g.attr[2] = make_buffer(o, m.uvs.size() * 8, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, m.uvs.data());
  g.index = make_buffer(o, m.indices.size() * 4, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, m.indices.data());
  g.index_count = uint32_t(m.indices.size());
  const uint32_t id = impl_->next_id++;
  impl_->meshes.emplace(id, std::move(g));
  ++impl_->stats.mesh_uploads;
  return {id};
}

ImageGpu Renderer::Impl::make_image_gpu(const std::vector<const std::vector<glm::vec4>*>& slices, uint32_t w,
                                        uint32_t h, uint32_t levels, uint32_t layers, bool cube) {
  ImageGpu g;
  g.owner = std::make_unique<Owner>(ctx);
  g.image = upload_texture(*g.owner, slices, w, h, levels, layers, cube);
  g.sampler = make_sampler(*g.owner, cube, levels);
  g.levels = int(levels);
  return g;
}

TextureHandle Renderer::upload(const ImageRGBA& image) {
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != size_t(image.width) * size_t(image.height))
    throw std::runtime_error(fmt::format("upload: a {}x{} texture needs {} pixels", image.width, image.height,
                                         size_t(std::max(image.width, 0)) * size_t(std::max(image.height, 0))));
  ImageGpu g = impl_->make_image_gpu({&image.pixels}, uint32_t(image.width), uint32_t(image.height), 1, 1, false);
  const uint32_t id = impl_->next_id++;
  impl_->textures.emplace(id, std::move(g));
  ++impl_->stats.texture_uploads;
  return {id};
}

CubeHandle Renderer::upload(const cube::Chain& chain) {
  if (chain.levels.empty()) throw std::runtime_error("upload: the cube chain has no levels");
  if (uint32_t(chain.size()) > impl_->max_cube)
    throw std::runtime_error(
        fmt::format("cube faces of {} exceed this device's limit of {}", chain.size(), impl_->max_cube));
  std::vector<const std::vector<glm::vec4>*> slices;
  for (int l = 0; l < chain.level_count(); ++l) {
    const int s = cube::level_size(chain.size(), l);
    for (const auto& face : chain.levels[size_t(l)].faces) {
      if (face.size() != size_t(s) * size_t(s))
        throw std::runtime_error(fmt::format("upload: cube level {} needs {}x{} texels per face", l, s, s));
      slices.push_back(&face);
    }
  }
  ImageGpu g = impl_->make_image_gpu(slices, uint32_t(chain.size()), uint32_t(chain.size()),
                                     uint32_t(chain.level_count()), 6, true);
  g.lod = chain.gloss_lod();
  const uint32_t id = impl_->next_id++;
  impl_->cubes.emplace(id, std::move(g));
  ++impl_->stats.cube_uploads;
  return {id};
}

void Renderer::release(MeshHandle h) { impl_->meshes.erase(h.id); }
void Renderer::release(TextureHandle h) { impl_->textures.erase(h.id); }
void Renderer::release(CubeHandle h) { impl_->cubes.erase(h.id); }

ProgramHandle Renderer::program(const SpirvWords& vs, const SpirvWords& fs, const json& refl) {
  Impl& im = *impl_;
  const uint64_t hash = hash_words(vs, fs);
  for (auto [it, end] = im.program_by_hash.equal_range(hash); it != end; ++it) {
    const ProgramGpu& p = *im.programs[it->second - 1];
    if (p.vs == vs && p.fs == fs) return {it->second};
  }
  auto p = std::make_unique<ProgramGpu>();
  p->vs = vs;
  p->fs = fs;
  p->hash = hash;
  // What each sampler reads, by name.
  static const char* kTerms[] = {"ambient", "diffuse", "specular", "emissive"};
  for (const auto& smp : refl["samplers"]) {
    SamplerSlot slot;
    slot.set = smp["set"];
    slot.binding = smp["binding"];
    slot.name = smp["name"];
    if (slot.name == "environment") {
      slot.source = Source::environment;
    } else if (slot.name == "probe_distance") {
      slot.source = Source::probe_distance;
    } else {
      slot.term = -1;
      for (int t = 0; t < 4; ++t)
        if (slot.name == fmt::format("{}_texture", kTerms[t])) slot.term = t;
      if (slot.term < 0) throw std::runtime_error(fmt::format("unknown sampler '{}' in reflection", slot.name));
    }
    p->samplers.push_back(slot);
  }
  for (const auto& b : refl["uniform_blocks"]) p->blocks.push_back({b["set"], b["binding"], b["size"], b});
  // Vertex inputs, matched by name: a round-tripped module (HLSL or GLSL 330
  // through glslang) may number its inputs differently.
  for (const auto& in : refl["vertex_inputs"]) {
    const std::string name = in["name"];
    auto ends_with = [&](std::string_view suffix) {
      return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    const uint32_t attr = ends_with("position") ? 0u : ends_with("normal") ? 1u : ends_with("uv") ? 2u : 99u;
    if (attr == 99u) throw std::runtime_error(fmt::format("unknown vertex input '{}'", name));
    p->vertex_locations.push_back(in["location"]);
    p->vertex_attrs.push_back(attr);
  }
  // Set layouts and the pipeline layout, entirely from the reflection.
  p->owner = std::make_unique<Owner>(im.ctx);
  VkDevice dev = im.ctx.device();
  int set_count = 0;
  for (const auto& b : p->blocks) set_count = std::max(set_count, int(b.set) + 1);
  for (const auto& s : p->samplers) set_count = std::max(set_count, int(s.set) + 1);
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
    p->owner->defer([dev, l] { vkDestroyDescriptorSetLayout(dev, l, nullptr); });
    p->set_layouts.push_back(l);
  }
  const bool is_aov = vs == aov_shaders().first && fs == aov_shaders().second;
  p->draw_index = is_aov;
  VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, 4};
  VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  pli.setLayoutCount = uint32_t(p->set_layouts.size());
  pli.pSetLayouts = p->set_layouts.data();
  pli.pushConstantRangeCount = is_aov ? 1 : 0;
  pli.pPushConstantRanges = &push;
  check(vkCreatePipelineLayout(dev, &pli, nullptr, &p->layout), "vkCreatePipelineLayout");
  VkPipelineLayout pl = p->layout;
  p->owner->defer([dev, pl] { vkDestroyPipelineLayout(dev, pl, nullptr); });
  im.programs.push_back(std::move(p));
  const uint32_t id = uint32_t(im.programs.size());
  im.program_by_hash.emplace(hash, id);
  ++im.stats.programs;
  return {id};
}

VkPipeline Renderer::Impl::pipeline(ProgramGpu& p, Kind kind) {
  if (p.pipelines[size_t(kind)]) return p.pipelines[size_t(kind)];
  VkDevice dev = ctx.device();
  std::vector<VkVertexInputBindingDescription> vb;
  std::vector<VkVertexInputAttributeDescription> va;
  for (uint32_t b = 0; b < p.vertex_attrs.size(); ++b) {
    const bool uv = p.vertex_attrs[b] == 2;
    vb.push_back({b, uv ? 8u : 12u, VK_VERTEX_INPUT_RATE_VERTEX});
    va.push_back({p.vertex_locations[b], b, uv ? VK_FORMAT_R32G32_SFLOAT : VK_FORMAT_R32G32B32_SFLOAT, 0});
  }
  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vi.vertexBindingDescriptionCount = uint32_t(vb.size());
  vi.pVertexBindingDescriptions = vb.data();
  vi.vertexAttributeDescriptionCount = uint32_t(va.size());
  vi.pVertexAttributeDescriptions = va.data();
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  // Viewport and scissor are dynamic, so one pipeline serves every size.
  VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = 1;
  vp.scissorCount = 1;
  const VkDynamicState dyn_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dyn{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dyn.dynamicStateCount = 2;
  dyn.pDynamicStates = dyn_states;
  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.cullMode = VK_CULL_MODE_NONE;  // both sides: winding never hides a test, and cube faces mirror it
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  rs.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  ds.depthTestEnable = VK_TRUE;
  ds.depthWriteEnable = VK_TRUE;
  ds.depthCompareOp = VK_COMPARE_OP_LESS;
  const uint32_t color_count = kColorCount[kind];
  std::vector<VkPipelineColorBlendAttachmentState> blend(color_count);
  for (auto& b : blend) b.colorWriteMask = 0xf;
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = color_count;
  cb.pAttachments = blend.data();
  // Modules live only until the pipeline exists.
  Owner modules(ctx);
  auto module = [&](const SpirvWords& words) {
    VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    ci.codeSize = words.size() * 4;
    ci.pCode = words.data();
    VkShaderModule m;
    check(vkCreateShaderModule(dev, &ci, nullptr, &m), "vkCreateShaderModule");
    modules.defer([dev, m] { vkDestroyShaderModule(dev, m, nullptr); });
    return m;
  };
  VkPipelineShaderStageCreateInfo st[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                           {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  st[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  st[0].module = module(p.vs);
  st[0].pName = "main";
  st[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  st[1].module = module(p.fs);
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
  gi.pDynamicState = &dyn;
  gi.layout = p.layout;
  gi.renderPass = passes[size_t(kind)];
  VkPipeline pipe;
  check(vkCreateGraphicsPipelines(dev, VK_NULL_HANDLE, 1, &gi, nullptr, &pipe), "vkCreateGraphicsPipelines");
  p.owner->defer([dev, pipe] { vkDestroyPipeline(dev, pipe, nullptr); });
  p.pipelines[size_t(kind)] = pipe;
  ++stats.pipelines_created;
  return pipe;
}

TargetGpu& Renderer::Impl::target(int w, int h) {
  auto it = targets.find({w, h});
  if (it != targets.end()) return it->second;
  TargetGpu t;
  t.owner = std::make_unique<Owner>(ctx);
  Owner& o = *t.owner;
  VkDevice dev = ctx.device();
  for (int k = 0; k < kKinds; ++k) {
    std::vector<VkImageView> views;
    for (uint32_t i = 0; i < kColorCount[k]; ++i) {
      t.colors[size_t(k)].push_back(make_image(o, kColorFormat, uint32_t(w), uint32_t(h), 1, 1,
                                               VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                               false));
      t.readback[size_t(k)].push_back(
          make_buffer(o, VkDeviceSize(w) * VkDeviceSize(h) * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, nullptr, true));
      views.push_back(t.colors[size_t(k)].back().view);
    }
    views.push_back(make_image(o, kDepthFormat, uint32_t(w), uint32_t(h), 1, 1,
                               VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, false)
                        .view);
    VkFramebufferCreateInfo fi{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fi.renderPass = passes[size_t(k)];
    fi.attachmentCount = uint32_t(views.size());
    fi.pAttachments = views.data();
    fi.width = uint32_t(w);
    fi.height = uint32_t(h);
    fi.layers = 1;
    VkFramebuffer fb;
    check(vkCreateFramebuffer(dev, &fi, nullptr, &fb), "vkCreateFramebuffer");
    o.defer([dev, fb] { vkDestroyFramebuffer(dev, fb, nullptr); });
    t.framebuffers[size_t(k)] = fb;
  }
  ++stats.targets_created;
  return targets.emplace(std::pair{w, h}, std::move(t)).first->second;
}

// One draw of a frame with its handles resolved and its uniform values.
struct Renderer::Impl::Resolved {
  const MeshGpu* mesh = nullptr;
  ProgramGpu* program = nullptr;
  std::vector<const ImageGpu*> images;  // per sampler slot
  FrameValues values;
};

// What a frame binds: a program per pass and draw (the shaded pass, then
// the AOV pass), and the descriptor sets written for them.
struct Renderer::Impl::FramePlan {
  std::vector<Resolved> draws;
  ProgramGpu* aov = nullptr;
  int kinds = 1;
  std::array<std::vector<std::vector<VkDescriptorSet>>, kKinds> sets;
  ProgramGpu& program(Kind k, size_t i) const { return k == kShaded ? *draws[i].program : *aov; }
};

std::vector<Renderer::Impl::Resolved> Renderer::Impl::resolve(const FrameDesc& f) {
  std::vector<Resolved> draws(f.draws.size());
  auto find_image = [](const std::unordered_map<uint32_t, ImageGpu>& map, uint32_t id) -> const ImageGpu* {
    auto it = map.find(id);
    return it == map.end() ? nullptr : &it->second;
  };
  for (size_t i = 0; i < f.draws.size(); ++i) {
    const FrameDraw& d = f.draws[i];
    Resolved& r = draws[i];
    auto mesh = meshes.find(d.mesh.id);
    if (mesh == meshes.end()) throw std::runtime_error(fmt::format("render_frame: draw {} has no mesh", i));
    r.mesh = &mesh->second;
    r.program = &program_of(d.program, i);
    for (const SamplerSlot& s : r.program->samplers) {
      const ImageGpu* img = nullptr;
      if (s.source == Source::texture) {
        img = find_image(textures, d.textures[size_t(s.term)].id);
        if (!img) throw std::runtime_error(fmt::format("the variant samples {} but no texture was given", s.name));
      } else {
        img = find_image(cubes, (s.source == Source::environment ? d.environment : d.probe_distance).id);
        if (!img) throw std::runtime_error(fmt::format("the variant samples {} but none was given", s.name));
      }
      r.images.push_back(img);
    }
    r.values.model = d.model;
    r.values.view_proj = f.view_proj;
    r.values.eye = f.eye;
    r.values.lights = d.lights;
    const ImageGpu* env = find_image(cubes, d.environment.id);
    r.values.environment_lod = env ? env->lod : GlossLod::linear(1);
    r.values.probe = d.probe;
  }
  return draws;
}

void Renderer::Impl::reserve(const FramePlan& plan) {
  VkDevice dev = ctx.device();
  uint32_t need_sets = 0, need_ubos = 0, need_samplers = 0;
  VkDeviceSize need_bytes = 0;
  for (int k = 0; k < plan.kinds; ++k)
    for (size_t i = 0; i < plan.draws.size(); ++i) {
      const ProgramGpu& p = plan.program(Kind(k), i);
      need_sets += uint32_t(p.set_layouts.size());
      need_ubos += uint32_t(p.blocks.size());
      need_samplers += uint32_t(p.samplers.size());
      for (const auto& b : p.blocks) need_bytes += align_up(b.size, ubo_alignment);
    }
  if (!pool || need_sets > pool_sets || need_ubos > pool_ubos || need_samplers > pool_samplers) {
    if (pool) ++stats.descriptor_pool_grows;
    pool_owner.reset();
    pool_sets = std::max({need_sets, 2 * pool_sets, 16u});
    pool_ubos = std::max({need_ubos, 2 * pool_ubos, 16u});
    pool_samplers = std::max({need_samplers, 2 * pool_samplers, 16u});
    pool_owner = std::make_unique<Owner>(ctx);
    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, pool_ubos},
                                          {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, pool_samplers}};
    VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pi.maxSets = pool_sets;
    pi.poolSizeCount = 2;
    pi.pPoolSizes = sizes;
    check(vkCreateDescriptorPool(dev, &pi, nullptr, &pool), "vkCreateDescriptorPool");
    VkDescriptorPool created = pool;
    pool_owner->defer([dev, created] { vkDestroyDescriptorPool(dev, created, nullptr); });
  } else {
    check(vkResetDescriptorPool(dev, pool, 0), "vkResetDescriptorPool");
  }
  if (!ubo.buffer || need_bytes > ubo.size) {
    if (ubo.buffer) ++stats.uniform_buffer_grows;
    ubo_owner.reset();
    ubo_owner = std::make_unique<Owner>(ctx);
    ubo = make_buffer(*ubo_owner, std::max<VkDeviceSize>(need_bytes, 2 * ubo.size), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                      nullptr, true);
  }
}

void Renderer::Impl::write_descriptors(const FrameDesc& f, FramePlan& plan) {
  VkDevice dev = ctx.device();
  std::vector<VkDescriptorBufferInfo> buffer_infos;
  std::vector<VkDescriptorImageInfo> image_infos;
  size_t ubos = 0, samplers = 0;
  for (int k = 0; k < plan.kinds; ++k)
    for (size_t i = 0; i < plan.draws.size(); ++i)
      ubos += plan.program(Kind(k), i).blocks.size(), samplers += plan.program(Kind(k), i).samplers.size();
  // Reserved up front: the writes point into these vectors.
  buffer_infos.reserve(ubos);
  image_infos.reserve(samplers);
  std::vector<VkWriteDescriptorSet> writes;
  VkDeviceSize offset = 0;
  for (int k = 0; k < plan.kinds; ++k) {
    plan.sets[size_t(k)].resize(plan.draws.size());
    for (size_t i = 0; i < plan.draws.size(); ++i) {
      const ProgramGpu& p = plan.program(Kind(k), i);
      auto& ds = plan.sets[size_t(k)][i];
      ds.resize(p.set_layouts.size());
      if (!ds.empty()) {
        VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        ai.descriptorPool = pool;
        ai.descriptorSetCount = uint32_t(ds.size());
        ai.pSetLayouts = p.set_layouts.data();
        check(vkAllocateDescriptorSets(dev, &ai, ds.data()), "vkAllocateDescriptorSets");
      }
      for (const BlockSlot& b : p.blocks) {
        std::string error;
        const auto& pre = f.draws[i].material_block;
        std::vector<unsigned char> bytes = pre && b.block["block"] == "Material"
                                               ? *pre
                                               : fill_block(b.block, plan.draws[i].values, f.draws[i].material, error);
        if (!error.empty()) throw std::runtime_error(error);
        if (bytes.size() != b.size)
          throw std::runtime_error(fmt::format("{} block: {} bytes given, the program declares {}",
                                               b.block["block"].get<std::string>(), bytes.size(), b.size));
        std::memcpy(static_cast<unsigned char*>(ubo.mapped) + offset, bytes.data(), bytes.size());
        buffer_infos.push_back({ubo.buffer, offset, b.size});
        offset += align_up(b.size, ubo_alignment);
        VkWriteDescriptorSet wr{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        wr.dstSet = ds[b.set];
        wr.dstBinding = b.binding;
        wr.descriptorCount = 1;
        wr.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        wr.pBufferInfo = &buffer_infos.back();
        writes.push_back(wr);
      }
      for (size_t s = 0; s < p.samplers.size(); ++s) {
        const ImageGpu& img = *plan.draws[i].images[s];
        image_infos.push_back({img.sampler, img.image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
        VkWriteDescriptorSet wr{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        wr.dstSet = ds[p.samplers[s].set];
        wr.dstBinding = p.samplers[s].binding;
        wr.descriptorCount = 1;
        wr.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        wr.pImageInfo = &image_infos.back();
        writes.push_back(wr);
      }
    }
  }
  if (!writes.empty()) vkUpdateDescriptorSets(dev, uint32_t(writes.size()), writes.data(), 0, nullptr);
}

void Renderer::Impl::record(VkCommandBuffer cb, const FramePlan& plan, const TargetGpu& target, uint32_t w,
                            uint32_t h) const {
  for (int k = 0; k < plan.kinds; ++k) {
    const uint32_t colors = kColorCount[k];
    std::vector<VkClearValue> clears(colors + 1);
    for (uint32_t c = 0; c < colors; ++c) clears[c].color = {{0, 0, 0, 0}};
    clears[colors].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo bi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    bi.renderPass = passes[size_t(k)];
    bi.framebuffer = target.framebuffers[size_t(k)];
    bi.renderArea = {{0, 0}, {w, h}};
    bi.clearValueCount = uint32_t(clears.size());
    bi.pClearValues = clears.data();
    vkCmdBeginRenderPass(cb, &bi, VK_SUBPASS_CONTENTS_INLINE);
    const VkViewport viewport{0, 0, float(w), float(h), 0, 1};
    const VkRect2D scissor{{0, 0}, {w, h}};
    vkCmdSetViewport(cb, 0, 1, &viewport);
    vkCmdSetScissor(cb, 0, 1, &scissor);
    VkPipeline bound = VK_NULL_HANDLE;
    for (size_t i = 0; i < plan.draws.size(); ++i) {
      ProgramGpu& p = plan.program(Kind(k), i);
      VkPipeline pipe = p.pipelines[size_t(k)];
      if (pipe != bound) vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = pipe);
      const auto& ds = plan.sets[size_t(k)][i];
      if (!ds.empty())
        vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout, 0, uint32_t(ds.size()), ds.data(), 0,
                                nullptr);
      if (p.draw_index) {
        const uint32_t index = uint32_t(i);
        vkCmdPushConstants(cb, p.layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, 4, &index);
      }
      const MeshGpu& m = *plan.draws[i].mesh;
      for (uint32_t b = 0; b < p.vertex_attrs.size(); ++b) {
        const VkDeviceSize zero = 0;
        vkCmdBindVertexBuffers(cb, b, 1, &m.attr[p.vertex_attrs[b]].buffer, &zero);
      }
      vkCmdBindIndexBuffer(cb, m.index.buffer, 0, VK_INDEX_TYPE_UINT32);
      vkCmdDrawIndexed(cb, m.index_count, 1, 0, 0, 0);
    }
    vkCmdEndRenderPass(cb);
    for (uint32_t c = 0; c < colors; ++c) {
      VkBufferImageCopy r{};
      r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      r.imageExtent = {w, h, 1};
      vkCmdCopyImageToBuffer(cb, target.colors[size_t(k)][c].image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                             target.readback[size_t(k)][c].buffer, 1, &r);
    }
  }
  // Make the copies visible to the host reads below (a fence alone does not).
  VkMemoryBarrier host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &host, 0, nullptr, 0,
                       nullptr);
}

uint64_t frame_bytes(int width, int height) {
  return uint64_t(std::max(width, 1)) * uint64_t(std::max(height, 1)) * (136 + 40);
}

Frame Renderer::render_frame(const FrameDesc& f) {
  Impl& im = *impl_;
  check_target(im.ctx, f.width, f.height);
  const uint32_t w = uint32_t(f.width), h = uint32_t(f.height);
  if (f.aovs && !im.aov_program) {
    const auto& [aov_vs, aov_fs] = aov_shaders();
    im.aov_program = program(aov_vs, aov_fs, reflect_variant(aov_vs, aov_fs));
  }
  // Every handle resolved and every resource sized before anything is recorded.
  Impl::FramePlan plan;
  plan.draws = im.resolve(f);
  plan.aov = f.aovs ? im.programs[im.aov_program.id - 1].get() : nullptr;
  plan.kinds = f.aovs ? 2 : 1;
  TargetGpu& target = im.target(f.width, f.height);
  im.reserve(plan);
  im.write_descriptors(f, plan);
  for (int k = 0; k < plan.kinds; ++k)
    for (size_t i = 0; i < plan.draws.size(); ++i) im.pipeline(plan.program(Kind(k), i), Kind(k));
  im.ctx.submit_and_wait([&](VkCommandBuffer cb) { im.record(cb, plan, target, w, h); });

  auto read = [&](const Buffer& b) {
    ImageRGBA img{f.width, f.height, std::vector<glm::vec4>(size_t(w) * size_t(h))};
    std::memcpy(img.pixels.data(), b.mapped, img.pixels.size() * sizeof(glm::vec4));
    return img;
  };
  Frame out;
  out.color = read(target.readback[kShaded][0]);
  if (f.aovs) {
    out.position = read(target.readback[kAov][0]);
    out.normal = read(target.readback[kAov][1]);
    out.uv = read(target.readback[kAov][2]);
  }
  ++im.stats.frames;
  im.stats.draws += plan.draws.size();
  return out;
}

}  // namespace glint::vk
