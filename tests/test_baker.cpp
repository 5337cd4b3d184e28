// The exact baker: conventions of the conversion, and the numerical
// stability cases of the baker issue.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>

#include <OpenImageIO/imageio.h>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glint/baker/baker.hpp"
#include "glint/compiler/loader.hpp"
#include "glint/cubemap/ktx2.hpp"
#include "glint/image/rgba_file.hpp"
#include "support/test_support.hpp"

using namespace glint;
using namespace glint::bake;
using cube::constant_level;

TEST(Baker, WhiteFurnaceStaysConstantAtEveryLevel) {
  cube::Chain c = filter_exact(constant_level(8, glm::vec3(0.7f, 2.0f, 1e4f)), 4, {});
  for (const auto& lv : c.levels)
    for (const auto& face : lv.faces)
      for (const auto& t : face) {
        EXPECT_NEAR(t.x, 0.7, 0.7 * 1e-5);
        EXPECT_NEAR(t.z, 1e4, 1e4 * 1e-5);
      }
}

TEST(Baker, HotTexelConservesEnergy) {
  cube::Level lv = constant_level(8, glm::vec3(0.0f));
  lv.at(cube::pos_z, 3, 4) = glm::vec4(1e6f, 1e6f, 1e6f, 1.0f);
  const double e0 = cube::level_energy(lv, 0);
  cube::Chain c = filter_exact(lv, 4, {});
  for (int l = 1; l < 4; ++l) {
    const double e = cube::level_energy(c.levels[size_t(l)], 0);
    EXPECT_NEAR(e / e0, 1.0, 0.03) << "level " << l;
    fmt::print("level {}: energy ratio {:.4f}\n", l, e / e0);
  }
}

TEST(Baker, ExponentsFollowTheDocumentedMapping) {
  EXPECT_TRUE(std::isinf(linear_level_exponent(0, 9, GlossMapping{10, 1}))) << "level 0 is the mirror";
  EXPECT_DOUBLE_EQ(linear_level_exponent(8, 9, GlossMapping{10, 1}), 2.0) << "gloss 0: 2^bias";
  EXPECT_DOUBLE_EQ(linear_level_exponent(1, 9, GlossMapping{10, 1}), std::exp2(10.0 * 7.0 / 8.0 + 1.0));
  EXPECT_TRUE(std::isinf(linear_level_exponent(1, 3, GlossMapping{1e5, 1}))) << "a scale that overflows the exponent";
}

TEST(Baker, HugeAndOverflowingExponentsStayFinite) {
  cube::Level lv = cube::make_test_pattern(8, 1).levels[0];
  for (double scale : {19.0, 1e5}) {  // 2^20 and +inf
    FilterOptions o;
    o.gloss.scale = scale;
    o.gloss.bias = 1.0;
    cube::Chain c = filter_exact(lv, 3, o);
    for (const auto& face : c.levels[1].faces)
      for (const auto& t : face) EXPECT_TRUE(std::isfinite(t.x) && t.x > 0.0f) << scale;
  }
}

TEST(Baker, TinyAndNonPowerOfTwoFaces) {
  for (int n : {1, 2, 3, 6}) {
    cube::Level lv = cube::make_test_pattern(n, 1).levels[0];
    cube::Chain c = filter_exact(lv, cube::max_levels(n), {});
    EXPECT_EQ(c.level_count(), cube::max_levels(n));
    for (const auto& level : c.levels)
      for (const auto& face : level.faces)
        for (const auto& t : face) EXPECT_TRUE(std::isfinite(t.x)) << n;
  }
}

TEST(Baker, BitIdenticalForOneAndTwoThreads) {
  cube::Level lv = cube::make_test_pattern(8, 1).levels[0];
  FilterOptions one, two;
  one.threads = 1;
  two.threads = 2;
  cube::Chain a = filter_exact(lv, 4, one), b = filter_exact(lv, 4, two);
  for (int l = 0; l < 4; ++l)
    for (int f = 0; f < 6; ++f) EXPECT_EQ(a.levels[size_t(l)].faces[size_t(f)], b.levels[size_t(l)].faces[size_t(f)]);
}

TEST(Baker, ConversionFollowsTheLatLongConvention) {
  // A lat-long map whose texels store their own direction: the cube texel
  // must hold (nearly) its own direction too.
  LatLong src{256, 128, std::vector<glm::vec3>(256 * 128), 0, 0};
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 256; ++x)
      src.pixels[size_t(y) * 256 + size_t(x)] = glm::vec3(cube::latlong_direction((x + 0.5) / 256, (y + 0.5) / 128) + 1.0);
  cube::Level lv = latlong_to_cube(src, 8);
  double worst = 0;
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        glm::dvec3 want = glm::normalize(cube::texel_direction(f, 8, i, j));
        glm::dvec3 got = glm::dvec3(lv.at(f, i, j)) - 1.0;
        worst = std::max(worst, glm::length(glm::normalize(got) - want));
      }
  EXPECT_LT(worst, 0.02);
}

TEST(Baker, ConversionIsTheSolidAngleWeightedFootprintMeanOfLatLongLookups) {
  // latlong_to_cube shares trigonometry between faces (quarter turns, the
  // y flip); it must equal the direct sum: per texel, k×k lookups at the
  // footprint's sub-texel centres, each weighted by |d|^-3, on every face.
  LatLong src{64, 32, std::vector<glm::vec3>(64 * 32), 0, 0};
  for (size_t i = 0; i < src.pixels.size(); ++i)
    src.pixels[i] = glm::vec3(float(i % 7), float(i % 13) * 0.5f, float((i * 2654435761u) % 101) * 0.01f);
  for (int size : {1, 3, 8}) {  // odd: a sample at each pole
    const int k = 3;
    const cube::Level lv = latlong_to_cube(src, size, k, 2);
    double worst = 0;
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
          glm::dvec3 sum(0.0);
          double wsum = 0;
          for (int sj = 0; sj < k; ++sj)
            for (int si = 0; si < k; ++si) {
              const glm::dvec3 d = cube::direction(f, (i + (si + 0.5) / k) / size, (j + (sj + 0.5) / k) / size);
              const double w = std::pow(glm::dot(d, d), -1.5);
              sum += w * sample_latlong(src, d);
              wsum += w;
            }
          const glm::dvec3 want = sum / wsum, got = glm::dvec3(lv.at(f, i, j));
          const double e = glm::length(got - want) / std::max(glm::length(want), 1e-9);
          worst = std::max(worst, e);
        }
    fmt::print("{}²: worst relative difference from the direct sum {:.2e}\n", size, worst);
    EXPECT_LT(worst, 1e-6) << size;
  }
}

TEST(Baker, RealMapsNegativeTexelsAreClampedAndCounted) {
  const auto path = glint::test::source_dir() / ".cache/assets/decoded/studio.exr";
  ASSERT_TRUE(std::filesystem::exists(path)) << "run tools/bootstrap.sh: it fetches and decodes the npm fixtures";
  LatLong map;
  std::string error;
  ASSERT_TRUE(load_latlong(path, NegativeRule::clamp, map, error)) << error;
  EXPECT_EQ(map.width, 512);
  EXPECT_EQ(map.height, 256);
  EXPECT_GT(map.negatives_clamped, 0u);
  // The baker issue counts 2,028 negatives in studio.exr: channel values.
  EXPECT_EQ(map.negative_values, 2028u);
  EXPECT_LE(map.negatives_clamped, map.negative_values);
  fmt::print("studio.exr: {} texels with a negative channel ({} channel values) clamped\n", map.negatives_clamped,
             map.negative_values);
  for (const auto& p : map.pixels) ASSERT_TRUE(p.x >= 0 && p.y >= 0 && p.z >= 0);
  LatLong strict;
  EXPECT_FALSE(load_latlong(path, NegativeRule::error, strict, error));
  EXPECT_NE(error.find("negative texel at pixel"), std::string::npos) << error;
}

TEST(Baker, NonFiniteTexelsAreRejectedNamingThePixel) {
  glint::test::TempDir dir;
  ImageRGBA img{8, 4, std::vector<glm::vec4>(32, glm::vec4(1.0f))};
  img.at(5, 2).y = std::nanf("");
  std::string error;
  ASSERT_TRUE(image::write_image(dir.path() / "bad.exr", img, error)) << error;
  LatLong map;
  EXPECT_FALSE(load_latlong(dir.path() / "bad.exr", NegativeRule::clamp, map, error));
  EXPECT_NE(error.find("non-finite texel at pixel (5, 2)"), std::string::npos) << error;
  EXPECT_FALSE(load_latlong(dir.path() / "missing.exr", NegativeRule::clamp, map, error));
  EXPECT_NE(error.find("cannot read image"), std::string::npos) << error;
}

TEST(BakeCli, RealMapToKtx2ReadBackByKtxParse) {
  using namespace glint::test;
  TempDir dir;
  const auto map = source_dir() / ".cache/assets/decoded/venice.exr";
  ASSERT_TRUE(std::filesystem::exists(map)) << "run tools/bootstrap.sh";
  auto out = dir.path() / "venice.ktx2";
  auto r = run(fmt::format("{} bake {} -o {} --size 8 --threads 2", shell_quote(glint_exe()), shell_quote(map.string()),
                           shell_quote(out.string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto check = run("node " + shell_quote((source_dir() / "tests/ktx_read.mjs").string()) + " " + shell_quote(out.string()));
  ASSERT_EQ(check.exit_code, 0) << check.output;
  // The texel layout at 8²: 4² holds n = 4 (gloss 0.1), and the chain ends at 2² with n = 2 (gloss 0).
  EXPECT_NE(check.output.find("\"levelCount\":3"), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("\"glint.gloss_scale\":\"10\""), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("\"glint.level_exponents\":\"inf 4 2\""), std::string::npos) << check.output;
  cube::Chain chain;
  std::map<std::string, std::string> kv;
  std::string error;
  EXPECT_TRUE(cube::read_ktx2(out, chain, kv, error)) << error;
  EXPECT_EQ(chain.level_count(), 3);
  EXPECT_EQ(kv["glint.layout"], "texel");
  ASSERT_TRUE(chain.lod.has_value());
  EXPECT_NEAR(chain.gloss_lod().level(0.1), 1.0, 1e-9);
  // --layout linear: the full chain, gloss linear in the level.
  auto linear = run(fmt::format("{} bake {} -o {} --size 8 --layout linear -q", shell_quote(glint_exe()),
                                shell_quote(map.string()), shell_quote(out.string())));
  ASSERT_EQ(linear.exit_code, 0) << linear.output;
  EXPECT_TRUE(cube::read_ktx2(out, chain, kv, error)) << error;
  EXPECT_EQ(chain.level_count(), 4);
  EXPECT_EQ(kv["glint.layout"], "linear");
  EXPECT_NEAR(chain.gloss_lod().level(0.5), 1.5, 1e-9);
  auto too_many = run(fmt::format("{} bake {} -o {} --size 8 --levels 5", shell_quote(glint_exe()),
                                  shell_quote(map.string()), shell_quote((dir.path() / "x.ktx2").string())));
  EXPECT_EQ(too_many.exit_code, 1);
  EXPECT_NE(too_many.output.find("--levels 5 is outside 1..4"), std::string::npos) << too_many.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.ktx2"));
}

TEST(BakeCli, TheIssueInvocationBakesA256ChainWithProgress) {
  using namespace glint::test;
  TempDir dir;
  const auto map = source_dir() / ".cache/assets/decoded/studio.exr";
  ASSERT_TRUE(std::filesystem::exists(map)) << "run tools/bootstrap.sh";
  const auto out = dir.path() / "studio.ktx2";
  auto r = run(fmt::format("{} bake {} -o {} --size 256", shell_quote(glint_exe()), shell_quote(map.string()),
                           shell_quote(out.string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("baking ["), std::string::npos) << "progress on stderr: " << r.output;
  EXPECT_NE(r.output.find("negative values clamped"), std::string::npos) << r.output;
  cube::Chain chain;
  std::map<std::string, std::string> kv;
  std::string error;
  ASSERT_TRUE(cube::read_ktx2(out, chain, kv, error)) << error;
  EXPECT_EQ(chain.size(), 256);
  // The texel layout: 128² (n = 1024, gloss 0.9) down to 2² (n = 2, gloss 0) in
  // equal steps of 1.5 in log2 n.
  EXPECT_EQ(chain.level_count(), 8);
  EXPECT_EQ(kv["glint.method"], "fast");
  std::vector<double> exponents;
  ASSERT_TRUE(parse_exponents(kv["glint.level_exponents"], exponents)) << kv["glint.level_exponents"];
  ASSERT_EQ(exponents.size(), 8u);
  EXPECT_TRUE(std::isinf(exponents[0]));
  for (size_t l = 1; l < 8; ++l) EXPECT_NEAR(std::log2(exponents[l]), 10.0 - 1.5 * double(l - 1), 1e-12) << l;
  auto check = run("node " + shell_quote((source_dir() / "tests/ktx_read.mjs").string()) + " " + shell_quote(out.string()));
  ASSERT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("\"levelCount\":8"), std::string::npos) << check.output;

  // --levels, --method, --threads and --quiet.
  const auto small = dir.path() / "small.ktx2";
  auto q = run(fmt::format("{} bake {} -o {} --size 16 --levels 3 --method cone --threads 1 --quiet",
                           shell_quote(glint_exe()), shell_quote(map.string()), shell_quote(small.string())));
  ASSERT_EQ(q.exit_code, 0) << q.output;
  EXPECT_EQ(q.output, "") << "--quiet prints nothing";
  ASSERT_TRUE(cube::read_ktx2(small, chain, kv, error)) << error;
  EXPECT_EQ(chain.level_count(), 3);
  EXPECT_EQ(kv["glint.method"], "cone");
}

TEST(BakeCli, RadianceHdrInput) {
  using namespace glint::test;
  TempDir dir;
  // A 64x32 Radiance .hdr lat-long map, brighter towards +Y.
  const auto hdr = dir.path() / "sky.hdr";
  {
    std::vector<float> px(64 * 32 * 3);
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 64; ++x)
        for (int c = 0; c < 3; ++c) px[size_t((y * 64 + x) * 3 + c)] = 1.0f + float(32 - y) * 0.25f;
    auto out = OIIO::ImageOutput::create(hdr.string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(hdr.string(), OIIO::ImageSpec(64, 32, 3, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
    out->close();
  }
  const auto ktx = dir.path() / "sky.ktx2";
  auto r = run(fmt::format("{} bake {} -o {} --size 8 -q", shell_quote(glint_exe()), shell_quote(hdr.string()),
                           shell_quote(ktx.string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  cube::Chain chain;
  std::map<std::string, std::string> kv;
  std::string error;
  ASSERT_TRUE(cube::read_ktx2(ktx, chain, kv, error)) << error;
  EXPECT_GT(chain.levels[0].at(cube::pos_y, 4, 4).x, chain.levels[0].at(cube::neg_y, 4, 4).x) << "+Y is the top row";
}

TEST(BakeCli, FormatAutoKeepsASunPastFp16AndRgba16fWarnsOfTheClip) {
  using namespace glint::test;
  TempDir dir;
  // A dim 64x32 sky with a 10^6 sun texel: beyond fp16's 65504.
  const auto exr = dir.path() / "sun.exr";
  {
    std::vector<float> px(64 * 32 * 3, 0.5f);
    for (int c = 0; c < 3; ++c) px[size_t((8 * 64 + 20) * 3 + c)] = 1e6f;
    auto out = OIIO::ImageOutput::create(exr.string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(exr.string(), OIIO::ImageSpec(64, 32, 3, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
    out->close();
  }
  auto bake = [&](const std::string& extra, const std::filesystem::path& ktx) {
    return run(fmt::format("{} bake {} -o {} --size 8 {}", shell_quote(glint_exe()), shell_quote(exr.string()),
                           shell_quote(ktx.string()), extra));
  };
  auto level0_max = [](const cube::Chain& c) {
    float m = 0.0f;
    for (const auto& face : c.levels[0].faces)
      for (const auto& t : face) m = std::max(m, t.x);
    return m;
  };
  cube::Chain chain;
  std::map<std::string, std::string> kv;
  std::string error;

  // Default (auto): RGBA32F, so level 0 keeps the sun's texel, no warning.
  const auto a = dir.path() / "auto.ktx2";
  auto r = bake("", a);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("warning: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rgba32f"), std::string::npos) << "the summary names the chosen format: " << r.output;
  ASSERT_TRUE(cube::read_ktx2(a, chain, kv, error)) << error;
  EXPECT_GT(level0_max(chain), cube::kHalfMax);

  // Explicit rgba16f: written (exit 0, as asked) but the clip is reported with its count and maximum.
  const auto h = dir.path() / "half.ktx2";
  r = bake("--format rgba16f", h);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("were clipped"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("largest "), std::string::npos) << r.output;
  ASSERT_TRUE(cube::read_ktx2(h, chain, kv, error)) << error;
  EXPECT_EQ(level0_max(chain), cube::kHalfMax);
  EXPECT_EQ(bake("--format rgba16f -q", dir.path() / "q.ktx2").output, "") << "--quiet silences the warning too";

  // A map within fp16's range gets the smaller format by default.
  const auto venice = source_dir() / ".cache/assets/decoded/venice.exr";
  if (std::filesystem::exists(venice)) {
    const auto v = dir.path() / "venice.ktx2";
    r = run(fmt::format("{} bake {} -o {} --size 8 -q", shell_quote(glint_exe()), shell_quote(venice.string()),
                        shell_quote(v.string())));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string bytes = *read_file_bytes(v);
    uint32_t vk_format = 0;
    std::memcpy(&vk_format, bytes.data() + 12, 4);
    EXPECT_EQ(vk_format, 97u) << "VK_FORMAT_R16G16B16A16_SFLOAT";
  }
}

TEST(BakeCli, EndToEndPrintsEveryGlossBandBesideTheFloor) {
  using namespace glint::test;
  TempDir dir;
  const auto map = source_dir() / ".cache/assets/decoded/venice.exr";
  ASSERT_TRUE(std::filesystem::exists(map)) << "run tools/bootstrap.sh";
  auto r = run(fmt::format("{} bake {} -o {} --size 16 --end-to-end 200 -q", shell_quote(glint_exe()),
                           shell_quote(map.string()), shell_quote((dir.path() / "v.ktx2").string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* band : {"[0.00, 0.25)", "[0.25, 0.50)", "[0.50, 0.75)", "[0.75, 0.90)", "[0.90, 1.00)"})
    EXPECT_NE(r.output.find(band), std::string::npos) << band << "\n" << r.output;
  EXPECT_NE(r.output.find("floor"), std::string::npos) << r.output;
  // --end-to-end takes a lookup count of at least 1.
  auto bad = run(fmt::format("{} bake {} -o {} --size 16 --end-to-end 0", shell_quote(glint_exe()),
                             shell_quote(map.string()), shell_quote((dir.path() / "w.ktx2").string())));
  EXPECT_NE(bad.exit_code, 0) << "0 lookups is refused: " << bad.output;
}

TEST(BakeCli, HostileHdrHeadersFailFastWithAMessage) {
  using namespace glint::test;
  TempDir dir;
  struct Case {
    int w, h;
    const char* message;
  };
  // 20000x10000 in 4 KB took 2.5 GB and 10 s; 46000x23000 ended in std::bad_alloc.
  for (const Case c : {Case{20000, 10000, "header claims 20000x10000 pixels, but the file has 4096 bytes"},
                       Case{46000, 23000, "46000x23000 is 1058000000 pixels, over the budget"}}) {
    std::string text = fmt::format("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y {} +X {}\n", c.h, c.w);
    text.resize(4096, '\0');
    const auto hdr = dir.write("big.hdr", text);
    // Refused from the header alone (the reader's memory bound is pinned in
    // test_image_file.cpp); timing is for benchmarks, not unit tests.
    auto r = run(fmt::format("{} bake {} -o {} --size 8 -q", shell_quote(glint_exe()), shell_quote(hdr.string()),
                             shell_quote((dir.path() / "big.ktx2").string())));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "big.ktx2"));
  }
}

TEST(BakeCli, ExactIsRefusedAboveItsSizeAndUnknownMethodsNamed) {
  using namespace glint::test;
  TempDir dir;
  const auto map = source_dir() / ".cache/assets/decoded/venice.exr";
  auto r = run(fmt::format("{} bake {} -o {} --size 128 --method exact", shell_quote(glint_exe()),
                           shell_quote(map.string()), shell_quote((dir.path() / "x.ktx2").string())));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--method exact is the brute-force reference"), std::string::npos) << r.output;
  auto m = run(fmt::format("{} bake {} -o {} --method nearest", shell_quote(glint_exe()), shell_quote(map.string()),
                           shell_quote((dir.path() / "x.ktx2").string())));
  EXPECT_NE(m.exit_code, 0);
  EXPECT_NE(m.output.find("nearest"), std::string::npos) << m.output;
  auto missing = run(fmt::format("{} bake {} -o {}", shell_quote(glint_exe()),
                                 shell_quote((dir.path() / "none.exr").string()), shell_quote((dir.path() / "x.ktx2").string())));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("cannot read image"), std::string::npos) << missing.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.ktx2"));
}

TEST(BakeCli, CrossInputAndViewingOutputs) {
  using namespace glint::test;
  TempDir dir;
  const auto map = source_dir() / ".cache/assets/decoded/venice.exr";
  const auto first = dir.path() / "a.ktx2";
  auto r = run(fmt::format("{} bake {} -o {} --size 8 --cross {} --exr {} --preview {} -q", shell_quote(glint_exe()),
                           shell_quote(map.string()), shell_quote(first.string()),
                           shell_quote((dir.path() / "cross").string()), shell_quote((dir.path() / "faces").string()),
                           shell_quote((dir.path() / "preview").string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "cross/level0_cross.exr"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "faces/level2_nz.exr")) << "the texel layout ends at 2² for 8²";
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "faces/level3_nz.exr"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "preview/chain.png"));
  // The level-0 cross read back as an input gives the same level 0.
  const auto second = dir.path() / "b.ktx2";
  auto again = run(fmt::format("{} bake {} -o {} --size 8 -q --format rgba32f", shell_quote(glint_exe()),
                               shell_quote((dir.path() / "cross/level0_cross.exr").string()),
                               shell_quote(second.string())));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  cube::Chain a, b;
  std::map<std::string, std::string> kv;
  std::string error;
  ASSERT_TRUE(cube::read_ktx2(first, a, kv, error)) << error;
  ASSERT_TRUE(cube::read_ktx2(second, b, kv, error)) << error;
  double worst = 0;
  for (int f = 0; f < 6; ++f)
    for (size_t k = 0; k < 64; ++k)
      worst = std::max(worst, double(std::abs(a.levels[0].faces[size_t(f)][k].x - b.levels[0].faces[size_t(f)][k].x)) /
                                  (1e-3 + std::abs(a.levels[0].faces[size_t(f)][k].x)));
  EXPECT_LT(worst, 2e-3) << "fp16 rounding of the first bake only";
}

TEST(BakeCli, ReportWritesCsvPlotAndMarkdown) {
  using namespace glint::test;
  TempDir dir;
  const auto map = source_dir() / ".cache/assets/decoded/venice.exr";
  const auto doc = dir.write("doc.md", "# Doc\n<!-- bake-report:begin -->\nold\n<!-- bake-report:end -->\ntail\n");
  auto r = run(fmt::format("{} bake --report {} --report-map {} --size 8 --report-small 4 --end-to-end 100 "
                           "--update-doc {}",
                           shell_quote(glint_exe()), shell_quote((dir.path() / "report").string()),
                           shell_quote(map.string()), shell_quote(doc.string())));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = read_text(dir.path() / "report/bake-report.csv");
  for (const char* m : {"exact", "cone", "fast", "importance", "vulkan"})
    EXPECT_NE(csv.find(std::string(",") + m + ","), std::string::npos) << m << "\n" << csv.substr(0, 400);
  EXPECT_NE(read_text(dir.path() / "report/bake-report.svg").find("<svg"), std::string::npos);
  const std::string md = read_text(doc);
  EXPECT_EQ(md.find("old"), std::string::npos);
  EXPECT_NE(md.find("tail"), std::string::npos);
  EXPECT_NE(md.find("img/bake-report.svg"), std::string::npos) << md;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "img/bake-report.svg"));
}
