// Persistent offscreen renderer for scenes: meshes, textures, cube chains
// and programs are uploaded once and named by handles; graphics pipelines
// are built once per (program, target kind) and render targets once per
// size. A frame draws many draws with one view_proj matrix (a camera, or one
// face of a cube capture) into one RGBA32F colour target with depth testing,
// plus an optional AOV pass (docs on Frame in renderer.hpp). `vk::render`
// is a one-draw frame of a renderer made for the call.
//
// A cube capture from C is six frames of the same draws with
// view_proj = cube_face_view_proj(face, C, near, far) and eye = C, at the
// face size; the AOV position of each texel gives |X - C| for a distance
// cube. Nothing is culled, so the faces whose matrix mirrors the winding
// draw like the others.
//
// Frames are synchronous (render_frame returns after the read-back), so
// objects can be released between frames. The Context must outlive the
// Renderer; a Renderer is used from one thread at a time. Targets are kept
// per size until the renderer goes.
#pragma once

#include <array>
#include <optional>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "glint/runtime/renderer.hpp"

namespace glint::vk {

// Handles name objects of one Renderer; 0 is "none".
struct MeshHandle {
  uint32_t id = 0;
  explicit operator bool() const { return id != 0; }
};
struct TextureHandle {  // a 2D RGBA32F texture (repeat addressing)
  uint32_t id = 0;
  explicit operator bool() const { return id != 0; }
};
struct CubeHandle {  // a cube chain with all its levels (clamp, seamless)
  uint32_t id = 0;
  explicit operator bool() const { return id != 0; }
};
struct ProgramHandle {  // a variant's two modules and their reflection
  uint32_t id = 0;
  explicit operator bool() const { return id != 0; }
};

// One draw of a frame: the values a Draw carries, minus the camera and
// target (the frame's), with the GPU objects named by handle.
struct FrameDraw {
  MeshHandle mesh;
  glm::mat4 model{1.0f};
  ProgramHandle program;
  reference::MaterialValues material;
  // The Material block's bytes, packed ahead (a package's
  // glint::package::pack_material_block); unset: filled from `material`.
  std::optional<std::vector<unsigned char>> material_block;
  std::vector<reference::PointLight> lights;  // per draw: each may take its own nearest lights
  std::array<TextureHandle, 4> textures{};   // per Term, for the textured inputs the program samples
  CubeHandle environment;                    // bound as `environment`
  // C, the proxy and offset(d)'s distance for the Probe block. The GPU reads
  // the inverse-distance cube through `probe_distance`, not through
  // probe.inverse_distance (which stays for the CPU reference).
  reference::ProbeValues probe;
  CubeHandle probe_distance;                 // bound as `probe_distance` (depth correction)
};

struct FrameDesc {
  int width = 64, height = 64;
  glm::mat4 view_proj{1.0f};  // Vulkan clip space: Camera::view_proj or cube_face_view_proj
  glm::dvec3 eye{0.0};        // the shading eye E
  std::vector<FrameDraw> draws;
  bool aovs = true;           // also run the AOV pass (Frame::position, normal, uv with the draw index)
};

// Counters for tests and benchmarks: a steady scene adds frames and draws
// and nothing else.
struct RendererStats {
  uint64_t frames = 0, draws = 0;
  uint64_t programs = 0;           // distinct programs registered
  uint64_t pipelines_created = 0;  // vkCreateGraphicsPipelines calls
  uint64_t mesh_uploads = 0, texture_uploads = 0, cube_uploads = 0;
  uint64_t targets_created = 0;    // render-target sets (one per size)
  uint64_t descriptor_pool_grows = 0, uniform_buffer_grows = 0;  // per-frame pools outgrown
  uint64_t live_objects = 0;       // Vulkan objects (and mappings) the renderer holds now
};

// What rendering one w×h frame takes, for the memory budget (budget.hpp):
// the targets the renderer allocates per size (the shaded pass's colour,
// depth and readback, the AOV pass's three colours, depth and readbacks:
// 136 bytes a pixel) and the frame read back and encoded (40 bytes a pixel).
uint64_t frame_bytes(int width, int height);

class Renderer {
 public:
  explicit Renderer(const Context& ctx);
  ~Renderer();  // waits for the device and frees every object
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads copy the data; the source may go away afterwards. Throws
  // std::runtime_error on a Vulkan failure or data the device cannot hold.
  MeshHandle upload(const Mesh& mesh);
  TextureHandle upload(const ImageRGBA& image);
  CubeHandle upload(const cube::Chain& chain);
  // Registers a program. Identical modules (same words) give the same handle,
  // so registering per frame builds nothing new. Throws when the reflection
  // asks for a sampler or vertex input the renderer cannot provide.
  ProgramHandle program(const SpirvWords& vertex, const SpirvWords& fragment, const nlohmann::json& reflection);

  // Frees an uploaded object (e.g. a re-captured cube); its handle becomes
  // invalid. Nothing is in flight between frames, so this is immediate.
  void release(MeshHandle h);
  void release(TextureHandle h);
  void release(CubeHandle h);

  // Draws the frame and reads it back. Draws are rasterised in order with
  // depth test LESS, so among equal depths the first draw wins. Throws
  // std::runtime_error on a Vulkan failure, an invalid handle, or a program
  // that samples an input the draw does not give.
  Frame render_frame(const FrameDesc& frame);

  const RendererStats& stats() const;
  const Context& context() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The clip-space transform (Vulkan: y down, depth 0..1) of cube face `face`
// (cube::Face order +X, -X, +Y, -Y, +Z, -Z) seen from `center`: pixel (i, j)
// of an S x S target (row j = 0 first in memory) looks exactly along
// cube::texel_direction(face, S, i, j), so a frame rendered with it is level
// 0 of that face as the cube samplers read it. near/far bound the depth
// along the face's major axis.
glm::mat4 cube_face_view_proj(int face, const glm::dvec3& center, double near, double far);

}  // namespace glint::vk
