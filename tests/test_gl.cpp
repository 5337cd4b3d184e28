// The GL outputs verified by pixels on a real GL driver (Mesa llvmpipe via
// EGL, headless): GLSL ES 300 in an OpenGL ES 3.0 context and GLSL 330 in a
// desktop 3.3 core context, compared with the CPU reference from the
// Vulkan draw's AOVs (same camera, so the same pixels).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "glint/compiler/variant_compiler.hpp"
#include "glint/gl/gl_renderer.hpp"
#include "glint/runtime/verify.hpp"
#include "glint/runtime/verify_scene.hpp"
#include "support/test_support.hpp"

using namespace glint;

TEST(Gl, Glsl330AndEssl300MatchByPixels) {
  glint::test::SampleBuild samples = glint::test::build_samples();
  const Plan& plan = samples.plan;
  const auto& artifacts = samples.artifacts;
  auto& owner = samples.owner;
  std::string error;
  auto vk_ctx = vk::Context::create({}, error);
  ASSERT_TRUE(vk_ctx) << error;
  vk::VerificationScene scene;
  // AOVs once per variant, from Vulkan.
  std::vector<vk::Frame> frames;
  std::vector<vk::Draw> draws;
  for (size_t i = 0; i < plan.variants.size(); ++i) {
    const Blobs& b = artifacts[i].blobs;
    draws.push_back(scene.draw(bytes_to_words(b.at("spv.vert")), bytes_to_words(b.at("spv.frag")),
                               nlohmann::json::parse(b.at("reflection.json")), vk::material_values(*owner[plan.variants[i].key])));
    frames.push_back(vk::render(*vk_ctx, draws.back()));
  }
  for (bool es : {true, false}) {
    const char* target = es ? "essl300" : "glsl330";
    auto gl_ctx = gl::Context::create(es, error);
    ASSERT_TRUE(gl_ctx) << error;
    size_t verified = 0;
    double worst = 0;
    for (size_t i = 0; i < plan.variants.size(); ++i) {
      const Variant& v = plan.variants[i];
      SCOPED_TRACE(fmt::format("{} {}", v.name, target));
      const Blobs& b = artifacts[i].blobs;
      vk::Frame f = frames[i];
      f.color = gl::render(*gl_ctx, draws[i], b.at(fmt::format("{}.vert", target)), b.at(fmt::format("{}.frag", target)));
      vk::Comparison c = vk::compare(f, draws[i], v.features, vk::tolerance_for(v.features.precision));
      EXPECT_TRUE(c.passed()) << c.summary();
      EXPECT_GT(c.pixels, 900u) << "GL and Vulkan must cover the same pixels";
      verified += c.passed();
      worst = std::max(worst, c.max_abs);
    }
    fmt::print("{} on {}: {} of {} variants verified by pixels, worst max abs error {:.3g}\n", target,
               gl_ctx->renderer(), verified, plan.variants.size(), worst);
  }
}
