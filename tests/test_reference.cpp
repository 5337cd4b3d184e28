// The CPU reference against hand-derived values of docs/method.md §1–§5, and the
// defined edge cases of docs/shading.md.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <functional>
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

namespace {
const glm::dvec3 kBmin(-1.5, 0, -2), kBmax(1.5, 2.6, 2), kC(0.1, 1.1, -0.2);  // the bathroom probe
double angle(const glm::dvec3& a, const glm::dvec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0));
}
bool finite(const Corrected& c) { return finite(c.direction) && finite(c.hit) && std::isfinite(c.t); }
// 1/|X - C| of the box's walls seen from C: an empty room's capture.
cube::Chain box_distance_cube(int n, const glm::dvec3& bmin, const glm::dvec3& bmax, const glm::dvec3& C) {
  cube::Chain chain = cube::make_chain(n, 1);
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const glm::dvec3 d = glm::normalize(cube::texel_direction(f, n, i, j));
        double t = INFINITY;
        for (int a = 0; a < 3; ++a) {
          if (d[a] > 0) t = std::min(t, (bmax[a] - C[a]) / d[a]);
          if (d[a] < 0) t = std::min(t, (bmin[a] - C[a]) / d[a]);
        }
        chain.levels[0].at(f, i, j) = glm::vec4(float(1.0 / t), 0, 0, 1);
      }
  return chain;
}
ProbeValues bathroom(const cube::Chain* distance = nullptr) {
  ProbeValues p;
  p.center = kC;
  p.box_min = kBmin;
  p.box_max = kBmax;
  p.radius = 2.5;
  p.offset_distance = 2.0;
  p.inverse_distance = distance;
  return p;
}
}  // namespace

TEST(Correction, PEqualsCIsIdentity) {
  glm::dvec3 R = glm::normalize(glm::dvec3(0.3, -0.4, 0.8));
  cube::Chain dist = box_distance_cube(32, kBmin, kBmax, kC);
  EXPECT_NEAR(angle(correct_sphere(kC, R, kC, 5.0).direction, R), 0.0, 1e-14);
  EXPECT_NEAR(angle(correct_box(kC, R, kC, kBmin, kBmax).direction, R), 0.0, 1e-14);
  EXPECT_NEAR(angle(correct_offset(kC, R, kC, 2.0).direction, R), 0.0, 1e-14);
  EXPECT_NEAR(angle(correct_depth(kC, R, bathroom(&dist), 4).direction, R), 0.0, 1e-12);
}

TEST(Correction, OffsetMatchesItsFormula) {
  const glm::dvec3 P(0.7, 0.3, 1.1), R = glm::normalize(glm::dvec3(-1, 2, 0.5));
  for (double d : {0.0, 0.5, 2.0, 10.0}) {
    Corrected c = correct_offset(P, R, kC, d);
    const glm::dvec3 want = (P - kC) + d * R;
    EXPECT_NEAR(glm::length(c.direction - want), 0.0, 1e-15) << d;
    EXPECT_NEAR(glm::length(c.hit - (P + d * R)), 0.0, 1e-15);
  }
  EXPECT_EQ(correct_offset(kC, R, kC, 0.0).direction, R) << "zero vector falls back to R";
}

// P outside the proxy starts from its nearest point on it: the result equals
// that of the point on the face, so nothing jumps as P crosses it.
TEST(Correction, OutsideProxyClampsOntoIt) {
  glm::dvec3 R = glm::normalize(glm::dvec3(0.2, 0.3, 1));
  Corrected out = correct_box({5, 1, 0}, R, kC, kBmin, kBmax), face = correct_box({1.5, 1, 0}, R, kC, kBmin, kBmax);
  EXPECT_EQ(out.direction, face.direction);
  Corrected s_out = correct_sphere({0, 0, 10}, R, {0, 0, 0}, 1.0), s_on = correct_sphere({0, 0, 1}, R, {0, 0, 0}, 1.0);
  EXPECT_NEAR(angle(s_out.direction, s_on.direction), 0.0, 1e-15);
}

TEST(Correction, POnFaceEdgeAndCorner) {
  const glm::dvec3 points[] = {{1.5, 1.0, 0.3}, {1.5, 2.6, 0.3}, {1.5, 2.6, 2.0}, {-1.5, 0.0, -2.0}};  // face, edge, corners
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> s(-1, 1);
  cube::Chain dist = box_distance_cube(64, kBmin, kBmax, kC);
  for (const glm::dvec3& P : points)
    for (int k = 0; k < 200; ++k) {
      const glm::dvec3 R = glm::normalize(glm::dvec3(s(rng), s(rng), s(rng)));
      SCOPED_TRACE(k);
      Corrected on = correct_box(P, R, kC, kBmin, kBmax);
      ASSERT_TRUE(finite(on));
      // Just outside (1e-7 along each outward axis) and just inside agree.
      glm::dvec3 outward(0.0);  // along the axes whose bound P lies on
      for (int a = 0; a < 3; ++a) outward[a] = P[a] == kBmax[a] ? 1.0 : P[a] == kBmin[a] ? -1.0 : 0.0;
      Corrected outside = correct_box(P + 1e-7 * outward, R, kC, kBmin, kBmax);
      Corrected inside = correct_box(P - 1e-7 * outward, R, kC, kBmin, kBmax);
      EXPECT_EQ(outside.direction, on.direction) << "a point just outside counts as on the face";
      EXPECT_LT(angle(inside.direction, on.direction), 1e-4);
      for (int a = 0; a < 3; ++a) EXPECT_TRUE(on.hit[a] >= kBmin[a] - 1e-12 && on.hit[a] <= kBmax[a] + 1e-12);
      ASSERT_TRUE(finite(correct_depth(P, R, bathroom(&dist), 4)));
      ASSERT_TRUE(finite(correct_sphere(P, R, kC, 2.5)));
    }
}

TEST(Correction, HugeProxiesTendToUncorrected) {
  glm::dvec3 R = glm::normalize(glm::dvec3(1, 2, -2));
  EXPECT_NEAR(angle(correct_sphere({1, 1, 1}, R, {0, 0, 0}, 1e20).direction, R), 0.0, 1e-12);
  EXPECT_NEAR(angle(correct_sphere({1, 1, 1}, R, {0, 0, 0}, 3e38).direction, R), 0.0, 1e-12);
  EXPECT_NEAR(angle(correct_box({1, 1, 1}, R, {0, 0, 0}, glm::dvec3(-1e20), glm::dvec3(1e20)).direction, R), 0.0, 1e-12);
  Corrected huge = correct_box({1, 1, 1}, R, {0, 0, 0}, glm::dvec3(-1e37), glm::dvec3(1e37));
  EXPECT_TRUE(finite(huge));
  EXPECT_NEAR(angle(huge.direction, R), 0.0, 1e-12);
}

TEST(Correction, ZeroRayComponentsAndZeroThickness) {
  // R = (0, 0, -1): the x and y slabs must not divide 0 by 0.
  glm::dvec3 r = correct_box({0.5, 0.5, 0.5}, {0, 0, -1}, {0, 0, 0}, {-1, -1, -1}, {1, 1, 1}).direction;
  EXPECT_EQ(r, glm::dvec3(0.5, 0.5, -1.0));
  r = correct_box({0.5, 0.5, 0.5}, {-0.0, 0.0, 1}, {0, 0, 0}, {-1, -1, -1}, {1, 1, 1}).direction;
  EXPECT_EQ(r, glm::dvec3(0.5, 0.5, 1.0));
  EXPECT_EQ(correct_box({0.5, 0.5, 0.5}, {-0.0, -0.0, 1}, {0, 0, 0}, {-1, -1, -1}, {1, 1, 1}).direction,
            correct_box({0.5, 0.5, 0.5}, {0.0, 0.0, 1}, {0, 0, 0}, {-1, -1, -1}, {1, 1, 1}).direction)
      << "+0 and -0 alike";
  // Flat box (y thickness 0), P on it, ray leaving upward: hits at t = 0.
  Corrected flat = correct_box({0.2, 1.0, 0.3}, glm::normalize(glm::dvec3(0, 1, 1)), {0, 1, 0}, {-1, 1, -1}, {1, 1, 1});
  EXPECT_TRUE(finite(flat));
  EXPECT_NEAR(flat.direction.y, 0.0, 1e-15);
  EXPECT_EQ(flat.t, 0.0);
  // P off the flat box is clamped onto it.
  Corrected off = correct_box({0.2, 1.7, 0.3}, glm::normalize(glm::dvec3(0, -1, 1)), {0, 1, 0}, {-1, 1, -1}, {1, 1, 1});
  EXPECT_TRUE(finite(off));
  EXPECT_EQ(off.t, 0.0);
  // Flat in every axis, C on it, P == C: zero vector, falls back to R.
  EXPECT_EQ(correct_box({0, 0, 0}, {0, 0, 1}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}).direction, glm::dvec3(0, 0, 1));
  // P on a face, ray leaving through it.
  r = correct_box({1, 0, 0}, {1, 0, 0}, {0, 0, 0}, {-1, -1, -1}, {1, 1, 1}).direction;
  EXPECT_EQ(r, glm::dvec3(1, 0, 0));
}

TEST(Correction, TinySphereStaysFinite) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> s(-1, 1);
  for (int k = 0; k < 500; ++k) {
    const glm::dvec3 R = glm::normalize(glm::dvec3(s(rng), s(rng), s(rng)));
    const glm::dvec3 P = kC + glm::dvec3(s(rng), s(rng), s(rng)) * (k % 2 ? 1e-7 : 1.0);
    Corrected c = correct_sphere(P, R, kC, 1e-6);
    ASSERT_TRUE(finite(c));
    EXPECT_NEAR(glm::length(c.hit - kC), 1e-6, 1e-12) << "the hit is on the sphere";
    const double ratio = hit_ratio(c, kC);
    EXPECT_TRUE(std::isfinite(ratio) && ratio >= 0.0);
  }
}

// A sweep of P across a face (and out through it) gives a continuous R':
// neighbouring samples 1e-4 apart never jump by more than a small angle.
TEST(Correction, SweepAcrossAFaceIsContinuous) {
  const glm::dvec3 R = glm::normalize(glm::dvec3(0.6, -0.3, 0.5));
  cube::Chain dist = box_distance_cube(64, kBmin, kBmax, kC);
  struct Kind {
    const char* name;
    std::function<glm::dvec3(const glm::dvec3&)> fn;
  };
  const Kind kinds[] = {
      {"box", [&](const glm::dvec3& P) { return correct_box(P, R, kC, kBmin, kBmax).direction; }},
      {"sphere", [&](const glm::dvec3& P) { return correct_sphere(P, R, kC, 1.4).direction; }},
      {"depth", [&](const glm::dvec3& P) { return correct_depth(P, R, bathroom(&dist), 4).direction; }},
  };
  for (const Kind& k : kinds) {
    double worst = 0;
    glm::dvec3 prev = k.fn({1.3, 1.0, 0.2});
    for (int i = 1; i <= 4000; ++i) {  // x from 1.3 to 1.7 across the x = 1.5 face
      const glm::dvec3 cur = k.fn({1.3 + 1e-4 * i, 1.0, 0.2});
      ASSERT_TRUE(finite(cur));
      worst = std::max(worst, angle(prev, cur));
      prev = cur;
    }
    EXPECT_LT(worst, 1e-3) << k.name;
    std::printf("sweep across a face, %s: worst jump between neighbours %.3g rad\n", k.name, worst);
  }
}

TEST(Correction, DepthWithZeroStepsIsBox) {
  cube::Chain dist = box_distance_cube(32, kBmin, kBmax, kC);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1), s(-1, 1);
  for (int k = 0; k < 500; ++k) {
    const glm::dvec3 P = kBmin + (kBmax - kBmin) * glm::dvec3(u(rng), u(rng), u(rng)) * 1.2 - 0.1;
    const glm::dvec3 R = glm::normalize(glm::dvec3(s(rng), s(rng), s(rng)));
    Corrected d = correct_depth(P, R, bathroom(&dist), 0), b = correct_box(P, R, kC, kBmin, kBmax);
    EXPECT_EQ(d.direction, b.direction);
    EXPECT_EQ(d.hit, b.hit);
  }
}

// On the distance cube of the box itself, refining cannot leave the walls:
// depth converges to the box result (up to the cube's texel resolution).
TEST(Correction, DepthOnABoxCubeConvergesToBox) {
  cube::Chain dist = box_distance_cube(128, kBmin, kBmax, kC);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.1, 0.9), s(-1, 1);
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    const glm::dvec3 P = kBmin + (kBmax - kBmin) * glm::dvec3(u(rng), u(rng), u(rng));
    const glm::dvec3 R = glm::normalize(glm::dvec3(s(rng), s(rng), s(rng)));
    Corrected d = correct_depth(P, R, bathroom(&dist), 8), b = correct_box(P, R, kC, kBmin, kBmax);
    ASSERT_TRUE(finite(d));
    worst = std::max(worst, angle(d.direction, b.direction));
  }
  // A 128-texel face spans about 0.012 rad per texel at its centre.
  EXPECT_LT(worst, 4e-3) << "within a fraction of a texel of the 128-texel face";
  std::printf("depth(8) on the box's own distance cube: worst angle to box %.3g rad\n", worst);
}

// An object inside the room (a wall at x = 0.5 in front of the real one):
// depth finds it, box does not.
TEST(Correction, DepthFindsACloserSurface) {
  const glm::dvec3 inner_max(0.5, 2.6, 2);
  cube::Chain dist = box_distance_cube(128, kBmin, inner_max, kC);
  const glm::dvec3 P(-0.5, 1.0, 0.0), R = glm::normalize(glm::dvec3(1, 0.1, 0.2));
  const glm::dvec3 truth = P + ((0.5 - P.x) / R.x) * R;  // where the ray meets x = 0.5
  Corrected d = correct_depth(P, R, bathroom(&dist), 8), b = correct_box(P, R, kC, kBmin, kBmax);
  EXPECT_LT(angle(d.direction, truth - kC), 0.25 * angle(b.direction, truth - kC));
  std::printf("closer surface: depth(8) %.3g rad, box %.3g rad from the true hit\n", angle(d.direction, truth - kC),
              angle(b.direction, truth - kC));
}

TEST(Correction, InfiniteDistanceGivesR) {
  cube::Chain dist = box_distance_cube(16, kBmin, kBmax, kC);
  for (auto& texel : dist.levels[0].faces[cube::pos_y]) texel.r = 0.0f;  // a skylight: nothing up there
  // Far from any face edge, straight up: the lookup is R.
  const glm::dvec3 R = glm::normalize(glm::dvec3(0.05, 1, 0.02));
  for (int steps : {0, 4}) {
    Corrected c = correct_depth({0.2, 1.0, 0.1}, R, bathroom(&dist), steps);
    EXPECT_TRUE(c.at_infinity);
    EXPECT_EQ(c.direction, R);
    EXPECT_EQ(hit_ratio(c, kC), 1.0);
  }
  Corrected side = correct_depth({0.2, 1.0, 0.1}, {1, 0, 0}, bathroom(&dist), 4);
  EXPECT_FALSE(side.at_infinity);
}

TEST(Correction, DistanceBlurLevel) {
  EXPECT_DOUBLE_EQ(distance_blur_level(0.5, 9, 1.0), 4.0) << "a hit as far from P as from C: gloss alone";
  EXPECT_DOUBLE_EQ(distance_blur_level(0.5, 9, 0.5), (1.0 - 0.7) * 8) << "half as far: g' = g + 0.2";
  EXPECT_DOUBLE_EQ(distance_blur_level(0.5, 9, 0.0), 0.0) << "contact: sharp";
  EXPECT_DOUBLE_EQ(distance_blur_level(0.5, 9, 1e30), 8.0) << "clamped to the last level";
  EXPECT_DOUBLE_EQ(distance_blur_level(0.5, 1, 0.3), 0.0);
  Corrected at_c;
  at_c.hit = kC;
  at_c.t = 3;
  EXPECT_EQ(hit_ratio(at_c, kC), 1.0) << "|X - C| < 1e-6";
}

TEST(Reference, SpecularIsGatedByNDotL) {
  for (auto model : {SpecularModel::phong, SpecularModel::blinn}) {
    MaterialValues m;
    m.power = 0;  // the lobe is 1 everywhere: only the gate can remove it
    Scene s;
    s.eye = {0, 0, 5};
    Features f = lit({Term::specular});
    f.model = model;
    s.lights = {{{0.3, 0, 2}, {0, 0, 0}, {1, 1, 1}}};
    EXPECT_NEAR(shade(f, m, s, at_origin_facing_z()).x, 1.0, 1e-12);
    s.lights[0].position = {1, 0, -1e-9};  // just behind
    EXPECT_EQ(shade(f, m, s, at_origin_facing_z()), glm::dvec3(0.0)) << specular_model_name(model);
    s.lights[0].position = {1, 0, 0};  // N.L = 0 exactly
    EXPECT_EQ(shade(f, m, s, at_origin_facing_z()), glm::dvec3(0.0)) << specular_model_name(model);
  }
}

// Every correction kind and blur stays finite for the stability cases.
TEST(Reference, CorrectedShadingStaysFinite) {
  cube::Chain env = cube::make_test_pattern(8, 4);
  cube::Chain dist = box_distance_cube(16, kBmin, kBmax, kC);
  for (auto& texel : dist.levels[0].faces[cube::pos_y]) texel.r = 0.0f;
  MaterialValues m;
  m.reflectance = 0.5;
  m.gloss = 0.4;
  std::vector<ProbeValues> probes(6, bathroom(&dist));
  probes[1].box_min = probes[1].box_max = kC;        // zero-size box
  probes[2].box_min = glm::dvec3(-1e30), probes[2].box_max = glm::dvec3(1e30), probes[2].radius = 1e30;
  probes[3].radius = 1e-6;
  probes[4].offset_distance = 0;
  probes[5].box_max.y = probes[5].box_min.y;          // zero thickness
  std::vector<Features> variants;
  for (auto kind : {CorrectionKind::offset, CorrectionKind::sphere, CorrectionKind::box, CorrectionKind::depth})
    for (bool blur : {false, true}) {
      Features f = lit({Term::diffuse});
      f.reflection = ReflectionMode::blurred;
      f.correction = kind;
      f.depth_steps = kind == CorrectionKind::depth ? 4 : 0;
      f.distance_blur = blur && kind != CorrectionKind::offset;
      variants.push_back(f);
    }
  for (const ProbeValues& probe : probes)
    for (const Features& f : variants)
      for (const glm::dvec3& P : {kC, kBmin, kBmax, glm::dvec3(1.5, 1, 0), glm::dvec3(9, 9, 9)}) {
        Scene s;
        s.environment = &env;
        s.probe = probe;
        s.eye = P + glm::dvec3(0, 0, 1);
        s.lights = {{{0, 3, 0}, {1, 1, 1}, {1, 1, 1}}};
        for (const glm::dvec3& n : {glm::dvec3(0, 0, 1), glm::dvec3(0, 1, 0), glm::dvec3(-0.0, 0.0, -1)})
          EXPECT_TRUE(finite(shade(f, m, s, {P, n, {0, 0}}))) << f.name();
      }
}

// The box room gives exact ground truth (docs/method.md §3): capture a textured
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
    glm::dvec3 corrected(cube::sample_bilinear(env.levels[0], correct_box(P, R, C, bmin, bmax).direction));
    glm::dvec3 plain(cube::sample_bilinear(env.levels[0], R));
    worst_corrected = std::max(worst_corrected, glm::length(corrected - truth));
    mean_plain += glm::length(plain - truth) / samples;
  }
  EXPECT_LT(worst_corrected, 0.03) << "agrees up to texel resolution";
  EXPECT_GT(mean_plain, 0.1) << "the uncorrected lookup is visibly wrong";
  std::printf("box room: worst corrected error %.4f, mean uncorrected error %.4f\n", worst_corrected, mean_plain);
}
