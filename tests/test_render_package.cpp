// `glint render --package DIR --material NAME`: drawn from the package's
// SPIR-V, reflection and pack_material_block bytes alone, it gives the same
// pixels as the on-the-fly `glint render --material FILE:NAME` (lit,
// textured, reflective, depth-corrected, emissive, a parameter, two
// lights, relaxed precision).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "glint/image/image_file.hpp"
#include "support/test_support.hpp"

using namespace glint::test;
namespace fs = std::filesystem;

namespace {

std::vector<float> pixels(const fs::path& exr) {
  glint::image::FloatImage img;
  std::string error;
  if (!glint::image::read_image(exr, 4, img, error)) ADD_FAILURE() << error;
  return img.pixels;
}

}  // namespace

TEST(RenderPackage, SamePixelsAsTheOnTheFlyRender) {
  TempDir dir;
  const fs::path pkg = dir.path() / "pkg";
  auto c = run(fmt::format("cd {} && {} compile materials/*.glint --targets spv -o {} -q", shell_quote(source_dir().string()),
                           shell_quote(glint_exe()), shell_quote(pkg.string())));
  ASSERT_EQ(c.exit_code, 0) << c.output;
  struct Case {
    std::string file, material, extra;
  };
  const std::string two = "--light 2,3,4,0.6,0.6,0.6 --light -3,2,1,0.5,0.4,0.3";
  const std::vector<Case> cases = {
      {"ceramics.glint", "glazed_tile", ""},                      // lit, diffuse texture, box reflection
      {"metals.glint", "chrome", ""},                             // reflective
      {"metals.glint", "tap_chrome", ""},                         // depth correction (probe_distance)
      {"metals.glint", "brushed_steel", ""},                      // specular texture, distance blur
      {"metals.glint", "mirror", ""},                             // unlit mirror
      {"metals.glint", "chrome_dark", "--param wear=0.7"},        // a parameter
      {"lighting.glint", "lamp", ""},                             // emissive
      {"walls.glint", "painted_plaster", two + " --precision relaxed"},
      {"ceramics.glint", "enamel", two},                          // sphere correction, two lights
  };
  double worst_all = 0.0;
  for (const Case& k : cases) {
    const fs::path a = dir.path() / (k.material + "-fly.exr"), b = dir.path() / (k.material + "-pkg.exr");
    auto fly = run(fmt::format("cd {} && {} render --material materials/{}:{} --size 48x48 {} -o {}",
                               shell_quote(source_dir().string()), shell_quote(glint_exe()), k.file, k.material, k.extra,
                               shell_quote(a.string())));
    ASSERT_EQ(fly.exit_code, 0) << fly.output;
    auto from = run(fmt::format("{} render --package {} --material {} --size 48x48 {} -o {}", shell_quote(glint_exe()),
                                shell_quote(pkg.string()), k.material, k.extra, shell_quote(b.string())));
    ASSERT_EQ(from.exit_code, 0) << from.output;
    const auto pa = pixels(a), pb = pixels(b);
    ASSERT_EQ(pa.size(), size_t(48 * 48 * 4));
    ASSERT_EQ(pa.size(), pb.size());
    double worst = 0.0, lit = 0.0;
    for (size_t i = 0; i < pa.size(); ++i) {
      worst = std::max(worst, double(std::abs(pa[i] - pb[i])));
      if (i % 4 != 3) lit = std::max(lit, double(pa[i]));  // colour, not coverage
    }
    std::cout << fmt::format("render --package {:16} worst |difference| {:.3g} (brightest {:.3g})\n", k.material, worst,
                             lit);
    EXPECT_GT(lit, 0.0) << k.material << ": the render shows something";
    EXPECT_EQ(worst, 0.0) << k.material;
    worst_all = std::max(worst_all, worst);
  }
  std::cout << fmt::format("render --package: worst difference over {} materials {:.3g}\n", cases.size(), worst_all);
}

TEST(RenderPackage, NamesWhatTheSelectionLacks) {
  TempDir dir;
  const fs::path pkg = dir.path() / "pkg";
  auto c = run(fmt::format("cd {} && {} compile materials/metals.glint --targets spv -o {} -q",
                           shell_quote(source_dir().string()), shell_quote(glint_exe()), shell_quote(pkg.string())));
  ASSERT_EQ(c.exit_code, 0) << c.output;
  auto r = run(fmt::format("{} render --package {} --material chrome --lights 9 -o {} 2>&1", shell_quote(glint_exe()),
                           shell_quote(pkg.string()), shell_quote((dir.path() / "x.exr").string())));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("material 'chrome': the package lacks variant "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(lights 9, precision full, correction box)"), std::string::npos) << r.output;
  r = run(fmt::format("{} render --package {} --material glazed_tile -o {} 2>&1", shell_quote(glint_exe()),
                      shell_quote(pkg.string()), shell_quote((dir.path() / "x.exr").string())));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("has no material 'glazed_tile'"), std::string::npos) << r.output;
}
