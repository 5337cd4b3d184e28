// The capture pass and the probes report: a room whose six walls have six
// colours puts each colour on the face the cube conventions say, with the
// right inverse distance per texel; the bathroom scene's report shows the
// corrections' ordering against ray-traced truth.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "glint/compiler/cache.hpp"
#include "glint/probes/capture.hpp"
#include "glint/probes/report.hpp"
#include "glint/scene/scene.hpp"
#include "support/test_support.hpp"

namespace fs = std::filesystem;
using namespace glint;

namespace {

std::unique_ptr<vk::Context> vulkan() {
  std::string error;
  vk::ContextOptions o;
  o.validation = true;
  auto ctx = vk::Context::create(o, error);
  if (!ctx) ADD_FAILURE() << error;
  return ctx;
}

// A square of half-size h centred at c, facing along n (inwards).
vk::Mesh quad(const glm::vec3& c, const glm::vec3& n, float h) {
  const glm::vec3 a = std::abs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const glm::vec3 u = glm::normalize(glm::cross(a, n)) * h, v = glm::normalize(glm::cross(n, u)) * h;
  vk::Mesh m;
  m.positions = {c - u - v, c + u - v, c + u + v, c - u + v};
  m.normals.assign(4, n);
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

struct Wall {
  const char* material;
  glm::vec3 outward;
  glm::dvec3 color;
};
// Indexed by cube face: the wall a face looks at.
const Wall kWalls[6] = {{"wall_px", {1, 0, 0}, {1, 0, 0}},  {"wall_nx", {-1, 0, 0}, {0, 1, 1}},
                        {"wall_py", {0, 1, 0}, {0, 1, 0}},  {"wall_ny", {0, -1, 0}, {1, 0, 1}},
                        {"wall_pz", {0, 0, 1}, {0, 0, 1}},  {"wall_nz", {0, 0, -1}, {1, 1, 0}}};

scene::Scene six_colour_room(const fs::path& dir, double half) {
  fs::create_directories(dir);
  const fs::path lib = dir / "walls.glint";
  std::ofstream out(lib);
  for (const Wall& w : kWalls)
    out << "material " << w.material << " { emissive { color: rgb(" << w.color.x << ", " << w.color.y << ", "
        << w.color.z << "); } }\n";
  out.close();
  scene::Scene s;
  s.file = dir / "room.scene.json";
  for (const Wall& w : kWalls) {
    scene::Instance in;
    in.name = w.material;
    in.mesh = std::make_shared<const vk::Mesh>(quad(w.outward * float(half), -w.outward, float(half)));
    in.material = {fs::absolute(lib), w.material};
    s.instances.push_back(in);
  }
  scene::Probe p;
  p.name = "room";
  p.center = {0.0, 0.0, 0.0};
  p.box_min = glm::dvec3(-half);
  p.box_max = glm::dvec3(half);
  p.face_size = 8;
  s.probes.push_back(p);
  return s;
}

}  // namespace

TEST(Capture, SixWallsLandOnTheirFacesWithTheirDistances) {
  auto ctx = vulkan();
  ASSERT_TRUE(ctx);
  const double half = 2.0;
  std::vector<std::string> errors;
  auto rs = probes::resolve_scene(six_colour_room(fs::path(testing::TempDir()) / "six-walls", half), errors);
  ASSERT_TRUE(rs) << (errors.empty() ? "" : errors.front());
  probes::VariantSet variants;
  std::string error;
  ASSERT_TRUE(variants.build(probes::capture_variants(*rs, 0), std::nullopt, 1, error)) << error;
  probes::FrameRenderer renderer(*ctx);
  probes::CaptureOptions o;
  o.levels = 2;
  const probes::Capture cap = probes::capture_probe(renderer, *rs, variants, rs->scene.probes[0], o);
  ASSERT_EQ(cap.environment.size(), 8);
  ASSERT_EQ(cap.environment.level_count(), 2);
  double worst_color = 0.0, worst_distance = 0.0;
  for (int face = 0; face < 6; ++face)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        const glm::dvec3 c = glm::dvec3(cap.environment.levels[0].at(face, i, j));
        worst_color = std::max(worst_color, glm::length(c - kWalls[face].color));
        // The texel's ray meets the wall where its major axis reaches `half`.
        const glm::dvec3 dir = cube::texel_direction(face, 8, i, j);
        const double major = std::max({std::abs(dir.x), std::abs(dir.y), std::abs(dir.z)});
        const double expected = major / (half * glm::length(dir));
        const double w = cap.inverse_distance.levels[0].at(face, i, j).x;
        worst_distance = std::max(worst_distance, std::abs(w - expected) / expected);
      }
  std::printf("six walls: worst colour error %.3g, worst relative inverse-distance error %.3g\n", worst_color,
              worst_distance);
  EXPECT_LT(worst_color, 1e-6);
  EXPECT_LT(worst_distance, 1e-5);
  // Level 1 is blurred but keeps each face's own colour dominant at its centre.
  for (int face = 0; face < 6; ++face) {
    const glm::dvec3 c = glm::dvec3(cap.environment.levels[1].at(face, 1, 1));
    const glm::dvec3 expected = kWalls[face].color;
    for (int ch = 0; ch < 3; ++ch) {
      if (expected[ch] == 1.0) {
        EXPECT_GT(c[ch], 0.5) << "face " << face << " channel " << ch;
      }
    }
  }
  EXPECT_TRUE(ctx->validation_messages().empty()) << ctx->validation_messages().front();
}

TEST(Capture, KeyValuesDescribeTheProbe) {
  scene::Probe p;
  p.name = "room";
  p.center = {0.5, 1.25, -0.5};
  p.box_min = {-1.5, 0, -2};
  p.box_max = {1.5, 2.6, 2};
  auto kv = probes::capture_key_values(p, {}, false);
  EXPECT_EQ(kv.at("glint.probe"), "room");
  EXPECT_EQ(kv.at("glint.probe.center"), "0.5 1.25 -0.5");
  EXPECT_EQ(kv.at("glint.probe.box_max"), "1.5 2.6 2");
  EXPECT_EQ(kv.at("glint.gloss_scale"), "10");
  EXPECT_EQ(probes::capture_key_values(p, {}, true).count("glint.gloss_scale"), 0u);
}

TEST(ProbesReport, ErrorStatsOverTheMask) {
  ImageRGBA a{2, 2, std::vector<glm::vec4>(4, glm::vec4(0.0f))}, b = a;
  b.pixels[0] = glm::vec4(0.3f, 0.0f, 0.0f, 1.0f);
  b.pixels[3] = glm::vec4(9.0f);  // masked out
  const auto s = probes::error_stats(a, b, {1, 1, 0, 0});
  EXPECT_EQ(s.pixels, 2u);
  EXPECT_NEAR(s.max_abs, 0.3, 1e-6);
  EXPECT_NEAR(s.rmse, std::sqrt(0.09 / 6.0), 1e-6);
  EXPECT_NEAR(s.p99, 0.3, 1e-6);
  a.pixels[1] = glm::vec4(NAN);
  EXPECT_EQ(probes::error_stats(a, b, {1, 1, 0, 0}).non_finite, 1u);
}

// The bathroom scene end to end (two views, few truth samples: both are
// mirrors): capture, truth, every kind. The full figures are
// docs/probes.md's; here the properties the method promises must hold.
TEST(ProbesReport, BathroomCorrectionsAgainstTruth) {
  auto ctx = vulkan();
  ASSERT_TRUE(ctx);
  std::vector<std::string> errors;
  auto scene = scene::load_scene(fs::path(GLINT_SOURCE_DIR) / "scenes/bathroom.scene.json", errors);
  ASSERT_TRUE(scene) << (errors.empty() ? "" : errors.front());
  auto rs = probes::resolve_scene(std::move(*scene), errors);
  ASSERT_TRUE(rs) << (errors.empty() ? "" : errors.front());
  probes::ReportOptions o;
  o.views = {"wall_mirror", "tap"};
  o.view_scale = 1.0;
  o.truth.samples = 4;  // mirror subjects: one ray per pixel, samples unused
  o.timing_repeats = 1;
  o.capture.face_size = 0;  // the probe's 128²: the thin ceiling lamp needs it
  o.cache = glint::Cache::default_dir();
  probes::ProbeReport r;
  std::string error;
  ASSERT_TRUE(probes::run_probe_report(*ctx, *rs, o, r, error)) << error;
  ASSERT_EQ(r.views.size(), 2u);
  for (const auto& v : r.views) {
    for (const auto& k : v.kinds) {
      std::printf("%-12s %-10s RMSE %.4g p99 %.4g (vs exact lookup %.4g, texel bound %.4g)\n", v.view.c_str(),
                  k.spec.label.c_str(), k.error.rmse, k.error.p99, k.against_floor.rmse, v.texel_bound);
      EXPECT_EQ(k.error.non_finite, 0u) << v.view << " " << k.spec.label;
      EXPECT_GT(k.error.pixels, 50u) << v.view << " " << k.spec.label;
    }
    const auto* none = v.find("none");
    const auto* box = v.find("box");
    const auto* depth = v.find("depth");
    ASSERT_TRUE(none && box && depth);
    std::printf("%-12s on-proxy %zu px, off-proxy %zu px; box vs exact lookup on the proxy %.4g, none %.4g\n",
                v.view.c_str(), v.on_proxy_pixels, v.off_proxy_pixels, box->floor_on_proxy.rmse,
                none->floor_on_proxy.rmse);
    if (v.view == "wall_mirror") {
      // Where the mirror's rays reach the room's walls, box finds their true
      // hits: its lookups are the exact-direction ones, well inside the
      // texel bound, which none is not.
      EXPECT_LT(box->floor_on_proxy.rmse, 0.05 * v.texel_bound);
      EXPECT_GT(none->floor_on_proxy.rmse, v.texel_bound);
      EXPECT_LT(box->on_proxy.rmse, 0.75 * none->on_proxy.rmse);
      // Where they reach objects inside the room (the ceiling lamp), the
      // distance cube brings depth closer than the proxy can.
      ASSERT_GT(v.off_proxy_pixels, 10u);
      EXPECT_LT(depth->off_proxy.rmse, 0.95 * box->off_proxy.rmse);
    }
  }
  EXPECT_TRUE(ctx->validation_messages().empty()) << ctx->validation_messages().front();
}
