// The CPU reference against hand-derived values of method.md §1–§5, and the
// defined edge cases of docs/shading.md.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "glint/reference/shading.hpp"

using namespace glint;
using namespace glint::reference;

namespace {
Features lit(std::initializer_list<Term> terms, int lights = 1) {
  Features f;
  for (Term t : terms) f.term[size_t(t)] = true;
  f.lights = f.lit() ? lights : 0;
  return f;
}
bool finite(const glm::dvec3& c) { return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z); }
PixelInputs at_origin_facing_z() { return {{0, 0, 0}, {0, 0, 1}, {0, 0}}; }
}  // namespace

TEST(Reference, AmbientIsColourTimesIntensity) {
  MaterialValues m;
  m.color[0] = {0.2, 0.4, 0.6};
  m.intensity[0] = 0.5;
  glm::dvec3 c = shade(lit({Term::ambient}), m, {}, at_origin_facing_z());
  EXPECT_NEAR(c.x, 0.1, 1e-15);
  EXPECT_NEAR(c.z, 0.3, 1e-15);
}

TEST(Reference, LambertAndBackFacingLight) {
  MaterialValues m;
  m.color[1] = {1, 0.5, 0.25};
  m.intensity[1] = 2;
  Scene s;
  s.lights = {{{0, 0, 3}, {1, 1, 1}, {1, 1, 1}}};
  glm::dvec3 c = shade(lit({Term::diffuse}), m, s, at_origin_facing_z());
  EXPECT_NEAR(c.x, 2.0, 1e-12);
  // 60 degrees: N.L = 0.5.
  s.lights[0].position = {std::sin(M_PI / 3), 0, std::cos(M_PI / 3)};
  EXPECT_NEAR(shade(lit({Term::diffuse}), m, s, at_origin_facing_z()).x, 1.0, 1e-12);
  s.lights[0].position = {0, 0, -1};
  EXPECT_EQ(shade(lit({Term::diffuse}), m, s, at_origin_facing_z()), glm::dvec3(0.0)) << "no negative light";
}

TEST(Reference, PhongPeakAndFalloff) {
  MaterialValues m;
  m.power = 16;
  Scene s;
  s.eye = {0, 0, 5};
  s.lights = {{{0, 0, 2}, {0, 0, 0}, {1, 1, 1}}};
  Features f = lit({Term::specular});
  EXPECT_NEAR(shade(f, m, s, at_origin_facing_z()).x, 1.0, 1e-12) << "R = L: the peak";
  // Light at 30 degrees, eye on the normal: R.L = cos 30.
  s.lights[0].position = {std::sin(M_PI / 6), 0, std::cos(M_PI / 6)};
  EXPECT_NEAR(shade(f, m, s, at_origin_facing_z()).x, std::pow(std::cos(M_PI / 6), 16), 1e-12);
}

TEST(Reference, BlinnUsesTheHalfVector) {
  MaterialValues m;
  m.power = 8;
  Scene s;
  s.eye = {0, 0, 5};
  s.lights = {{{std::sin(M_PI / 3), 0, std::cos(M_PI / 3)}, {0, 0, 0}, {1, 1, 1}}};
  Features f = lit({Term::specular});
  f.model = SpecularModel::blinn;
  // H bisects the 60 degrees between V and L: N.H = cos 30.
  EXPECT_NEAR(shade(f, m, s, at_origin_facing_z()).x, std::pow(std::cos(M_PI / 6), 8), 1e-12);
}

TEST(Reference, PowerExtremes) {
  EXPECT_EQ(lobe_power(0.0, 0.0), 1.0) << "pow(0, 0) = 1";
  EXPECT_EQ(lobe_power(0.3, 0.0), 1.0);
  EXPECT_EQ(lobe_power(0.0, 1.0), 0.0);
  EXPECT_EQ(lobe_power(1.0, 1e6), 1.0);
  EXPECT_EQ(lobe_power(0.999, 1e6), 0.0);
  EXPECT_DOUBLE_EQ(lobe_power(0.5, 1.0), 0.5);
}

TEST(Reference, EmissiveIsComponentWiseMax) {
  MaterialValues m;
  m.color[0] = {0.5, 0.1, 0.1};
  m.color[3] = {0.2, 0.3, 0.0};
  glm::dvec3 c = shade(lit({Term::ambient, Term::emissive}), m, {}, at_origin_facing_z());
  EXPECT_EQ(c, glm::dvec3(0.5, 0.3, 0.1));
}

TEST(Reference, ReflectionMixAndLevels) {
  cube::Chain env = cube::make_test_pattern(8, 4);
  Scene s;
  s.environment = &env;
  s.eye = {0, 0, 5};
  MaterialValues m;
  m.color[0] = {1, 1, 1};
  m.reflectance = 0.25;
  m.gloss = 1;
  Features f = lit({Term::ambient});
  f.reflection = ReflectionMode::mirror;
  // Looking down -Z at a +Z normal: the mirror direction is +Z.
  glm::dvec3 want_env = glm::dvec3(cube::sample_trilinear(env, 0.0, {0, 0, 1}));
  glm::dvec3 c = shade(f, m, s, at_origin_facing_z());
  EXPECT_NEAR(glm::length(c - (0.75 * glm::dvec3(1.0) + 0.25 * want_env)), 0.0, 1e-12);
  f.reflection = ReflectionMode::blurred;
  m.gloss = 0.0;
  glm::dvec3 widest = glm::dvec3(cube::sample_trilinear(env, 3.0, {0, 0, 1}));
  EXPECT_NEAR(glm::length(shade(f, m, s, at_origin_facing_z()) - (0.75 * glm::dvec3(1.0) + 0.25 * widest)), 0.0, 1e-12)
      << "gloss 0 samples the last level";
  Features only_env;
  only_env.reflection = ReflectionMode::mirror;
  m.reflectance = 0.5;
  EXPECT_NEAR(glm::length(shade(only_env, m, s, at_origin_facing_z()) - 0.5 * want_env), 0.0, 1e-12) << "k * env";
}

TEST(Reference, DegenerateInputsStayFinite) {
  cube::Chain env = cube::make_test_pattern(4, 3);
  Scene s;
  s.environment = &env;
  s.lights = {{{0, 0, 0}, {1, 1, 1}, {1, 1, 1}}};  // light at the surface point
  s.eye = {0, 0, 0};                              // eye on the surface
  MaterialValues m;
  m.power = 0;
  m.reflectance = 0.5;
  Features f = lit({Term::ambient, Term::diffuse, Term::specular});
  f.reflection = ReflectionMode::blurred;
  f.correction = CorrectionKind::box;
  PixelInputs px{{0, 0, 0}, {0, 0, 0}, {0, 0}};  // zero-length normal
  EXPECT_TRUE(finite(shade(f, m, s, px)));
  px.normal = {0, 0, 1};
  s.eye = {0, 0, 3};
  s.lights[0].position = {1, 0, 1e-7};  // grazing light: N.L ~ 1e-7
  glm::dvec3 g = shade(f, m, s, px);
  EXPECT_TRUE(finite(g));
  m.intensity = {1e6, 1e6, 1e6};
  EXPECT_TRUE(finite(shade(f, m, s, px)));
}

TEST(Correction, SphereAtCentreIsIdentity) {
  glm::dvec3 R = glm::normalize(glm::dvec3(0.3, -0.4, 0.8));
  glm::dvec3 r = correct_sphere({1, 2, 3}, R, {1, 2, 3}, 5.0);
  EXPECT_NEAR(glm::dot(glm::normalize(r), R), 1.0, 1e-14);
}

TEST(Correction, OutsideProxyFallsBack) {
  glm::dvec3 R(0, 0, 1);
  EXPECT_EQ(correct_sphere({0, 0, 10}, R, {0, 0, 0}, 1.0), R);
  EXPECT_EQ(correct_box({5, 0, 0}, R, {0, 0, 0}, {-1, -1, -1}, {1, 1, 1}), R);
}

TEST(Correction, HugeProxiesTendToUncorrected) {
  glm::dvec3 R = glm::normalize(glm::dvec3(1, 2, -2));
  glm::dvec3 s = correct_sphere({1, 1, 1}, R, {0, 0, 0}, 1e20);
  EXPECT_NEAR(glm::dot(glm::normalize(s), R), 1.0, 1e-12);
  glm::dvec3 b = correct_box({1, 1, 1}, R, {0, 0, 0}, glm::dvec3(-1e20), glm::dvec3(1e20));
  EXPECT_NEAR(glm::dot(glm::normalize(b), R), 1.0, 1e-12);
}

TEST(Correction, ZeroRayComponentsAndZeroThickness) {
  // R = (0, 0, -1): the x and y slabs must not divide 0 by 0.
  glm::dvec3 r = correct_box({0.5, 0.5, 0.5}, {0, 0, -1}, {0, 0, 0}, {-1, -1, -1}, {1, 1, 1});
  EXPECT_EQ(r, glm::dvec3(0.5, 0.5, -1.0));
  r = correct_box({0.5, 0.5, 0.5}, {-0.0, 0.0, 1}, {0, 0, 0}, {-1, -1, -1}, {1, 1, 1});
  EXPECT_EQ(r, glm::dvec3(0.5, 0.5, 1.0));
  // Flat box (y thickness 0), P on it, ray leaving upward: hits at t = 0.
  r = correct_box({0.2, 1.0, 0.3}, glm::normalize(glm::dvec3(0, 1, 1)), {0, 1, 0}, {-1, 1, -1}, {1, 1, 1});
  EXPECT_TRUE(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z));
  EXPECT_NEAR(r.y, 0.0, 1e-15);
  // P on a face, ray leaving through it.
  r = correct_box({1, 0, 0}, {1, 0, 0}, {0, 0, 0}, {-1, -1, -1}, {1, 1, 1});
  EXPECT_EQ(r, glm::dvec3(1, 0, 0));
}

// The box room gives exact ground truth (method.md §3): capture a textured
// room from C into a cube map, then, from P != C, the box-corrected lookup
// sees the wall point the reflected ray really hits, and the plain one
// does not.
TEST(Correction, BoxRoomGroundTruth) {
  const glm::dvec3 bmin(-1.5, 0, -2), bmax(1.5, 2.6, 2), C(0.3, 1.2, -0.4);
  auto wall = [](const glm::dvec3& p) {  // smooth, non-symmetric wall texture
    return glm::dvec3(0.5 + 0.5 * std::sin(2.1 * p.x + 0.3 * p.y), 0.5 + 0.5 * std::sin(1.7 * p.y - 0.5 * p.z),
                      0.5 + 0.5 * std::cos(1.3 * p.z + 0.7 * p.x));
  };
  auto hit = [&](const glm::dvec3& from, const glm::dvec3& d) {
    double t = INFINITY;
    for (int a = 0; a < 3; ++a) {
      if (d[a] > 0) t = std::min(t, (bmax[a] - from[a]) / d[a]);
      if (d[a] < 0) t = std::min(t, (bmin[a] - from[a]) / d[a]);
    }
    return from + t * d;
  };
  const int n = 128;
  cube::Chain env = cube::make_chain(n, 1);
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        env.levels[0].at(f, i, j) =
            glm::vec4(glm::vec3(wall(hit(C, glm::normalize(cube::texel_direction(f, n, i, j))))), 1.0f);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1), s(-1, 1);
  double worst_corrected = 0, mean_plain = 0;
  const int samples = 500;
  for (int k = 0; k < samples; ++k) {
    glm::dvec3 P = bmin + (bmax - bmin) * glm::dvec3(0.1 + 0.8 * u(rng), 0.1 + 0.8 * u(rng), 0.1 + 0.8 * u(rng));
    glm::dvec3 R = glm::normalize(glm::dvec3(s(rng), s(rng), s(rng)));
    glm::dvec3 truth = wall(hit(P, R));
    glm::dvec3 corrected(cube::sample_bilinear(env.levels[0], correct_box(P, R, C, bmin, bmax)));
    glm::dvec3 plain(cube::sample_bilinear(env.levels[0], R));
    worst_corrected = std::max(worst_corrected, glm::length(corrected - truth));
    mean_plain += glm::length(plain - truth) / samples;
  }
  EXPECT_LT(worst_corrected, 0.03) << "agrees up to texel resolution";
  EXPECT_GT(mean_plain, 0.1) << "the uncorrected lookup is visibly wrong";
  std::printf("box room: worst corrected error %.4f, mean uncorrected error %.4f\n", worst_corrected, mean_plain);
}
