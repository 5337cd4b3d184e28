// Cube-map conventions of docs/method.md §7 and the sampling the CPU reference
// relies on.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "glint/cubemap/cube.hpp"

using namespace glint::cube;

TEST(Cube, MajorAxisFaces) {
  EXPECT_EQ(face_coord({1, 0, 0}).face, pos_x);
  EXPECT_EQ(face_coord({-1, 0, 0}).face, neg_x);
  EXPECT_EQ(face_coord({0, 1, 0}).face, pos_y);
  EXPECT_EQ(face_coord({0, -1, 0}).face, neg_y);
  EXPECT_EQ(face_coord({0, 0, 1}).face, pos_z);
  EXPECT_EQ(face_coord({0, 0, -1}).face, neg_z);
}

TEST(Cube, VulkanFaceTable) {
  // Vulkan spec, cube map face selection: +X: sc = -rz, tc = -ry.
  FaceCoord a = face_coord({1, -0.5, -0.5});
  EXPECT_EQ(a.face, pos_x);
  EXPECT_DOUBLE_EQ(a.s, 0.75);
  EXPECT_DOUBLE_EQ(a.t, 0.75);
  // +Y: sc = +rx, tc = +rz.
  FaceCoord b = face_coord({0.5, 1, 0.5});
  EXPECT_EQ(b.face, pos_y);
  EXPECT_DOUBLE_EQ(b.s, 0.75);
  EXPECT_DOUBLE_EQ(b.t, 0.75);
  // -Y: sc = +rx, tc = -rz.
  FaceCoord c = face_coord({0.5, -1, 0.5});
  EXPECT_DOUBLE_EQ(c.t, 0.25);
  // -Z: sc = -rx, tc = -ry.
  FaceCoord d = face_coord({0.5, 0.5, -1});
  EXPECT_EQ(d.face, neg_z);
  EXPECT_DOUBLE_EQ(d.s, 0.25);
  EXPECT_DOUBLE_EQ(d.t, 0.25);
}

TEST(Cube, DirectionRoundTrip) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 10000; ++k) {
    glm::dvec3 dir(u(rng), u(rng), u(rng));
    if (glm::length(dir) < 1e-3) continue;
    FaceCoord fc = face_coord(dir);
    glm::dvec3 back = direction(fc.face, fc.s, fc.t);
    EXPECT_NEAR(glm::dot(glm::normalize(back), glm::normalize(dir)), 1.0, 1e-12);
  }
}

TEST(Cube, ZeroDirectionIsDefined) {
  FaceCoord fc = face_coord({0, 0, 0});
  EXPECT_EQ(fc.face, pos_x);
  EXPECT_EQ(fc.s, 0.5);
}

TEST(Cube, SolidAnglesSumToFourPi) {
  for (int size : {1, 2, 3, 16, 64}) {
    double sum = 0;
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) sum += texel_solid_angle(size, i, j);
    EXPECT_NEAR(sum, 4 * M_PI, 1e-9) << size;
  }
  EXPECT_NEAR(texel_solid_angle(1, 0, 0), 4 * M_PI / 6, 1e-12);
  EXPECT_GT(texel_solid_angle(8, 3, 3), texel_solid_angle(8, 0, 0)) << "centre texels subtend more";
}

TEST(Cube, FaceSolidAngleTableMatchesTheTexelFormula) {
  // The corner-sharing table is the same arithmetic as texel_solid_angle,
  // so it must agree exactly, odd sizes included.
  for (int size : {1, 2, 3, 16, 33}) {
    const std::vector<double> table = face_solid_angles(size);
    ASSERT_EQ(table.size(), size_t(size) * size_t(size));
    double sum = 0;
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        EXPECT_EQ(table[size_t(j) * size_t(size) + size_t(i)], texel_solid_angle(size, i, j)) << size << " " << i << "," << j;
        sum += table[size_t(j) * size_t(size) + size_t(i)];
      }
    EXPECT_NEAR(sum, 4 * M_PI / 6, 1e-12) << size;
  }
}

TEST(Cube, LatLongConventions) {
  auto near = [](glm::dvec3 a, glm::dvec3 b) { return glm::length(a - b) < 1e-12; };
  EXPECT_TRUE(near(latlong_direction(0.3, 0.0), {0, 1, 0})) << "top row looks at +Y";
  EXPECT_TRUE(near(latlong_direction(0.5, 0.5), {0, 0, -1})) << "centre looks at -Z";
  EXPECT_TRUE(near(latlong_direction(0.75, 0.5), {1, 0, 0})) << "u = 0.75 looks at +X";
  double u, v;
  latlong_uv(latlong_direction(0.2, 0.7), u, v);
  EXPECT_NEAR(u, 0.2, 1e-12);
  EXPECT_NEAR(v, 0.7, 1e-12);
}

TEST(Cube, LevelSizes) {
  EXPECT_EQ(level_size(256, 0), 256);
  EXPECT_EQ(level_size(256, 8), 1);
  EXPECT_EQ(level_size(256, 12), 1);
  EXPECT_EQ(level_size(6, 1), 3);
  EXPECT_EQ(max_levels(256), 9);
  EXPECT_EQ(max_levels(1), 1);
  EXPECT_EQ(max_levels(6), 3);
}

TEST(Cube, ConstantEnvironmentSamplesConstantEverywhere) {
  Chain c = make_chain(4, 3);
  for (auto& lv : c.levels)
    for (auto& face : lv.faces)
      for (auto& t : face) t = glm::vec4(0.25f, 0.5f, 2.0f, 1.0f);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 2000; ++k) {
    glm::dvec3 dir(u(rng), u(rng), u(rng));
    glm::dvec4 s = sample_trilinear(c, std::abs(u(rng)) * 2.0, dir);
    EXPECT_NEAR(s.x, 0.25, 1e-6);
    EXPECT_NEAR(s.z, 2.0, 1e-6);
  }
}

TEST(Cube, TexelCentreReturnsTheTexel) {
  Chain c = make_test_pattern(8, 4);
  const Level& lv = c.levels[0];
  for (int f = 0; f < 6; ++f) {
    glm::dvec4 s = sample_bilinear(lv, texel_direction(f, 8, 3, 5));
    glm::dvec4 t(lv.at(f, 3, 5));
    EXPECT_NEAR(glm::length(s - t), 0.0, 1e-6) << f;
  }
}

TEST(Cube, SeamlessAcrossFaceEdges) {
  // A smooth function of direction, baked per texel: lookups just either
  // side of every face edge must agree closely (no seams).
  const int n = 32;
  Chain c = make_chain(n, 1);
  auto smooth = [](glm::dvec3 d) {
    d = glm::normalize(d);
    return glm::vec4(float(0.5 + 0.5 * d.x), float(0.5 + 0.5 * d.y), float(0.5 + 0.5 * d.z), 1.0f);
  };
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) c.levels[0].at(f, i, j) = smooth(texel_direction(f, n, i, j));
  double worst = 0;
  for (int f = 0; f < 6; ++f)
    for (double along = 0.05; along < 1.0; along += 0.1) {
      glm::dvec3 inside = direction(f, 1.0 - 1e-6, along), outside = direction(f, 1.0 + 1e-6, along);
      glm::dvec4 a = sample_bilinear(c.levels[0], inside), b = sample_bilinear(c.levels[0], outside);
      worst = std::max(worst, glm::length(a - b));
    }
  // Clamp-to-edge (no seamless filtering) jumps by ~0.5/n here; seamless
  // lookups agree to rounding.
  EXPECT_LT(worst, 0.05 / n) << "a seam between faces";
}

TEST(Cube, TestPatternDistinguishesFacesAndLevels) {
  Chain c = make_test_pattern(16, 5);
  std::set<std::tuple<int, int, int>> colors;
  for (int f = 0; f < 6; ++f) {
    glm::vec4 t = c.levels[0].at(f, 5, 6);
    colors.insert({int(t.x * 100), int(t.y * 100), int(t.z * 100)});
  }
  EXPECT_EQ(colors.size(), 6u) << "each face has its own colour";
  EXPECT_GT(c.levels[0].at(0, 5, 6).x, c.levels[4].at(0, 0, 0).x) << "levels darken";
}
