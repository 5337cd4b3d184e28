// Runtime figures (docs/performance.md): a 512x512 render with read-back,
// verified variants per second over the sample library, a pruned variant
// against the full one, -O0 against -O, and a 30-draw scene drawn by the
// persistent Renderer against 30 separate vk::render calls (which rebuild
// everything each call). Ratios are printed against a baseline measured in
// the same run.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "ratio_reporter.hpp"

#include "glint/compiler/loader.hpp"
#include "glint/compiler/sema.hpp"
#include "glint/compiler/variant_compiler.hpp"
#include "glint/runtime/scene_renderer.hpp"
#include "glint/runtime/verify.hpp"
#include "glint/runtime/verify_scene.hpp"

namespace fs = std::filesystem;
using namespace glint;
using namespace glint::vk;

namespace {

Context& context() {
  static std::unique_ptr<Context> ctx = [] {
    std::string error;
    auto c = Context::create({}, error);
    if (!c) {
      fmt::print(stderr, "{}\n", error);
      std::abort();
    }
    return c;
  }();
  return *ctx;
}

VariantArtifacts compile(const Features& f, OptLevel opt) {
  BuildStats stats;
  std::string log;
  auto a = compile_variant({f.key(), f.name(), f}, CompileOptions{opt, {Target::spirv}}, stats, log);
  if (!a.ok) std::abort();
  return a;
}

Features full_variant() {
  Features f;
  f.term = {true, true, true, true};
  f.textured = {false, true, true, false};
  f.reflection = ReflectionMode::blurred;
  f.correction = CorrectionKind::box;
  f.lights = 4;
  return f;
}

Features pruned_variant() {  // no emissive, no reflection, no textures
  Features f;
  f.term = {true, true, true, false};
  f.lights = 4;
  return f;
}

void render_frame(benchmark::State& state, const Features& f, OptLevel opt, int size) {
  VerificationScene scene;
  scene.size = size;
  VariantArtifacts a = compile(f, opt);
  reference::MaterialValues m;
  m.reflectance = 0.4;
  m.gloss = 0.6;
  Draw d = scene.draw(bytes_to_words(a.blobs.at("spv.vert")), bytes_to_words(a.blobs.at("spv.frag")),
                      nlohmann::json::parse(a.blobs.at("reflection.json")), m);
  for (auto _ : state) {
    Frame fr = render(context(), d);
    benchmark::DoNotOptimize(fr.color.pixels.data());
  }
}

void BM_Render512_Full(benchmark::State& s) { render_frame(s, full_variant(), OptLevel::performance, 512); }
void BM_Render512_Pruned(benchmark::State& s) { render_frame(s, pruned_variant(), OptLevel::performance, 512); }
void BM_Render512_Full_O0(benchmark::State& s) { render_frame(s, full_variant(), OptLevel::none, 512); }
BENCHMARK(BM_Render512_Full)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_Render512_Pruned)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_Render512_Full_O0)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// A 30-draw scene at 256x256 with the AOV pass: spheres of the full and the
// pruned variant alternating, each with its own model matrix and material.
struct Scene30 {
  static constexpr int kDraws = 30, kSize = 256;
  VerificationScene scene;
  VariantArtifacts variants[2] = {compile(full_variant(), OptLevel::performance),
                                  compile(pruned_variant(), OptLevel::performance)};
  std::vector<Draw> draws;
  Scene30() {
    scene.mesh = make_sphere(1.0f, 48, 24);
    scene.size = kSize;
    for (int i = 0; i < kDraws; ++i) {
      const VariantArtifacts& a = variants[i % 2];
      reference::MaterialValues m;
      m.reflectance = 0.4;
      m.gloss = 0.6;
      m.color[1] = glm::dvec3(0.3 + 0.02 * i, 0.5, 0.7);
      Draw d = scene.draw(bytes_to_words(a.blobs.at("spv.vert")), bytes_to_words(a.blobs.at("spv.frag")),
                          nlohmann::json::parse(a.blobs.at("reflection.json")), m);
      d.probe.box_min = {-1.5, 0.0, -2.0};
      d.probe.box_max = {1.5, 2.6, 2.0};
      d.probe.center = {0.1, 1.1, -0.2};
      d.model = glm::mat4(0.12f);
      d.model[3] = glm::vec4(-0.75f + 0.3f * float(i % 6), 0.75f + 0.25f * float(i / 6), -0.2f * float(i % 3), 1.0f);
      draws.push_back(std::move(d));
    }
  }
};

// Persistent: uploads and programs once, then one frame per iteration of the
// first range(0) draws, with the AOV pass when range(1) is 1 (30 draws with
// AOVs is the case compared with the per-call path; the others show the
// per-draw and AOV costs).
void BM_Scene30_Persistent(benchmark::State& state) {
  Scene30 s;
  Renderer r(context());
  const MeshHandle mesh = r.upload(s.scene.mesh);
  const CubeHandle env = r.upload(s.scene.environment);
  std::array<TextureHandle, 4> tex;
  for (size_t t = 0; t < 4; ++t) tex[t] = r.upload(s.scene.textures[t]);
  FrameDesc frame;
  frame.width = frame.height = Scene30::kSize;
  frame.view_proj = s.draws[0].camera.view_proj(frame.width, frame.height);
  frame.eye = s.draws[0].eye();
  const int n = int(state.range(0));
  frame.aovs = state.range(1) != 0;
  for (const Draw& d : s.draws) {
    if (int(frame.draws.size()) == n) break;
    FrameDraw fd;
    fd.mesh = mesh;
    fd.program = r.program(d.vertex, d.fragment, d.reflection);
    fd.model = d.model;
    fd.material = d.material;
    fd.lights = d.lights;
    fd.probe = d.probe;
    fd.environment = env;
    fd.textures = tex;
    frame.draws.push_back(fd);
  }
  for (auto _ : state) {
    Frame fr = r.render_frame(frame);
    benchmark::DoNotOptimize(fr.color.pixels.data());
  }
  state.counters["pipelines"] = double(r.stats().pipelines_created);
}
BENCHMARK(BM_Scene30_Persistent)
    ->Args({30, 1})
    ->Args({1, 1})
    ->Args({30, 0})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

// The per-call path: 30 separate vk::render calls, each uploading the mesh,
// textures and cube and building its pipelines, target and pools again.
void BM_Scene30_PerCall(benchmark::State& state) {
  Scene30 s;
  for (auto _ : state)
    for (const Draw& d : s.draws) {
      Frame fr = render(context(), d);
      benchmark::DoNotOptimize(fr.color.pixels.data());
    }
}
BENCHMARK(BM_Scene30_PerCall)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// The whole verification of the sample library: render + reference + compare.
void BM_VerifySampleLibrary(benchmark::State& state) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(fs::path(GLINT_SOURCE_DIR) / "materials"))
    if (e.path().extension() == ".glint") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  DiagnosticSink sink;
  LoadOptions load;
  Library lib = analyze(load_sources(files, load, sink), sink);
  Plan plan = plan_variants(lib.buildable(), {});
  BuildStats stats;
  auto arts = build_variants(plan, BuildOptions{}, stats, sink);
  std::map<uint64_t, const Material*> owner;
  for (const auto& [key, name] : first_material_per_variant(plan)) owner[key] = lib.find(name);
  VerificationScene scene;
  for (auto _ : state) {
    size_t ok = 0;
    for (size_t i = 0; i < plan.variants.size(); ++i) {
      const auto& v = plan.variants[i];
      Draw d = scene.draw(bytes_to_words(arts[i].blobs.at("spv.vert")), bytes_to_words(arts[i].blobs.at("spv.frag")),
                          nlohmann::json::parse(arts[i].blobs.at("reflection.json")), material_values(*owner[v.key]));
      ok += compare(render(context(), d), d, v.features, tolerance_for(v.features.precision)).passed();
    }
    if (ok != plan.variants.size()) state.SkipWithError("a variant failed verification");
  }
  state.counters["variants_per_s"] =
      benchmark::Counter(double(plan.variants.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_VerifySampleLibrary)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);


}  // namespace

int main(int argc, char** argv) {
  // Render + read-back times relative to the full variant at 512²; the
  // 30-draw scene's persistent frame against 30 vk::render calls.
  return glint::bench::run_with_ratios(
      argc, argv, {"", "BM_Render512_Full", "ms", [](const std::map<std::string, double>& ms) {
                     auto persistent = ms.find("BM_Scene30_Persistent/30/1"), per_call = ms.find("BM_Scene30_PerCall");
                     if (persistent != ms.end() && per_call != ms.end())
                       fmt::print("\n30-draw scene at 256x256 with AOVs: persistent Renderer {:.1f} ms, 30 vk::render "
                                  "calls {:.1f} ms: {:.1f}x faster\n",
                                  persistent->second, per_call->second, per_call->second / persistent->second);
                   }});
}
