#include "glint/probes/frame.hpp"

#include <chrono>
#include <map>

#include "glint/runtime/scene_renderer.hpp"

namespace glint::probes {

// Device copies of what the draws name, made on first use and kept for the
// renderer's lifetime (the scene does not change during a run).
struct FrameRenderer::State {
  explicit State(const vk::Context& ctx) : renderer(ctx) {}
  vk::Renderer renderer;
  std::map<const vk::Mesh*, vk::MeshHandle> meshes;
  std::map<const ImageRGBA*, vk::TextureHandle> textures;
  std::map<const cube::Chain*, vk::CubeHandle> cubes;
  std::map<const CompiledVariant*, vk::ProgramHandle> programs;

  vk::CubeHandle cube(const cube::Chain* c) {
    if (!c) return {};
    auto [it, added] = cubes.try_emplace(c);
    if (added) it->second = renderer.upload(*c);
    return it->second;
  }
};

FrameRenderer::FrameRenderer(const vk::Context& ctx) : ctx_(ctx), state_(std::make_unique<State>(ctx)) {}
FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::forget(const cube::Chain* chain) {
  auto it = state_->cubes.find(chain);
  if (it == state_->cubes.end()) return;
  state_->renderer.release(it->second);
  state_->cubes.erase(it);
}

SceneFrame FrameRenderer::render(const std::vector<DrawItem>& draws, const FrameView& view) {
  State& s = *state_;
  vk::FrameDesc desc;
  desc.width = view.width;
  desc.height = view.height;
  desc.view_proj = view.view_proj;
  desc.eye = view.eye;
  desc.aovs = view.aovs;
  for (const DrawItem& item : draws) {
    const SceneDraw& d = *item.draw;
    vk::FrameDraw fd;
    auto [mesh, new_mesh] = s.meshes.try_emplace(d.instance->mesh.get());
    if (new_mesh) mesh->second = s.renderer.upload(*d.instance->mesh);
    fd.mesh = mesh->second;
    fd.model = glm::mat4(d.instance->world);
    auto [prog, new_prog] = s.programs.try_emplace(item.variant);
    if (new_prog) prog->second = s.renderer.program(item.variant->vertex, item.variant->fragment, item.variant->reflection);
    fd.program = prog->second;
    fd.material = d.values;
    fd.lights = d.lights;
    for (size_t t = 0; t < 4; ++t) {
      const ImageRGBA* img = d.textures[t];
      if (!img) continue;
      auto [tex, added] = s.textures.try_emplace(img);
      if (added) tex->second = s.renderer.upload(*img);
      fd.textures[t] = tex->second;
    }
    fd.environment = s.cube(item.environment);
    fd.probe = item.probe;
    fd.probe_distance = s.cube(item.probe.inverse_distance);
    desc.draws.push_back(fd);
  }
  const auto t0 = std::chrono::steady_clock::now();
  vk::Frame f = s.renderer.render_frame(desc);
  SceneFrame out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.color = std::move(f.color);
  if (view.aovs) {
    out.position = std::move(f.position);
    out.normal = std::move(f.normal);
    out.uv = std::move(f.uv);
    out.draw.resize(out.uv.pixels.size());
    for (size_t i = 0; i < out.draw.size(); ++i) out.draw[i] = int(out.uv.pixels[i].z + 0.5f) - 1;
  }
  return out;
}

}  // namespace glint::probes
