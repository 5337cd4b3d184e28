// Cube-map image I/O: the cross layouts (round trips, continuity across
// every shared edge, faces where the header says), loading crosses and face
// files with the baker's texel rule, and the EXR/PNG writers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glint/baker/cube_io.hpp"
#include "glint/baker/synthetic.hpp"
#include "glint/image/rgba_file.hpp"
#include "support/test_support.hpp"

using namespace glint;
using namespace glint::bake;
namespace fs = std::filesystem;

namespace {

const char* const kNames[6] = {"px", "nx", "py", "ny", "pz", "nz"};

// Every texel distinct in every channel, alpha included.
cube::Level numbered_level(int size) {
  cube::Level lv;
  lv.size = size;
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        const float k = float((f * size + j) * size + i);
        lv.faces[size_t(f)].push_back(glm::vec4(k + 0.125f, k * 0.5f + 0.25f, -k, 1.0f / (k + 1.0f)));
      }
  return lv;
}

// rgb = f(texel direction), alpha 1.
template <class Fn>
cube::Level level_of(int size, const Fn& fn) {
  cube::Level lv;
  lv.size = size;
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i)
        lv.faces[size_t(f)].push_back(glm::vec4(fn(glm::normalize(cube::texel_direction(f, size, i, j))), 1.0f));
  return lv;
}

bool same_bits(const cube::Level& a, const cube::Level& b) {
  if (a.size != b.size) return false;
  for (size_t f = 0; f < 6; ++f)
    if (a.faces[f].size() != b.faces[f].size() ||
        std::memcmp(a.faces[f].data(), b.faces[f].data(), a.faces[f].size() * sizeof(glm::vec4)) != 0)
      return false;
  return true;
}

// The face as an image, for writing face files.
ImageRGBA face_image(const cube::Level& lv, int f) { return ImageRGBA{lv.size, lv.size, lv.faces[size_t(f)]}; }

struct ReadBack {
  int width = 0, height = 0, channels = 0;
  std::vector<float> data;
  float at(int x, int y, int c) const {
    return data[(size_t(y) * size_t(width) + size_t(x)) * size_t(channels) + size_t(c)];
  }
};
ReadBack read_back(const fs::path& p) {
  ReadBack r;
  auto in = OIIO::ImageInput::open(p.string());
  if (!in) {
    ADD_FAILURE() << "cannot open " << p;
    return r;
  }
  r.width = in->spec().width;
  r.height = in->spec().height;
  r.channels = in->spec().nchannels;
  r.data.resize(size_t(r.width) * size_t(r.height) * size_t(r.channels));
  EXPECT_TRUE(in->read_image(0, 0, 0, r.channels, OIIO::TypeDesc::FLOAT, r.data.data())) << in->geterror();
  return r;
}

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// Six face files env_{face}.exr of `lv` in `dir`, skipping layer `skip`.
std::string write_faces(const fs::path& dir, const cube::Level& lv, int skip = -1) {
  std::string error;
  for (int f = 0; f < 6; ++f) {
    if (f == skip) continue;
    EXPECT_TRUE(image::write_image(dir / fmt::format("env_{}.exr", kNames[f]), face_image(lv, f), error)) << error;
  }
  return (dir / "env_{face}.exr").string();
}

// Largest |f| difference between neighbouring cross pixels that lie in
// different used cells, and how many such pairs there are.
struct Seams {
  double worst = 0;
  int pairs = 0;
};
Seams seams(const ImageRGBA& img, int size) {
  Seams s;
  auto visit = [&](int x0, int y0, int x1, int y1) {
    const glm::vec4 a = img.at(x0, y0), b = img.at(x1, y1);
    if (a.a == 0 || b.a == 0 || (x0 / size == x1 / size && y0 / size == y1 / size)) return;
    s.worst = std::max(s.worst, double(std::abs(a.r - b.r)));
    ++s.pairs;
  };
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (x + 1 < img.width) visit(x, y, x + 1, y);
      if (y + 1 < img.height) visit(x, y, x, y + 1);
    }
  return s;
}

// Largest |f| difference between neighbouring texels inside one face.
double texel_step(const cube::Level& lv) {
  double step = 0;
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < lv.size; ++j)
      for (int i = 0; i < lv.size; ++i) {
        if (i + 1 < lv.size) step = std::max(step, double(std::abs(lv.at(f, i, j).r - lv.at(f, i + 1, j).r)));
        if (j + 1 < lv.size) step = std::max(step, double(std::abs(lv.at(f, i, j).r - lv.at(f, i, j + 1).r)));
      }
  return step;
}

glm::vec3 rgb(const ImageRGBA& img, int x, int y) { return glm::vec3(img.at(x, y)); }
glm::vec3 dir_of(int face, int size, int i, int j) {
  return glm::vec3(glm::normalize(cube::texel_direction(face, size, i, j)));
}

}  // namespace

TEST(CubeIo, HorizontalCrossRoundTripsBitExactly) {
  const cube::Level lv = numbered_level(5);
  const ImageRGBA img = cross_image(lv, CrossLayout::horizontal);
  EXPECT_EQ(img.width, 20);
  EXPECT_EQ(img.height, 15);
  EXPECT_TRUE(same_bits(level_from_cross(img, CrossLayout::horizontal), lv));
}

TEST(CubeIo, VerticalCrossRoundTripsBitExactly) {
  const cube::Level lv = numbered_level(5);
  const ImageRGBA img = cross_image(lv, CrossLayout::vertical);
  EXPECT_EQ(img.width, 15);
  EXPECT_EQ(img.height, 20);
  EXPECT_TRUE(same_bits(level_from_cross(img, CrossLayout::vertical), lv));
}

TEST(CubeIo, CrossOfTheWrongSizeGivesAnEmptyLevel) {
  const ImageRGBA img{10, 7, std::vector<glm::vec4>(70, glm::vec4(1.0f))};
  EXPECT_EQ(level_from_cross(img, CrossLayout::horizontal).size, 0);
  EXPECT_EQ(level_from_cross(img, CrossLayout::vertical).size, 0);
}

TEST(CubeIo, CrossesAreContinuousAcrossEveryInternalEdge) {
  const int n = 32;
  const cube::Level lv = level_of(n, [](const glm::dvec3& d) { return glm::vec3(float(d.x + 2 * d.y + 3 * d.z)); });
  const double step = texel_step(lv);
  for (CrossLayout layout : {CrossLayout::horizontal, CrossLayout::vertical}) {
    const Seams s = seams(cross_image(lv, layout), n);
    // Both layouts have five internal edges of n pixel pairs each.
    EXPECT_EQ(s.pairs, 5 * n);
    EXPECT_LE(s.worst, step) << "layout " << int(layout);
  }
  // The check has teeth: +X and -X swapped breaks the row of side faces.
  cube::Level swapped = lv;
  std::swap(swapped.faces[cube::pos_x], swapped.faces[cube::neg_x]);
  EXPECT_GT(seams(cross_image(swapped, CrossLayout::horizontal), n).worst, 2 * step);
}

TEST(CubeIo, HorizontalCrossPutsFacesWhereTheHeaderSays) {
  const int n = 4;
  const cube::Level lv = level_of(n, [](const glm::dvec3& d) { return glm::vec3(d); });
  const ImageRGBA img = cross_image(lv, CrossLayout::horizontal);
  // Cell (col, row) → face, each with s right and t down.
  EXPECT_EQ(rgb(img, 1 * n + 0, 0 * n + 0), dir_of(cube::pos_y, n, 0, 0));
  EXPECT_EQ(rgb(img, 0 * n + 3, 1 * n + 1), dir_of(cube::neg_x, n, 3, 1));
  EXPECT_EQ(rgb(img, 1 * n + 2, 1 * n + 0), dir_of(cube::pos_z, n, 2, 0));
  EXPECT_EQ(rgb(img, 2 * n + 0, 1 * n + 3), dir_of(cube::pos_x, n, 0, 3));
  EXPECT_EQ(rgb(img, 3 * n + 3, 1 * n + 3), dir_of(cube::neg_z, n, 3, 3));
  EXPECT_EQ(rgb(img, 1 * n + 1, 2 * n + 2), dir_of(cube::neg_y, n, 1, 2));
  // The centre cell looks at +Z, with +Y above it.
  EXPECT_GT(rgb(img, 1 * n + 1, 1 * n + 1).z, 0.5f);
  EXPECT_GT(rgb(img, 1 * n + 1, 0 * n + 1).y, 0.5f);
}

TEST(CubeIo, VerticalCrossTurnsNegativeZ) {
  const int n = 4;
  const cube::Level lv = level_of(n, [](const glm::dvec3& d) { return glm::vec3(d); });
  const ImageRGBA img = cross_image(lv, CrossLayout::vertical);
  EXPECT_EQ(rgb(img, 1 * n + 0, 0 * n + 0), dir_of(cube::pos_y, n, 0, 0));
  EXPECT_EQ(rgb(img, 0 * n + 1, 1 * n + 2), dir_of(cube::neg_x, n, 1, 2));
  EXPECT_EQ(rgb(img, 2 * n + 3, 1 * n + 0), dir_of(cube::pos_x, n, 3, 0));
  EXPECT_EQ(rgb(img, 1 * n + 0, 2 * n + 3), dir_of(cube::neg_y, n, 0, 3));
  // -Z turned 180°: its texel (0, 0) lands at the cell's bottom right.
  EXPECT_EQ(rgb(img, 1 * n + 3, 3 * n + 3), dir_of(cube::neg_z, n, 0, 0));
  EXPECT_EQ(rgb(img, 1 * n + 0, 3 * n + 0), dir_of(cube::neg_z, n, 3, 3));
}

TEST(CubeIo, UnusedCellsAreTransparentBlack) {
  const int n = 3;
  const ImageRGBA h = cross_image(numbered_level(n), CrossLayout::horizontal);
  const ImageRGBA v = cross_image(numbered_level(n), CrossLayout::vertical);
  for (auto [img, cells] :
       {std::pair{&h, std::vector<std::pair<int, int>>{{0, 0}, {2, 0}, {3, 0}, {0, 2}, {2, 2}, {3, 2}}},
        std::pair{&v, std::vector<std::pair<int, int>>{{0, 0}, {2, 0}, {0, 2}, {2, 2}, {0, 3}, {2, 3}}}})
    for (auto [col, row] : cells)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) ASSERT_EQ(img->at(col * n + i, row * n + j), glm::vec4(0.0f)) << col << "," << row;
}

TEST(CubeIo, LoadCrossTellsTheLayoutFromTheAspect) {
  glint::test::TempDir dir;
  const cube::Level lv = level_of(4, [](const glm::dvec3& d) { return glm::vec3(glm::abs(d)); });
  std::string error;
  for (CrossLayout layout : {CrossLayout::horizontal, CrossLayout::vertical}) {
    const fs::path p = dir.path() / fmt::format("cross{}.exr", int(layout));
    ASSERT_TRUE(image::write_image(p, cross_image(lv, layout), error)) << error;
    cube::Level back;
    size_t negatives = 99;
    ASSERT_TRUE(load_cross(p, NegativeRule::error, back, negatives, error)) << error;
    EXPECT_EQ(negatives, 0u);
    EXPECT_TRUE(same_bits(back, lv)) << "layout " << int(layout);
  }
}

TEST(CubeIo, BadCrossAspectIsAnErrorNamingTheSize) {
  glint::test::TempDir dir;
  std::string error;
  const fs::path p = dir.path() / "odd.exr";
  ASSERT_TRUE(image::write_image(p, ImageRGBA{10, 6, std::vector<glm::vec4>(60, glm::vec4(1.0f))}, error)) << error;
  cube::Level out;
  size_t negatives = 0;
  EXPECT_FALSE(load_cross(p, NegativeRule::clamp, out, negatives, error));
  EXPECT_NE(error.find("10x6"), std::string::npos) << error;
  EXPECT_NE(error.find("4:3"), std::string::npos) << error;
  EXPECT_NE(error.find("3:4"), std::string::npos) << error;
}

TEST(CubeIo, LoadCrossCountsClampedNegatives) {
  glint::test::TempDir dir;
  ImageRGBA img =
      cross_image(level_of(2, [](const glm::dvec3&) { return glm::vec3(1.0f); }), CrossLayout::horizontal);
  img.at(2, 2).g = -1.0f;  // +Z
  img.at(6, 3).b = -1.0f;  // -Z
  std::string error;
  ASSERT_TRUE(image::write_image(dir.path() / "neg.exr", img, error)) << error;
  cube::Level out;
  size_t negatives = 0;
  ASSERT_TRUE(load_cross(dir.path() / "neg.exr", NegativeRule::clamp, out, negatives, error)) << error;
  EXPECT_EQ(negatives, 2u);
  EXPECT_EQ(out.at(cube::pos_z, 0, 0), glm::vec4(1.0f, 0.0f, 1.0f, 1.0f));
}

TEST(CubeIo, IsFacePatternLooksForTheFaceTag) {
  EXPECT_TRUE(is_face_pattern("sky_{face}.exr"));
  EXPECT_FALSE(is_face_pattern("sky_face.exr"));
  EXPECT_FALSE(is_face_pattern("sky_{FACE}.exr"));
}

TEST(CubeIo, FacePatternRoundTrips) {
  glint::test::TempDir dir;
  const cube::Level lv = level_of(4, [](const glm::dvec3& d) { return glm::vec3(d * d); });
  const std::string pattern = write_faces(dir.path(), lv);
  cube::Level back;
  size_t negatives = 99;
  std::string error;
  ASSERT_TRUE(load_faces(pattern, NegativeRule::error, back, negatives, error)) << error;
  EXPECT_EQ(negatives, 0u);
  EXPECT_TRUE(same_bits(back, lv));
}

TEST(CubeIo, FacePatternWithoutTagIsAnError) {
  cube::Level out;
  size_t negatives = 0;
  std::string error;
  EXPECT_FALSE(load_faces("sky.exr", NegativeRule::clamp, out, negatives, error));
  EXPECT_NE(error.find("{face}"), std::string::npos) << error;
}

TEST(CubeIo, MissingFaceFileIsNamed) {
  glint::test::TempDir dir;
  const std::string pattern = write_faces(dir.path(), numbered_level(2), cube::neg_y);
  cube::Level out;
  size_t negatives = 0;
  std::string error;
  EXPECT_FALSE(load_faces(pattern, NegativeRule::clamp, out, negatives, error));
  EXPECT_NE(error.find((dir.path() / "env_ny.exr").string()), std::string::npos) << error;
  EXPECT_NE(error.find("missing"), std::string::npos) << error;
}

TEST(CubeIo, MismatchedFaceSizesAreAnError) {
  glint::test::TempDir dir;
  const std::string pattern = write_faces(dir.path(), numbered_level(4), cube::pos_z);
  std::string error;
  ASSERT_TRUE(image::write_image(dir.path() / "env_pz.exr", face_image(numbered_level(8), cube::pos_z), error)) << error;
  cube::Level out;
  size_t negatives = 0;
  EXPECT_FALSE(load_faces(pattern, NegativeRule::clamp, out, negatives, error));
  EXPECT_NE(error.find("env_pz.exr: face is 8x8 but"), std::string::npos) << error;
  EXPECT_NE(error.find("env_px.exr is 4x4"), std::string::npos) << error;
}

TEST(CubeIo, NonSquareFaceIsAnError) {
  glint::test::TempDir dir;
  const std::string pattern = write_faces(dir.path(), numbered_level(4), cube::pos_x);
  std::string error;
  ASSERT_TRUE(image::write_image(dir.path() / "env_px.exr",
                              ImageRGBA{4, 3, std::vector<glm::vec4>(12, glm::vec4(1.0f))}, error))
      << error;
  cube::Level out;
  size_t negatives = 0;
  EXPECT_FALSE(load_faces(pattern, NegativeRule::clamp, out, negatives, error));
  EXPECT_NE(error.find("env_px.exr: face is 4x3, not square"), std::string::npos) << error;
}

TEST(CubeIo, NanInAFaceFileIsRejectedNamingFileAndPixel) {
  glint::test::TempDir dir;
  const cube::Level lv = level_of(4, [](const glm::dvec3&) { return glm::vec3(0.5f); });
  const std::string pattern = write_faces(dir.path(), lv, cube::pos_y);
  ImageRGBA bad = face_image(lv, cube::pos_y);
  bad.at(3, 1).r = std::nanf("");
  std::string error;
  ASSERT_TRUE(image::write_image(dir.path() / "env_py.exr", bad, error)) << error;
  cube::Level out;
  size_t negatives = 0;
  EXPECT_FALSE(load_faces(pattern, NegativeRule::clamp, out, negatives, error));
  EXPECT_NE(error.find("env_py.exr: non-finite texel at pixel (3, 1)"), std::string::npos) << error;
}

TEST(CubeIo, FaceNegativesAreSummedOverTheSixFiles) {
  glint::test::TempDir dir;
  cube::Level lv = level_of(2, [](const glm::dvec3&) { return glm::vec3(1.0f); });
  lv.at(cube::pos_x, 1, 0).r = -0.5f;
  lv.at(cube::neg_z, 0, 1).g = -0.5f;
  lv.at(cube::neg_z, 1, 1).b = -0.5f;
  const std::string pattern = write_faces(dir.path(), lv);
  cube::Level out;
  size_t negatives = 0;
  std::string error;
  ASSERT_TRUE(load_faces(pattern, NegativeRule::clamp, out, negatives, error)) << error;
  EXPECT_EQ(negatives, 3u);
  EXPECT_FALSE(load_faces(pattern, NegativeRule::error, out, negatives, error));
  EXPECT_NE(error.find("env_px.exr: negative texel at pixel (1, 0)"), std::string::npos) << error;
}

TEST(CubeIo, WriteFaceExrsWritesEveryLevelAndFace) {
  glint::test::TempDir dir;
  const cube::Chain chain = cube::make_test_pattern(8, 4);
  const fs::path out = dir.path() / "faces";  // created by the writer
  std::string error;
  ASSERT_TRUE(write_face_exrs(out, chain, error)) << error;
  std::set<std::string> expected;
  for (int l = 0; l < 4; ++l)
    for (int f = 0; f < 6; ++f) {
      const std::string name = fmt::format("level{}_{}.exr", l, kNames[f]);
      expected.insert(name);
      const ReadBack r = read_back(out / name);
      EXPECT_EQ(r.width, 8 >> l) << name;
      EXPECT_EQ(r.height, 8 >> l) << name;
      ASSERT_EQ(r.channels, 4) << name;
      EXPECT_EQ(r.at(0, 0, 0), chain.levels[size_t(l)].at(f, 0, 0).r) << name;
    }
  EXPECT_EQ(listing(out), expected);  // and no temporaries
}

TEST(CubeIo, WriteCrossExrsWritesOneCrossPerLevel) {
  glint::test::TempDir dir;
  const cube::Chain chain = cube::make_test_pattern(8, 4);
  std::string error;
  ASSERT_TRUE(write_cross_exrs(dir.path() / "cross", chain, CrossLayout::vertical, error)) << error;
  std::set<std::string> expected;
  for (int l = 0; l < 4; ++l) {
    const std::string name = fmt::format("level{}_cross.exr", l);
    expected.insert(name);
    const ReadBack r = read_back(dir.path() / "cross" / name);
    EXPECT_EQ(r.width, 3 * (8 >> l)) << name;
    EXPECT_EQ(r.height, 4 * (8 >> l)) << name;
    cube::Level back;
    size_t negatives = 0;
    ASSERT_TRUE(load_cross(dir.path() / "cross" / name, NegativeRule::error, back, negatives, error)) << error;
    EXPECT_TRUE(same_bits(back, chain.levels[size_t(l)])) << name;
  }
  EXPECT_EQ(listing(dir.path() / "cross"), expected);
}

TEST(CubeIo, WritePreviewsWritesLevelPngsAndAChainPng) {
  glint::test::TempDir dir;
  cube::Chain chain = cube::make_chain(8, 4);
  for (auto& lv : chain.levels)
    for (auto& face : lv.faces)
      for (auto& t : face) t = glm::vec4(0.25f, 0.5f, 0.0f, 0.0f);  // alpha 0 in the chain: previews are opaque anyway
  std::string error;
  ASSERT_TRUE(write_previews(dir.path() / "preview", chain, 2.0, error)) << error;
  const fs::path out = dir.path() / "preview";
  EXPECT_EQ(listing(out), (std::set<std::string>{"level0.png", "level1.png", "level2.png", "level3.png", "chain.png"}));
  for (int l = 0; l < 4; ++l) {
    const ReadBack r = read_back(out / fmt::format("level{}.png", l));
    const int s = 8 >> l;
    EXPECT_EQ(r.width, 4 * s);
    EXPECT_EQ(r.height, 3 * s);
    ASSERT_EQ(r.channels, 4);
    // ×4: 0.25 → 1, 0.5 → 2 clamped to 1; face opaque, corner transparent.
    EXPECT_EQ(r.at(s, s, 0), 1.0f);
    EXPECT_EQ(r.at(s, s, 1), 1.0f);
    EXPECT_EQ(r.at(s, s, 2), 0.0f);
    EXPECT_EQ(r.at(s, s, 3), 1.0f);
    EXPECT_EQ(r.at(0, 0, 3), 0.0f);
  }
  // Four 32×24 tiles in a 2×2 grid with a 2-pixel gap.
  const ReadBack c = read_back(out / "chain.png");
  EXPECT_EQ(c.width, 2 * 32 + 2);
  EXPECT_EQ(c.height, 2 * 24 + 2);
}

TEST(CubeIo, ChainPreviewScalesEachLevelUpByNearest) {
  glint::test::TempDir dir;
  const cube::Chain chain = cube::make_test_pattern(4, 3);  // faces 4, 2, 1
  std::string error;
  ASSERT_TRUE(write_previews(dir.path(), chain, 0.0, error)) << error;
  const ReadBack c = read_back(dir.path() / "chain.png");
  const ReadBack l2 = read_back(dir.path() / "level2.png");
  // Tiles of 16×12, 2 columns, a gap of 2: level 2 is the bottom-left tile,
  // each of its 1-pixel faces a 4×4 block.
  ASSERT_EQ(c.width, 2 * 16 + 2);
  ASSERT_EQ(c.height, 2 * 12 + 2);
  const int oy = 12 + 2;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 16; ++x)
      for (int ch = 0; ch < 4; ++ch) ASSERT_EQ(c.at(x, oy + y, ch), l2.at(x / 4, y / 4, ch)) << x << "," << y;
}

TEST(CubeIo, OneTexelFacesWork) {
  glint::test::TempDir dir;
  const cube::Chain chain = cube::make_test_pattern(1, 1);
  std::string error;
  ASSERT_TRUE(write_face_exrs(dir.path(), chain, error)) << error;
  ASSERT_TRUE(write_cross_exrs(dir.path(), chain, CrossLayout::horizontal, error)) << error;
  ASSERT_TRUE(write_previews(dir.path(), chain, 0.0, error)) << error;
  EXPECT_EQ(read_back(dir.path() / "level0_nz.exr").width, 1);
  EXPECT_EQ(read_back(dir.path() / "level0.png").width, 4);
  cube::Level back;
  size_t negatives = 0;
  ASSERT_TRUE(load_cross(dir.path() / "level0_cross.exr", NegativeRule::error, back, negatives, error)) << error;
  EXPECT_TRUE(same_bits(back, chain.levels[0]));
  ASSERT_TRUE(load_faces((dir.path() / "level0_{face}.exr").string(), NegativeRule::error, back, negatives, error))
      << error;
  EXPECT_TRUE(same_bits(back, chain.levels[0]));
}

TEST(CubeIo, EmptyChainIsAnError) {
  glint::test::TempDir dir;
  std::string error;
  EXPECT_FALSE(write_previews(dir.path(), cube::Chain{}, 0.0, error));
  EXPECT_NE(error.find("no levels"), std::string::npos) << error;
}

// A built-in map goes wherever a path does: load_environment makes level 0 of it.
TEST(Synthetic, LoadEnvironmentPutsTheSunInItsCubeTexelAndKeepsItsEnergy) {
  const double radius = 0.5 * kSunDiameterDegrees * M_PI / 180.0;
  const double disc = 2.0 * M_PI * (1.0 - std::cos(radius));
  double worst_energy = 0;
  for (const std::string& name : synthetic_names()) {
    cube::Level level0;
    size_t negatives = 0;
    std::string error;
    ASSERT_TRUE(load_environment(name, NegativeRule::clamp, 16, level0, negatives, error)) << error;
    const glm::dvec3 sun = *synthetic_sun_direction(name);
    double energy = 0, brightest = -1, angle = 0;
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) {
          const glm::dvec3 d = cube::texel_direction(f, 16, i, j);
          const double excess = level0.at(f, i, j).x - synthetic_sky(d).x;
          energy += excess * cube::texel_solid_angle(16, i, j);
          if (level0.at(f, i, j).x > brightest)
            brightest = level0.at(f, i, j).x, angle = std::acos(std::min(1.0, glm::dot(glm::normalize(d), sun)));
        }
    const double rel = std::abs(energy / (kSunRadiance * disc) - 1.0);
    worst_energy = std::max(worst_energy, rel);
    // A 16² texel is at most 2·atan(1/8) ≈ 14° across: its centre lies within 10° of the sun.
    EXPECT_LT(angle * 180.0 / M_PI, 10.0) << name;
    EXPECT_LT(rel, 0.02) << name;  // measured 1.2 %: bilinear footprint sampling of a 3-texel disc
  }
  std::printf("worst level-0 sun energy error at 16²: %.3g\n", worst_energy);
}
