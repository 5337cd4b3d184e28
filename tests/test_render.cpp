// Every variant of the sample library rendered on the Vulkan driver (lavapipe
// here) with the validation layer on, and its pixels checked against the
// independent CPU reference. Also: a planted bug must be caught.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "glint/compiler/emit_glsl.hpp"
#include "glint/compiler/reflection.hpp"
#include "glint/compiler/variant_compiler.hpp"
#include "glint/runtime/verify.hpp"
#include "glint/cubemap/ktx2.hpp"
#include "glint/runtime/gltf.hpp"
#include "glint/runtime/verify_scene.hpp"
#include "support/test_support.hpp"

using namespace glint;
using namespace glint::vk;
namespace fs = std::filesystem;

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

// The shared verification scene, with a helper for compiled artifacts.
struct TestScene : VerificationScene {
  Draw draw_for(const VariantArtifacts& a, const Material* m) const {
    return draw(bytes_to_words(a.blobs.at("spv.vert")), bytes_to_words(a.blobs.at("spv.frag")),
                nlohmann::json::parse(a.blobs.at("reflection.json")),
                m ? material_values(*m) : reference::MaterialValues{});
  }
};

}  // namespace

TEST(Render, EverySampleVariantMatchesTheReference) {
  glint::test::SampleBuild samples = glint::test::build_samples();
  const Plan& plan = samples.plan;
  const auto& artifacts = samples.artifacts;
  auto& owner = samples.owner;  // a material that uses each variant supplies its values

  TestScene scene;
  std::map<std::string, double> worst;  // per precision
  size_t verified = 0;
  for (size_t i = 0; i < plan.variants.size(); ++i) {
    const Variant& v = plan.variants[i];
    SCOPED_TRACE(v.name);
    Draw d = scene.draw_for(artifacts[i], owner[v.key]);
    Frame f = render(context(), d);
    Comparison c = compare(f, d, v.features, tolerance_for(v.features.precision));
    EXPECT_TRUE(c.passed()) << v.name << ": " << c.summary();
    EXPECT_GT(c.pixels, 300u) << "the sphere must cover the frame";
    auto& w = worst[precision_name(v.features.precision)];
    w = std::max(w, c.max_abs);
    verified += c.passed();
  }
  EXPECT_TRUE(context().validation_enabled()) << "the suite must run under the validation layer";
  EXPECT_TRUE(context().validation_messages().empty()) << fmt::format("{}", fmt::join(context().validation_messages(), "\n"));
  fmt::print("render suite on {}: {} of {} variants verified; worst max abs error: full {:.3g}, relaxed {:.3g}\n",
             context().device_name(), verified, plan.variants.size(), worst["full"], worst["relaxed"]);
}

// A deliberately wrong shader must fail verification: the specular lobe's
// sign is flipped in the generated GLSL before compiling.
TEST(Render, PlantedBugIsCaught) {
  Features f;
  f.term = {true, true, true, false};
  f.lights = 2;
  GlslSource src = emit_glsl(f);
  const std::string good = "c_sum += c_specular";
  auto at = src.fragment.find(good);
  ASSERT_NE(at, std::string::npos);
  src.fragment.replace(at, good.size(), "c_sum -= c_specular");
  auto vs = compile_glsl_to_spirv(src.vertex, Stage::vertex);
  auto fs = compile_glsl_to_spirv(src.fragment, Stage::fragment);
  ASSERT_TRUE(vs.ok && fs.ok) << vs.log << fs.log;
  VariantArtifacts a;
  a.blobs["spv.vert"] = words_to_bytes(vs.words);
  a.blobs["spv.frag"] = words_to_bytes(fs.words);
  a.blobs["reflection.json"] = reflect_variant(vs.words, fs.words).dump();
  TestScene scene;
  Draw d = scene.draw_for(a, nullptr);
  d.material.power = 8;
  Comparison c = compare(render(context(), d), d, f, tolerance_for(f.precision));
  EXPECT_FALSE(c.passed()) << c.summary();
  EXPECT_GT(c.over, 20u) << c.summary();
  fmt::print("planted bug (specular sign): {}\n", c.summary());
}

// The cross-API outputs verified by pixels: HLSL (SM 5.0 and 6.0) back
// through glslang's HLSL front end, GLSL 330 back through glslang with
// auto-mapped locations and bindings, each rendered and compared with the
// same reference and tolerance as the SPIR-V. (GLSL ES 300 cannot become
// SPIR-V through glslang; MSL has no compiler here.)
TEST(Render, CrossApiRoundTripsMatchByPixels) {
  glint::test::SampleBuild samples = glint::test::build_samples();
  const Plan& plan = samples.plan;
  const auto& artifacts = samples.artifacts;
  auto& owner = samples.owner;  // a material that uses each variant supplies its values
  TestScene scene;
  std::map<std::string, std::pair<size_t, double>> per_target;  // verified, worst max abs
  for (size_t i = 0; i < plan.variants.size(); ++i) {
    const Variant& v = plan.variants[i];
    const Blobs& b = artifacts[i].blobs;
    for (const char* target : {"hlsl50", "hlsl60", "glsl330"}) {
      SCOPED_TRACE(fmt::format("{} {}", v.name, target));
      const std::string& vs = b.at(fmt::format("{}.vert", target));
      const std::string& fs = b.at(fmt::format("{}.frag", target));
      ProgramSpirv back = std::string(target) == "glsl330" ? glsl330_program_to_spirv(vs, fs) : hlsl_program_to_spirv(vs, fs);
      ASSERT_TRUE(back.ok) << back.log;
      ASSERT_TRUE(validate_spirv(back.vertex).ok && validate_spirv(back.fragment).ok);
      Draw d = scene.draw_for(artifacts[i], owner[v.key]);
      d.vertex = back.vertex;
      d.fragment = back.fragment;
      d.reflection = reflect_variant(back.vertex, back.fragment);
      Comparison c = compare(render(context(), d), d, v.features, tolerance_for(v.features.precision));
      EXPECT_TRUE(c.passed()) << c.summary();
      auto& [n, worst] = per_target[target];
      n += c.passed();
      worst = std::max(worst, c.max_abs);
    }
  }
  EXPECT_TRUE(context().validation_messages().empty()) << fmt::format("{}", fmt::join(context().validation_messages(), "\n"));
  for (const auto& [target, r] : per_target)
    fmt::print("round trip {}: {} of {} variants verified by pixels, worst max abs error {:.3g}\n", target, r.first,
               plan.variants.size(), r.second);
}

namespace {
VariantArtifacts compile_features(const Features& f) {
  BuildStats stats;
  std::string log;
  VariantArtifacts a = compile_variant({f.key(), f.name(), f}, CompileOptions{{}, {Target::spirv}}, stats, log);
  EXPECT_TRUE(a.ok) << log;
  return a;
}
bool all_finite(const ImageRGBA& img) {
  for (const auto& p : img.pixels)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  return true;
}
}  // namespace

// Extreme parameters are defined behaviour: GPU and CPU agree and no NaN or
// Inf reaches the output (docs/shading.md lists the rules).
TEST(Render, ExtremeCasesAgreeAndStayFinite) {
  TestScene scene;
  struct Case {
    const char* what;
    std::function<void(Draw&)> tweak;
  };
  const Case cases[] = {
      {"gloss 0", [](Draw& d) { d.material.gloss = 0.0; }},
      {"gloss 1", [](Draw& d) { d.material.gloss = 1.0; }},
      {"power 0 (pow(0,0) = 1)", [](Draw& d) { d.material.power = 0.0; }},
      {"power 1", [](Draw& d) { d.material.power = 1.0; }},
      {"power 1e6", [](Draw& d) { d.material.power = 1e6; }},
      {"intensities 0", [](Draw& d) { d.material.intensity = {0.0, 0.0, 0.0}; }},
      {"intensities 1e6", [](Draw& d) { d.material.intensity = {1e6, 1e6, 1e6}; }},
      {"lights behind the surface", [](Draw& d) {
         for (auto& l : d.lights) l.position = glm::dvec3(0.0, 1.2, 0.0) - 0.1 * (l.position - glm::dvec3(0.0, 1.2, 0.0));
       }},
      {"light at the centre", [](Draw& d) { d.lights[0].position = {0.0, 1.2, 0.0}; }},
  };
  for (Precision prec : {Precision::full, Precision::relaxed}) {
    Features f;
    f.term = {true, true, true, true};
    f.reflection = ReflectionMode::blurred;
    f.correction = CorrectionKind::box;
    f.lights = 4;
    f.precision = prec;
    VariantArtifacts a = compile_features(f);
    for (const Case& c : cases) {
      SCOPED_TRACE(fmt::format("{} {}", c.what, precision_name(prec)));
      Draw d = scene.draw_for(a, nullptr);
      d.material.color = {glm::dvec3(0.1), glm::dvec3(0.6, 0.5, 0.4), glm::dvec3(1.0), glm::dvec3(0.05)};
      d.material.reflectance = 0.3;
      d.material.gloss = 0.5;
      c.tweak(d);
      Frame fr = render(context(), d);
      EXPECT_TRUE(all_finite(fr.color));
      // Relaxed variants clamp to fp16's range (documented); the reference
      // models the same clamps, so they are compared like the rest.
      if (prec == Precision::relaxed) {
        for (const auto& p : fr.color.pixels) EXPECT_LE(p.x, 65504.0f);
      }
      Comparison cmp = compare(fr, d, f, tolerance_for(prec));
      EXPECT_TRUE(cmp.passed()) << cmp.summary();
    }
  }
}

// The probe's stability cases (issue 12), on the GPU against the reference,
// for every correction kind: P == C; P on a face, an edge and a corner of
// the box (the sphere pokes through them); ray components of +0 and -0 (the
// eye shares a pixel's x or y exactly, on a plane facing +Z); a
// zero-thickness box; huge proxies; a sphere of radius 1e-6; a distance
// cube that is infinitely far (w = 0) over a whole face. No NaN or Inf.
TEST(Render, ProbeStabilityCasesAgreeAndStayFinite) {
  TestScene scene;
  cube::Chain sky = scene.probe_distance;  // the box cube with a skylight: nothing hit through +Y
  for (auto& texel : sky.levels[0].faces[cube::pos_y]) texel.r = 0.0f;
  Mesh plane = make_plane(0.8f);
  // A rasterised position of the sphere, for P == C.
  Features plain;
  plain.term = {true, false, false, false};
  Frame first = render(context(), scene.draw_for(compile_features(plain), nullptr));
  auto covered = std::find_if(first.position.pixels.begin(), first.position.pixels.end(),
                              [](const glm::vec4& p) { return p.w == 1.0f; });
  ASSERT_NE(covered, first.position.pixels.end());
  const glm::dvec3 on_sphere = glm::dvec3(glm::vec3(*covered));

  struct Case {
    const char* what;
    std::function<void(Draw&)> tweak;
  };
  const Case cases[] = {
      {"bathroom probe", [](Draw&) {}},
      {"P == C", [&](Draw& d) { d.probe.center = on_sphere; }},
      {"P on a face", [](Draw& d) { d.probe.box_max.x = 0.0; }},
      {"P on an edge", [](Draw& d) { d.probe.box_max.x = 0.0, d.probe.box_max.y = 1.2; }},
      {"P on a corner", [](Draw& d) { d.probe.box_max = {0.0, 1.2, 0.0}, d.probe.center = {-0.5, 0.8, -0.5}; }},
      {"zero-thickness box", [](Draw& d) { d.probe.box_min.y = d.probe.box_max.y = 1.1; }},
      {"huge proxy", [](Draw& d) {
         d.probe.box_min = glm::dvec3(-1e30), d.probe.box_max = glm::dvec3(1e30), d.probe.radius = 1e30;
         d.probe.offset_distance = 1e30;
       }},
      {"sphere radius 1e-6", [](Draw& d) { d.probe.radius = 1e-6; }},
      {"infinite distance (skylight)", [&](Draw& d) { d.probe.inverse_distance = &sky; }},
      {"+0/-0 ray components", [&](Draw& d) {
         d.mesh = &plane;
         d.model = glm::mat4(1.0f);
         d.model[3] = glm::vec4(0.0f, 1.0f, 0.0f, 1.0f);
         d.camera.eye = {0.05, 2.2, 0.3};  // above the plane (it faces +Y)
         d.camera.target = {0.0, 1.0, 0.0};
       }},
  };
  struct Kind {
    CorrectionKind kind;
    int steps;
    bool blur;
  };
  const Kind kinds[] = {{CorrectionKind::offset, 0, false}, {CorrectionKind::sphere, 0, false},
                        {CorrectionKind::box, 0, false},    {CorrectionKind::depth, 0, false},
                        {CorrectionKind::depth, 4, true},   {CorrectionKind::box, 0, true},
                        {CorrectionKind::sphere, 0, true}};
  double worst = 0;
  size_t checks = 0, pixels = 0;
  for (const Kind& k : kinds) {
    Features f;
    f.term = {true, true, false, false};
    f.reflection = ReflectionMode::blurred;
    f.correction = k.kind;
    f.depth_steps = k.steps;
    f.distance_blur = k.blur;
    f.lights = 1;
    VariantArtifacts a = compile_features(f);
    for (const Case& c : cases) {
      // A 1e-6 sphere with the distance blur sits on the |X - C| < 1e-6
      // guard itself: fp32 and double may take different sides of it.
      if (k.blur && std::string(c.what) == "sphere radius 1e-6") continue;
      SCOPED_TRACE(fmt::format("{} / {}", f.name(), c.what));
      Draw d = scene.draw_for(a, nullptr);
      d.material.reflectance = 0.7;
      d.material.gloss = 0.6;
      c.tweak(d);
      Frame fr = render(context(), d);
      EXPECT_TRUE(all_finite(fr.color));
      if (std::string(c.what) == "+0/-0 ray components") {
        // Eye straight above a rasterised pixel (same x and z): there I, and
        // R = (±0, 1, ±0), have exact zero components.
        auto px = std::find_if(fr.position.pixels.begin(), fr.position.pixels.end(),
                               [](const glm::vec4& p) { return p.w == 1.0f; });
        ASSERT_NE(px, fr.position.pixels.end());
        d.shading_eye = glm::dvec3(px->x, 2.2, px->z);
        fr = render(context(), d);
        EXPECT_TRUE(all_finite(fr.color));
      }
      Comparison cmp = compare(fr, d, f, tolerance_for(f.precision));
      EXPECT_TRUE(cmp.passed()) << cmp.summary();
      worst = std::max(worst, cmp.max_abs);
      ++checks;
      pixels += cmp.pixels;
    }
  }
  fmt::print("probe stability cases: {} checks, {} pixels, worst max abs error {:.3g}\n", checks, pixels, worst);
}

// Grazing light (N.L = 1e-7) and a zero-length interpolated normal, on a
// plane whose normals are all zero.
TEST(Render, DegenerateNormalsAndGrazingLight) {
  TestScene scene;
  Features f;
  f.term = {true, true, true, false};
  f.reflection = ReflectionMode::mirror;
  f.lights = 1;
  VariantArtifacts a = compile_features(f);
  Mesh plane = make_plane(0.8f);
  Draw d = scene.draw_for(a, nullptr);
  d.mesh = &plane;
  d.model = glm::mat4(1.0f);
  d.model[3] = glm::vec4(0.0f, 1.0f, 0.0f, 1.0f);
  d.material.reflectance = 0.4;
  // Grazing: N.L ~ 1e-7, scaled by an intensity of 1e6 so a wrong clamp or
  // a lost term shows far above the tolerance.
  d.lights = {{{5.0, 1.0 + 5.0 * 1e-7, 0.0}, {1e6, 1e6, 1e6}, {1, 1, 1}}};
  Comparison grazing = compare(render(context(), d), d, f, tolerance_for(f.precision));
  EXPECT_TRUE(grazing.passed()) << "grazing: " << grazing.summary();
  // The eye on the surface: exactly at the position one pixel rasterised
  // (V = 0 there, grazing everywhere else).
  Frame probe = render(context(), d);
  auto covered = std::find_if(probe.position.pixels.begin(), probe.position.pixels.end(),
                              [](const glm::vec4& p) { return p.w == 1.0f; });
  ASSERT_NE(covered, probe.position.pixels.end());
  d.shading_eye = glm::dvec3(glm::vec3(*covered));
  Comparison eye_on_surface = compare(render(context(), d), d, f, tolerance_for(f.precision));
  EXPECT_TRUE(eye_on_surface.passed()) << "eye on the surface: " << eye_on_surface.summary();
  d.shading_eye.reset();
  for (auto& n : plane.normals) n = glm::vec3(0.0f);
  Frame fr = render(context(), d);
  EXPECT_TRUE(all_finite(fr.color));
  Comparison zero = compare(fr, d, f, tolerance_for(f.precision));
  EXPECT_TRUE(zero.passed()) << "zero normal: " << zero.summary();
  fmt::print("grazing light: {}\nzero normal: {}\n", grazing.summary(), zero.summary());
}

// Unoptimised SPIR-V (-O0) draws the same pixels as the optimised modules.
TEST(Render, UnoptimisedModulesMatchOptimised) {
  SceneFilter filter;
  filter.light_counts = std::set<int>{2};
  BuildOptions o0;
  o0.compile = CompileOptions{OptLevel::none, {Target::spirv}};
  BuildOptions perf;
  perf.compile = CompileOptions{OptLevel::performance, {Target::spirv}};
  glint::test::SampleBuild s0 = glint::test::build_samples(filter, o0);
  glint::test::SampleBuild s2 = glint::test::build_samples(filter, perf);
  const Plan& plan = s2.plan;
  const auto& a0 = s0.artifacts;
  const auto& a2 = s2.artifacts;
  auto& owner = s2.owner;
  ASSERT_EQ(s0.plan.variants.size(), plan.variants.size());
  TestScene scene;
  double worst = 0;
  for (size_t i = 0; i < plan.variants.size(); ++i) {
    SCOPED_TRACE(plan.variants[i].name);
    Frame f0 = render(context(), scene.draw_for(a0[i], owner[plan.variants[i].key]));
    Frame f2 = render(context(), scene.draw_for(a2[i], owner[plan.variants[i].key]));
    Tolerance tol = tolerance_for(plan.variants[i].features.precision);
    size_t over = 0;
    for (size_t p = 0; p < f0.color.pixels.size(); ++p)
      for (int c = 0; c < 3; ++c) {
        double e = std::abs(double(f0.color.pixels[p][c]) - double(f2.color.pixels[p][c]));
        worst = std::max(worst, e);
        over += e > tol.abs + tol.rel * std::abs(double(f2.color.pixels[p][c]));
      }
    EXPECT_EQ(over, 0u);
  }
  fmt::print("-O0 vs -O: {} variants, worst pixel difference {:.3g}\n", plan.variants.size(), worst);
}

// The real test meshes from @pmndrs/assets (Draco-compressed glTF, decoded
// by the set-up into .cache/assets/decoded).
TEST(Render, RealGltfMeshesVerify) {
  const fs::path dir = glint::test::source_dir() / ".cache" / "assets" / "decoded";
  Features f;
  f.term = {true, true, true, false};
  f.model = SpecularModel::blinn;
  f.reflection = ReflectionMode::blurred;
  f.correction = CorrectionKind::sphere;
  f.lights = 2;
  VariantArtifacts a = compile_features(f);
  for (const char* name : {"bunny.glb", "suzi.glb"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(fs::exists(dir / name)) << "run tools/bootstrap.sh: it fetches and decodes the npm fixtures";
    TestScene scene;
    std::string error;
    ASSERT_TRUE(load_glb(dir / name, scene.mesh, error)) << error;
    EXPECT_GT(scene.mesh.indices.size(), 300u);
    Draw d = scene.draw_for(a, nullptr);
    d.material.reflectance = 0.3;
    d.material.gloss = 0.7;
    d.probe.radius = 2.5;
    Comparison c = compare(render(context(), d), d, f, tolerance_for(f.precision));
    EXPECT_TRUE(c.passed()) << c.summary();
    EXPECT_GT(c.pixels, 100u);
    fmt::print("{}: {} triangles, {}\n", name, scene.mesh.indices.size() / 3, c.summary());
  }
}

// An environment that went through a KTX2 file (RGBA16F) verifies like the
// in-memory one: the renderer and the reference sample the same chain.
TEST(Render, Ktx2EnvironmentVerifies) {
  Features f;
  f.term = {true, true, false, false};
  f.reflection = ReflectionMode::blurred;
  f.lights = 1;
  VariantArtifacts a = compile_features(f);
  TestScene scene;
  std::map<std::string, std::string> kv;
  std::string error;
  ASSERT_TRUE(cube::decode_ktx2(cube::encode_ktx2(cube::make_test_pattern(32, 6), {cube::Ktx2Format::rgba16f, {}}),
                                scene.environment, kv, error))
      << error;
  Draw d = scene.draw_for(a, nullptr);
  d.material.reflectance = 0.6;
  d.material.gloss = 0.35;
  Comparison c = compare(render(context(), d), d, f, tolerance_for(f.precision));
  EXPECT_TRUE(c.passed()) << c.summary();
}

// A texel-layout chain (glint.level_exponents not linear in the level): the
// shader's environment_lod and the reference pick the same levels, and a
// reference that ignored the table would not match the frame.
TEST(Render, TexelLayoutEnvironmentVerifies) {
  Features f;
  f.term = {true, true, false, false};
  f.reflection = ReflectionMode::blurred;
  f.lights = 1;
  VariantArtifacts a = compile_features(f);
  TestScene scene;
  std::map<std::string, std::string> kv;
  std::string error;
  // 32²: n = 64, 16, 4, 1 on 16² … 2² (gloss 0.5, 0.3, 0.1, −0.1).
  cube::Ktx2Options o{cube::Ktx2Format::rgba32f, {{"glint.level_exponents", "inf 64 16 4 1"}}};
  ASSERT_TRUE(cube::decode_ktx2(cube::encode_ktx2(cube::make_test_pattern(32, 5), o), scene.environment, kv, error))
      << error;
  ASSERT_TRUE(scene.environment.lod.has_value());
  for (double gloss : {0.2, 0.45, 0.75}) {
    scene.environment.lod = scene.environment.gloss_lod();
    Draw d = scene.draw_for(a, nullptr);
    d.material.reflectance = 0.8;
    d.material.gloss = gloss;
    const Frame frame = render(context(), d);
    Comparison c = compare(frame, d, f, tolerance_for(f.precision));
    EXPECT_TRUE(c.passed()) << "gloss " << gloss << ": " << c.summary();
    scene.environment.lod.reset();  // the linear table of 5 levels: other levels
    if (gloss < 0.3) {  // (the pattern's levels 0-2 are close enough that other glosses pass either way)
      EXPECT_FALSE(compare(frame, d, f, tolerance_for(f.precision)).passed()) << "gloss " << gloss;
    }
  }
}

// A variant without an eye (diffuse only) and a zero normal: N falls back to
// +Y on both sides.
TEST(Render, ZeroNormalWithoutEye) {
  Features f;
  f.term = {true, true, false, false};
  f.lights = 2;
  VariantArtifacts a = compile_features(f);
  TestScene scene;
  for (auto& n : scene.mesh.normals) n = glm::vec3(0.0f);
  Draw d = scene.draw_for(a, nullptr);
  Comparison c = compare(render(context(), d), d, f, tolerance_for(f.precision));
  EXPECT_TRUE(c.passed()) << c.summary();
}

// Any validation message from any test fails the suite.
class ValidationClean : public ::testing::Environment {
 public:
  void TearDown() override {
    EXPECT_TRUE(context().validation_messages().empty())
        << fmt::format("{}", fmt::join(context().validation_messages(), "\n"));
  }
};
const auto* const kValidationClean = ::testing::AddGlobalTestEnvironment(new ValidationClean);
