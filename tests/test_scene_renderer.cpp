// The persistent renderer (scene_renderer.hpp): many draws in one frame with
// depth testing checked against the CPU reference on the same frame's AOVs,
// the draw-index AOV, pipeline and upload reuse over many frames, and the
// cube-face matrices of the capture pass. Runs under the validation layer.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>
#include <glm/ext/matrix_transform.hpp>

#include "glint/compiler/reflection.hpp"
#include "glint/compiler/variant_compiler.hpp"
#include "glint/runtime/scene_renderer.hpp"
#include "glint/runtime/verify.hpp"

using namespace glint;
using namespace glint::vk;

namespace {

Context& context() {
  static std::unique_ptr<Context> ctx = [] {
    std::string error;
    ContextOptions o;
    o.validation = true;
    auto c = Context::create(o, error);
    if (!c) ADD_FAILURE() << error;
    return c;
  }();
  return *ctx;
}

struct Program {
  Features features;
  SpirvWords vs, fs;
  nlohmann::json reflection;
};

Program compile_features(const Features& f) {
  BuildStats stats;
  std::string log;
  VariantArtifacts a = compile_variant({f.key(), f.name(), f}, CompileOptions{{}, {Target::spirv}}, stats, log);
  EXPECT_TRUE(a.ok) << log;
  return {f, bytes_to_words(a.blobs.at("spv.vert")), bytes_to_words(a.blobs.at("spv.frag")),
          nlohmann::json::parse(a.blobs.at("reflection.json"))};
}

Features lit_features() {
  Features f;
  f.term = {true, true, true, false};
  f.lights = 2;
  return f;
}

Features mirror_features() {
  Features f = lit_features();
  f.reflection = ReflectionMode::mirror;
  return f;
}

// An unlit program: the Material block's ambient colour, nothing else.
Program flat_program() {
  const char* vs = R"(#version 450
layout(location = 0) in vec3 in_position;
layout(set = 0, binding = 0, std140) uniform Transform { mat4 model; mat4 view_proj; } transform;
void main() { gl_Position = transform.view_proj * (transform.model * vec4(in_position, 1.0)); })";
  const char* fs = R"(#version 450
layout(set = 0, binding = 1, std140) uniform Material { vec3 ambient_color; } material;
layout(location = 0) out vec4 out_color;
void main() { out_color = vec4(material.ambient_color, 1.0); })";
  auto v = compile_glsl_to_spirv(vs, Stage::vertex);
  auto f = compile_glsl_to_spirv(fs, Stage::fragment);
  EXPECT_TRUE(v.ok && f.ok) << v.log << f.log;
  return {{}, v.words, f.words, reflect_variant(v.words, f.words)};
}

std::vector<reference::PointLight> lights_a() {
  return {{{1.5, 2.0, 2.5}, {1.0, 0.9, 0.8}, {1.0, 1.0, 1.0}}, {{-2.0, -0.5, 1.5}, {0.2, 0.3, 0.9}, {0.5, 0.5, 0.9}}};
}
std::vector<reference::PointLight> lights_b() {
  return {{{-1.0, 2.5, 2.0}, {0.9, 0.9, 0.5}, {0.8, 0.8, 0.8}}, {{2.5, 0.0, 1.0}, {0.8, 0.2, 0.2}, {0.9, 0.4, 0.4}}};
}

reference::MaterialValues material_with(glm::dvec3 diffuse) {
  reference::MaterialValues m;
  m.color = {glm::dvec3(0.05), diffuse, glm::dvec3(0.8), glm::dvec3(0.0)};
  m.power = 24.0;
  return m;
}

glm::mat4 placed(glm::vec3 at, float scale) {
  return glm::scale(glm::translate(glm::mat4(1.0f), at), glm::vec3(scale));
}

// The draw as the one-draw verification sees it, for the CPU reference.
Draw reference_draw(const FrameDraw& fd, const FrameDesc& desc, const cube::Chain* environment) {
  Draw d;
  d.model = fd.model;
  d.shading_eye = desc.eye;
  d.lights = fd.lights;
  d.material = fd.material;
  d.probe = fd.probe;
  d.environment = environment;
  return d;
}

// The frame restricted to the pixels draw k won (uv.z = k + 1).
Frame only_draw(const Frame& f, size_t k) {
  Frame m = f;
  for (size_t p = 0; p < m.color.pixels.size(); ++p)
    if (f.uv.pixels[p].z != float(k + 1)) {
      m.color.pixels[p] = glm::vec4(0.0f);
      m.position.pixels[p].w = 0.0f;
    }
  return m;
}

size_t covered(const Frame& f) {
  size_t n = 0;
  for (const auto& p : f.position.pixels) n += p.w == 1.0f;
  return n;
}

std::string validation_log() { return fmt::format("{}", fmt::join(context().validation_messages(), "\n")); }

}  // namespace

// Two overlapping spheres: the nearer wins whatever the draw order, the
// overlap shows exactly the nearer sphere's own pixels, and every pixel of
// both matches the CPU reference evaluated from the same frame's AOVs.
TEST(SceneRenderer, NearerDrawWinsAndMatchesTheReference) {
  Renderer r(context());
  Program lit = compile_features(lit_features());
  Mesh sphere = make_sphere(1.0f, 32, 16);
  FrameDraw far_d, near_d;
  far_d.mesh = near_d.mesh = r.upload(sphere);
  far_d.program = near_d.program = r.program(lit.vs, lit.fs, lit.reflection);
  far_d.model = placed({0.0f, 0.0f, 0.0f}, 0.8f);
  far_d.material = material_with({0.8, 0.2, 0.2});
  far_d.lights = lights_a();
  near_d.model = placed({0.5f, 0.25f, 0.9f}, 0.5f);
  near_d.material = material_with({0.2, 0.4, 0.9});
  near_d.lights = lights_b();
  Camera cam;
  cam.eye = {0.0, 0.0, 4.0};
  FrameDesc desc;
  desc.width = desc.height = 64;
  desc.view_proj = cam.view_proj(64, 64);
  desc.eye = cam.eye;
  desc.draws = {far_d, near_d};
  const Frame both = r.render_frame(desc);
  desc.draws = {near_d, far_d};
  const Frame swapped = r.render_frame(desc);
  desc.draws = {far_d};
  const Frame solo_far = r.render_frame(desc);
  desc.draws = {near_d};
  const Frame solo_near = r.render_frame(desc);

  size_t overlap = 0, wrong_winner = 0, order_differs = 0;
  for (size_t p = 0; p < both.color.pixels.size(); ++p) {
    order_differs += both.color.pixels[p] != swapped.color.pixels[p];
    if (solo_far.position.pixels[p].w != 1.0f || solo_near.position.pixels[p].w != 1.0f) continue;
    ++overlap;
    wrong_winner += both.uv.pixels[p].z != 2.0f || swapped.uv.pixels[p].z != 1.0f ||
                    both.color.pixels[p] != solo_near.color.pixels[p] ||
                    both.position.pixels[p] != solo_near.position.pixels[p];
  }
  EXPECT_GT(overlap, 100u) << "the spheres must overlap on screen";
  EXPECT_EQ(wrong_winner, 0u);
  EXPECT_EQ(order_differs, 0u) << "the draw order must not change the picture";

  desc.draws = {far_d, near_d};
  const Features& f = lit.features;
  double worst = 0.0;
  for (size_t k = 0; k < 2; ++k) {
    Comparison c = compare(only_draw(both, k), reference_draw(desc.draws[k], desc, nullptr), f,
                           tolerance_for(f.precision));
    EXPECT_TRUE(c.passed()) << "draw " << k << ": " << c.summary();
    EXPECT_GT(c.pixels, 150u);
    worst = std::max(worst, c.max_abs);
  }
  EXPECT_EQ(r.stats().pipelines_created, 2u) << "one shaded pipeline and the AOV pipeline";
  EXPECT_TRUE(context().validation_messages().empty()) << validation_log();
  fmt::print("depth ordering: {} overlapping pixels, worst max abs error against the reference {:.3g}\n", overlap,
             worst);
}

// Fifty spheres of two variants (lit, and mirror-reflecting a cube) in one
// frame: each sphere's centre pixel carries its draw index, the background
// 0, and every draw's pixels match the reference.
TEST(SceneRenderer, FiftyDrawsWithDrawIndexAov) {
  Renderer r(context());
  Program lit = compile_features(lit_features());
  Program mirror = compile_features(mirror_features());
  const ProgramHandle progs[2] = {r.program(lit.vs, lit.fs, lit.reflection),
                                  r.program(mirror.vs, mirror.fs, mirror.reflection)};
  const cube::Chain environment = cube::make_test_pattern(16, 5);
  const CubeHandle env = r.upload(environment);
  Mesh sphere = make_sphere(1.0f, 24, 12);
  const MeshHandle mesh = r.upload(sphere);
  Camera cam;
  cam.eye = {0.0, 0.0, 6.0};
  FrameDesc desc;
  desc.width = 200;
  desc.height = 120;
  desc.view_proj = cam.view_proj(desc.width, desc.height);
  desc.eye = cam.eye;
  std::vector<glm::vec3> centres;
  for (int i = 0; i < 50; ++i) {
    const glm::vec3 c{-2.25f + 0.5f * float(i % 10), -1.0f + 0.5f * float(i / 10), 0.1f * float(i % 3)};
    FrameDraw d;
    d.mesh = mesh;
    d.program = progs[i % 2];
    d.model = placed(c, 0.2f);
    d.material = material_with({0.2 + 0.015 * i, 0.5, 0.9 - 0.015 * i});
    d.material.reflectance = 0.5;
    d.lights = i % 3 ? lights_a() : lights_b();
    d.environment = env;
    desc.draws.push_back(d);
    centres.push_back(c);
  }
  const Frame fr = r.render_frame(desc);
  size_t wrong_index = 0;
  for (size_t i = 0; i < centres.size(); ++i) {
    const glm::vec4 clip = desc.view_proj * glm::vec4(centres[i], 1.0f);
    const int x = int((clip.x / clip.w + 1.0f) * 0.5f * float(desc.width));
    const int y = int((clip.y / clip.w + 1.0f) * 0.5f * float(desc.height));
    wrong_index += fr.uv.at(x, y).z != float(i + 1);
  }
  EXPECT_EQ(wrong_index, 0u);
  EXPECT_EQ(fr.uv.at(0, 0).z, 0.0f);
  EXPECT_EQ(fr.uv.at(desc.width - 1, desc.height - 1).z, 0.0f);
  double worst = 0.0;
  size_t verified = 0;
  for (size_t k = 0; k < desc.draws.size(); ++k) {
    const Features& f = (k % 2 ? mirror : lit).features;
    Comparison c = compare(only_draw(fr, k), reference_draw(desc.draws[k], desc, &environment), f,
                           tolerance_for(f.precision));
    EXPECT_TRUE(c.passed()) << "draw " << k << ": " << c.summary();
    EXPECT_GT(c.pixels, 20u);
    worst = std::max(worst, c.max_abs);
    verified += c.passed();
  }
  EXPECT_EQ(r.stats().pipelines_created, 3u) << "two shaded pipelines and the AOV pipeline";
  EXPECT_EQ(r.stats().draws, 50u);
  EXPECT_TRUE(context().validation_messages().empty()) << validation_log();
  fmt::print("50 draws: {} covered pixels, {} of 50 draws verified, worst max abs error {:.3g}\n", covered(fr),
             verified, worst);
}

// 200 frames of the same draws build nothing after the first: no pipeline,
// upload, target, pool or buffer, the same Vulkan objects alive, and the
// same pixels. Re-registering the modules gives the same program.
TEST(SceneRenderer, TwoHundredFramesReuseEverything) {
  Renderer r(context());
  Program lit = compile_features(lit_features());
  Program mirror = compile_features(mirror_features());
  const cube::Chain environment = cube::make_test_pattern(8, 4);
  const CubeHandle env = r.upload(environment);
  Mesh sphere = make_sphere(1.0f, 16, 8), box = make_box(1.0f);
  const MeshHandle meshes[2] = {r.upload(sphere), r.upload(box)};
  Camera cam;
  FrameDesc desc;
  desc.width = desc.height = 32;
  desc.view_proj = cam.view_proj(32, 32);
  desc.eye = cam.eye;
  auto build = [&] {
    desc.draws.clear();
    for (int i = 0; i < 6; ++i) {
      FrameDraw d;
      d.mesh = meshes[i % 2];
      const Program& p = i % 2 ? mirror : lit;
      d.program = r.program(p.vs, p.fs, p.reflection);
      d.model = placed({-1.0f + 0.4f * float(i), 0.3f * float(i % 2), 0.0f}, 0.25f);
      d.material = material_with({0.7, 0.6, 0.1 * i});
      d.material.reflectance = 0.4;
      d.lights = lights_a();
      d.environment = env;
      desc.draws.push_back(d);
    }
  };
  build();
  const Frame first = r.render_frame(desc);
  const RendererStats s1 = r.stats();
  Frame last;
  for (int i = 1; i < 200; ++i) {
    build();
    last = r.render_frame(desc);
  }
  const RendererStats s200 = r.stats();
  EXPECT_EQ(s200.frames, 200u);
  EXPECT_EQ(s200.draws, 1200u);
  EXPECT_EQ(s1.pipelines_created, 3u);
  EXPECT_EQ(s200.pipelines_created, s1.pipelines_created);
  EXPECT_EQ(s200.programs, 3u) << "lit, mirror and the AOV program";
  EXPECT_EQ(s200.mesh_uploads, 2u);
  EXPECT_EQ(s200.cube_uploads, 1u);
  EXPECT_EQ(s200.targets_created, 1u);
  EXPECT_EQ(s200.descriptor_pool_grows, s1.descriptor_pool_grows);
  EXPECT_EQ(s200.uniform_buffer_grows, s1.uniform_buffer_grows);
  EXPECT_EQ(s200.live_objects, s1.live_objects);
  EXPECT_EQ(first.color.pixels, last.color.pixels);
  EXPECT_EQ(first.uv.pixels, last.uv.pixels);
  // Another size: one more target, no pipeline (viewport and scissor are dynamic).
  desc.width = 48;
  desc.view_proj = cam.view_proj(48, 32);
  Frame wide = r.render_frame(desc);
  EXPECT_EQ(r.stats().targets_created, 2u);
  EXPECT_EQ(r.stats().pipelines_created, s1.pipelines_created);
  EXPECT_GT(covered(wide), 50u);
  // A released cube frees its objects.
  const uint64_t before = r.stats().live_objects;
  r.release(r.upload(environment));
  EXPECT_EQ(r.stats().live_objects, before);
  EXPECT_TRUE(context().validation_messages().empty()) << validation_log();
  fmt::print("200 frames: {} pipelines, {} Vulkan objects alive throughout\n", s200.pipelines_created,
             s200.live_objects);
}

// Inputs a draw does not give, or handles that are not the renderer's, are
// errors naming what is missing.
TEST(SceneRenderer, MissingInputsAreErrors) {
  Renderer r(context());
  Program mirror = compile_features(mirror_features());
  Mesh sphere = make_sphere(1.0f, 8, 4);
  FrameDesc desc;
  FrameDraw d;
  d.mesh = r.upload(sphere);
  d.program = r.program(mirror.vs, mirror.fs, mirror.reflection);
  desc.draws = {d};
  try {
    r.render_frame(desc);
    ADD_FAILURE() << "no environment: must throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("environment"), std::string::npos) << e.what();
  }
  desc.draws[0].mesh = MeshHandle{999};
  EXPECT_THROW(r.render_frame(desc), std::runtime_error);
  desc.draws[0] = d;
  desc.draws[0].program = ProgramHandle{};
  EXPECT_THROW(r.render_frame(desc), std::runtime_error);
}

// Each texel direction of each face projects to its own pixel centre, in
// front of the camera and inside the depth range; the other faces' texel
// directions fall outside the face.
TEST(SceneRenderer, CubeFaceMatrixSeesTexelDirections) {
  const glm::dvec3 centre{0.3, 1.2, -0.4};
  const int s = 8;
  double worst = 0.0;
  for (int face = 0; face < 6; ++face) {
    const glm::mat4 vp = cube_face_view_proj(face, centre, 0.05, 50.0);
    for (int j = 0; j < s; ++j)
      for (int i = 0; i < s; ++i) {
        const glm::dvec3 dir = cube::texel_direction(face, s, i, j);
        for (double dist : {0.5, 3.0, 20.0}) {
          const glm::vec4 clip = vp * glm::vec4(glm::vec3(centre + dist * dir), 1.0f);
          ASSERT_GT(clip.w, 0.0f);
          const double x = (clip.x / clip.w + 1.0) * 0.5 * s, y = (clip.y / clip.w + 1.0) * 0.5 * s;
          worst = std::max({worst, std::abs(x - (i + 0.5)), std::abs(y - (j + 0.5))});
          EXPECT_GT(clip.z / clip.w, 0.0f);
          EXPECT_LT(clip.z / clip.w, 1.0f);
        }
        for (int other = 0; other < 6; ++other) {
          if (other == face) continue;
          const glm::dvec3 od = cube::texel_direction(other, s, i, j);
          const glm::vec4 clip = vp * glm::vec4(glm::vec3(centre + 2.0 * od), 1.0f);
          const bool inside = clip.w > 0.0f && std::abs(clip.x) < clip.w && std::abs(clip.y) < clip.w;
          EXPECT_FALSE(inside) << "face " << face << " sees texel " << i << "," << j << " of face " << other;
        }
      }
  }
  EXPECT_LT(worst, 1e-4);
  fmt::print("cube face matrices: worst pixel offset of a texel direction {:.3g}\n", worst);
}

// A room of six coloured walls around the capture point, rendered through
// the six face matrices: every texel of face f shows wall f's colour and
// draw index, and the AOV position seen there lies along the texel's
// direction (the face's orientation, not only its colour). The walls
// overhang each other, so the depth test must hide the overhangs.
TEST(SceneRenderer, CubeCaptureOfAColouredRoom) {
  Renderer r(context());
  Program flat = flat_program();
  const ProgramHandle prog = r.program(flat.vs, flat.fs, flat.reflection);
  const Mesh plane = make_plane(2.2f);  // y = 0, facing +Y
  const MeshHandle mesh = r.upload(plane);
  const glm::dvec3 centre{0.3, 1.2, -0.4};
  const double half = 2.0;
  const glm::dvec3 colours[6] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
  FrameDesc desc;
  desc.width = desc.height = 16;
  desc.eye = centre;
  for (int face = 0; face < 6; ++face) {
    const glm::dvec3 axis = cube::direction(face, 0.5, 0.5);  // the wall faces -axis, towards C
    const glm::dvec3 u = cube::direction(face, 1.0, 0.5) - axis, v = glm::cross(u, -axis);
    glm::mat4 model(1.0f);
    model[0] = glm::vec4(glm::vec3(u), 0.0f);
    model[1] = glm::vec4(glm::vec3(-axis), 0.0f);
    model[2] = glm::vec4(glm::vec3(v), 0.0f);
    model[3] = glm::vec4(glm::vec3(centre + half * axis), 1.0f);
    FrameDraw d;
    d.mesh = mesh;
    d.program = prog;
    d.model = model;
    d.material.color[0] = colours[face];
    desc.draws.push_back(d);
  }
  double worst_angle = 0.0;
  for (int face = 0; face < 6; ++face) {
    SCOPED_TRACE(fmt::format("face {}", face));
    desc.view_proj = cube_face_view_proj(face, centre, 0.05, 10.0);
    const Frame fr = r.render_frame(desc);
    size_t wrong = 0;
    for (int j = 0; j < desc.height; ++j)
      for (int i = 0; i < desc.width; ++i) {
        const glm::vec4 c = fr.color.at(i, j), p = fr.position.at(i, j);
        wrong += glm::dvec3(glm::vec3(c)) != colours[face] || c.a != 1.0f || fr.uv.at(i, j).z != float(face + 1) ||
                 p.w != 1.0f;
        const glm::dvec3 seen = glm::normalize(glm::dvec3(glm::vec3(p)) - centre);
        const glm::dvec3 want = glm::normalize(cube::texel_direction(face, desc.width, i, j));
        worst_angle = std::max(worst_angle, std::acos(std::clamp(glm::dot(seen, want), -1.0, 1.0)));
      }
    EXPECT_EQ(wrong, 0u);
  }
  EXPECT_LT(worst_angle, 1e-3);
  EXPECT_EQ(r.stats().pipelines_created, 2u);
  EXPECT_TRUE(context().validation_messages().empty()) << validation_log();
  fmt::print("cube capture of a coloured room: worst angle between a texel direction and the surface seen {:.3g} rad\n",
             worst_angle);
}

// Any validation message from any test fails the suite.
class ValidationClean : public ::testing::Environment {
 public:
  void TearDown() override { EXPECT_TRUE(context().validation_messages().empty()) << validation_log(); }
};
const auto* const kValidationClean = ::testing::AddGlobalTestEnvironment(new ValidationClean);
