// glint_truth: the Embree ray tracer against boxes with known answers and a
// brute-force reference, and integrate_lobe against analytic lobe means and
// its own stated standard error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "glint/truth/brute_force.hpp"
#include "glint/truth/parallel.hpp"
#include "glint/truth/raytracer.hpp"

namespace {

using glint::truth::Hit;
using glint::truth::integrate_lobe;
using glint::truth::LobeEstimate;
using glint::truth::RayTracer;
using glint::truth::TriangleMesh;

// One wall of the box [0,1]^3 as its own mesh, tessellated into cells×cells
// quads, normal pointing into the box, uv = the wall's two other coordinates
// in x, y, z order. Mesh ids: 10 + (0 -X, 1 +X, 2 -Y, 3 +Y, 4 -Z, 5 +Z).
TriangleMesh box_wall(int axis, bool positive, int cells) {
  TriangleMesh m;
  m.id = uint32_t(10 + 2 * axis + (positive ? 1 : 0));
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  const int ua = std::min(a, b), ub = std::max(a, b);
  glm::vec3 inward(0.0f);
  inward[axis] = positive ? -1.0f : 1.0f;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      glm::vec3 p(0.0f);
      p[axis] = positive ? 1.0f : 0.0f;
      p[ua] = float(i) / float(cells);
      p[ub] = float(j) / float(cells);
      m.positions.push_back(p);
      m.normals.push_back(inward);
      m.uvs.emplace_back(p[ua], p[ub]);
    }
  auto at = [&](int i, int j) { return uint32_t(j * (cells + 1) + i); };
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      uint32_t q[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      // Wind so that the face normal agrees with the inward vertex normal.
      glm::vec3 n = glm::cross(m.positions[q[1]] - m.positions[q[0]], m.positions[q[2]] - m.positions[q[0]]);
      if (glm::dot(n, inward) < 0.0f) std::swap(q[1], q[3]);
      m.indices.insert(m.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    }
  return m;
}

std::vector<TriangleMesh> unit_box(int cells) {
  std::vector<TriangleMesh> walls;
  for (int axis = 0; axis < 3; ++axis)
    for (bool positive : {false, true}) walls.push_back(box_wall(axis, positive, cells));
  return walls;
}

glm::dvec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  for (;;) {
    glm::dvec3 v(g(rng), g(rng), g(rng));
    double len = glm::length(v);
    if (len > 1e-6) return v / len;
  }
}

TEST(RayTracer, RayIntoTheBoxHitsTheRightWall) {
  RayTracer tracer(unit_box(1));
  EXPECT_EQ(tracer.triangle_count(), 12u);
  EXPECT_EQ(tracer.skipped_triangle_count(), 0u);

  // From inside towards +X: the +X wall at t = 0.5, normal −X, uv = (y, z).
  auto hit = tracer.trace({0.5, 0.25, 0.75}, {1.0, 0.0, 0.0}, 0.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->mesh_id, 11u);
  EXPECT_NEAR(hit->t, 0.5, 1e-12);
  EXPECT_NEAR(glm::length(hit->position - glm::dvec3(1.0, 0.25, 0.75)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(hit->normal - glm::dvec3(-1.0, 0.0, 0.0)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(hit->face_normal - glm::dvec3(-1.0, 0.0, 0.0)), 0.0, 1e-12);
  EXPECT_NEAR(hit->uv.x, 0.25, 1e-7);
  EXPECT_NEAR(hit->uv.y, 0.75, 1e-7);

  // From outside, a non-unit direction: the −X wall at t = 1 (in unit lengths).
  hit = tracer.trace({-1.0, 0.3, 0.6}, {4.0, 0.0, 0.0}, 0.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->mesh_id, 10u);
  EXPECT_NEAR(hit->t, 1.0, 1e-12);
  EXPECT_NEAR(hit->uv.x, 0.3, 1e-7);
  EXPECT_NEAR(hit->uv.y, 0.6, 1e-7);
  EXPECT_NEAR(glm::length(hit->normal - glm::dvec3(1.0, 0.0, 0.0)), 0.0, 1e-12);

  // An oblique ray up to the ceiling (+Y, id 13, uv = (x, z)).
  const glm::dvec3 o(0.2, 0.1, 0.3), d = glm::normalize(glm::dvec3(0.3, 0.8, 0.4));
  hit = tracer.trace(o, d, 0.0);
  ASSERT_TRUE(hit);
  const double t = 0.9 / d.y;
  EXPECT_EQ(hit->mesh_id, 13u);
  EXPECT_NEAR(hit->t, t, 1e-12);
  EXPECT_NEAR(hit->uv.x, o.x + t * d.x, 1e-7);
  EXPECT_NEAR(hit->uv.y, o.z + t * d.z, 1e-7);

  // Away from the box: a miss.
  EXPECT_FALSE(tracer.trace({-1.0, 0.5, 0.5}, {-1.0, 0.0, 0.0}, 0.0));
}

TEST(RayTracer, ClosedBoxDoesNotLeakAtEdgesOrCorners) {
  RayTracer tracer(unit_box(3));
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> inside(1e-3, 1.0 - 1e-3);
  int misses = 0;
  double worst_off_surface = 0.0;
  auto check = [&](const glm::dvec3& o, const glm::dvec3& d) {
    auto hit = tracer.trace(o, d, 0.0);
    if (!hit) {
      ++misses;
      return;
    }
    // Distance of the hit from the box surface.
    const glm::dvec3 p = hit->position;
    double to_face = std::min({std::abs(p.x), std::abs(p.x - 1), std::abs(p.y), std::abs(p.y - 1), std::abs(p.z),
                               std::abs(p.z - 1)});
    double outside = glm::length(p - glm::clamp(p, glm::dvec3(0.0), glm::dvec3(1.0)));
    worst_off_surface = std::max({worst_off_surface, to_face, outside});
  };
  for (int i = 0; i < 100000; ++i) check({inside(rng), inside(rng), inside(rng)}, random_unit(rng));
  // Aimed exactly at the 8 corners, the 12 edge midpoints and the interior
  // edges and vertices of the 3×3 tessellation, from off-centre origins.
  for (const glm::dvec3 o : {glm::dvec3(0.5), glm::dvec3(0.31, 0.62, 0.47), glm::dvec3(0.9, 0.1, 0.2)})
    for (int x = 0; x <= 6; ++x)
      for (int y = 0; y <= 6; ++y)
        for (int z = 0; z <= 6; ++z) {
          glm::dvec3 target(x / 6.0, y / 6.0, z / 6.0);
          bool on_surface = x == 0 || x == 6 || y == 0 || y == 6 || z == 0 || z == 6;
          if (on_surface) check(o, target - o);
        }
  // Axis directions with ±0 components.
  for (double s : {1.0, -1.0})
    for (int axis = 0; axis < 3; ++axis) {
      glm::dvec3 d(-0.0);
      d[axis] = s;
      check({0.5, 0.5, 0.5}, d);
      check({1.0 / 3.0, 2.0 / 3.0, 1.0 / 3.0}, d);  // along interior tessellation edges
    }
  std::printf("leak test: %d misses, worst hit distance from the surface %.3g\n", misses, worst_off_surface);
  EXPECT_EQ(misses, 0);
  EXPECT_LT(worst_off_surface, 1e-6);
}

TEST(RayTracer, AgreesWithBruteForce) {
  // The box plus a free-floating tilted triangle inside it.
  std::vector<TriangleMesh> meshes = unit_box(2);
  TriangleMesh tri;
  tri.id = 99;
  tri.positions = {{0.2f, 0.2f, 0.3f}, {0.8f, 0.3f, 0.5f}, {0.4f, 0.9f, 0.7f}};
  tri.indices = {0, 1, 2};
  meshes.push_back(tri);
  RayTracer tracer(meshes);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> inside(0.05, 0.95);
  double worst_t = 0.0;
  int id_mismatch = 0, compared = 0;
  for (int i = 0; i < 3000; ++i) {
    glm::dvec3 o(inside(rng), inside(rng), inside(rng)), d = random_unit(rng);
    auto a = tracer.trace(o, d, 1e-6);
    auto b = glint::truth::trace_brute_force(meshes, o, d, 1e-6);
    ASSERT_EQ(bool(a), bool(b));
    if (!a) continue;
    ++compared;
    worst_t = std::max(worst_t, std::abs(a->t - b->t));
    if (a->mesh_id != b->mesh_id) ++id_mismatch;
  }
  std::printf("embree vs brute force: %d rays, worst |dt| %.3g, %d mesh id mismatches\n", compared, worst_t,
              id_mismatch);
  EXPECT_EQ(compared, 3000);
  EXPECT_LT(worst_t, 1e-9);  // both re-solve the same triangle in double
  EXPECT_LE(id_mismatch, 1);   // only a ray through an edge could disagree
}

TEST(RayTracer, TMinExcludesSelfHits) {
  RayTracer tracer(unit_box(1));
  // A ray leaving the +X wall from a point on it: with t_min > 0 it does not
  // hit the wall it starts on, and finds the one it is aimed at.
  const glm::dvec3 on_wall(1.0, 0.4, 0.6);
  auto hit = tracer.trace(on_wall, glm::normalize(glm::dvec3(-1.0, 0.3, 0.1)), 1e-4);
  ASSERT_TRUE(hit);
  EXPECT_NE(hit->mesh_id, 11u);
  EXPECT_GT(hit->t, 1e-4);
  hit = tracer.trace(on_wall, {-1.0, 0.0, 0.0}, 1e-4);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->mesh_id, 10u);
  EXPECT_NEAR(hit->t, 1.0, 1e-12);
  // t_min past the nearest wall skips it; the ray then leaves the box.
  EXPECT_FALSE(tracer.trace({0.5, 0.5, 0.5}, {1.0, 0.0, 0.0}, 0.6));
  hit = tracer.trace({0.5, 0.5, 0.5}, {1.0, 0.0, 0.0}, 0.4999);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->mesh_id, 11u);
}

TEST(RayTracer, DegenerateInputIsDefined) {
  // No meshes at all, and meshes with nothing usable: every ray misses.
  EXPECT_FALSE(RayTracer(std::vector<TriangleMesh>{}).trace({0, 0, 0}, {0, 0, 1}, 0.0));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  TriangleMesh junk;
  junk.id = 1;
  junk.positions = {{0, 0, 1}, {1, 0, 1}, {nan, 1, 1}, {2, 0, 1}, {0, 1, 1}};
  junk.indices = {0, 1, 2,   // a NaN vertex
                  0, 1, 3,   // collinear: zero area
                  0, 0, 4};  // repeated vertex: zero area
  TriangleMesh empty;
  empty.id = 2;
  RayTracer nothing({junk, empty});
  EXPECT_EQ(nothing.triangle_count(), 0u);
  EXPECT_EQ(nothing.skipped_triangle_count(), 3u);
  EXPECT_FALSE(nothing.trace({0.2, 0.2, 0.0}, {0, 0, 1}, 0.0));

  // Junk beside a good triangle: the good one still works and keeps its index.
  TriangleMesh good = junk;
  good.id = 3;
  good.positions.push_back({0.0f, 4.0f, 1.0f});
  good.indices.insert(good.indices.end(), {0, 3, 5});
  RayTracer some({empty, good});
  EXPECT_EQ(some.triangle_count(), 1u);
  auto hit = some.trace({0.2, 0.2, 0.0}, {0, 0, 1}, 0.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->mesh_id, 3u);
  EXPECT_EQ(hit->triangle, 3u);
  EXPECT_NEAR(hit->t, 1.0, 1e-12);
  // No normals given: the face normal, (p1 − p0) × (p2 − p0) = +Z here.
  EXPECT_NEAR(glm::length(hit->normal - glm::dvec3(0, 0, 1)), 0.0, 1e-12);

  // Zero, NaN and infinite directions or origins miss instead of failing.
  EXPECT_FALSE(some.trace({0.2, 0.2, 0.0}, {0, 0, 0}, 0.0));
  EXPECT_FALSE(some.trace({0.2, 0.2, 0.0}, {0, 0, std::nan("")}, 0.0));
  EXPECT_FALSE(some.trace({0.2, std::numeric_limits<double>::infinity(), 0.0}, {0, 0, 1}, 0.0));
}

TEST(RayTracer, ZeroInterpolatedNormalFallsBackToTheFaceNormal) {
  TriangleMesh m;
  m.positions = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  m.normals = {{0, 0, 1}, {0, 0, -1}, {0, 0, 0}};  // they cancel at the centroid
  m.indices = {0, 1, 2};
  RayTracer tracer({m});
  auto hit = tracer.trace({1.0 / 3.0, 1.0 / 3.0, 0.0}, {0, 0, 1}, 0.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(glm::length(hit->normal - glm::dvec3(0, 0, 1)), 0.0, 1e-12);
  // Off the centroid the interpolated normal is used, normalised.
  hit = tracer.trace({0.1, 0.1, 0.0}, {0, 0, 1}, 0.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(glm::length(hit->normal), 1.0, 1e-12);
  EXPECT_NEAR(hit->normal.z, 1.0, 1e-12);  // 0.8·(+Z) + 0.1·(−Z) + 0.1·0
}

TEST(RayTracer, MalformedInputThrowsWithAClearMessage) {
  TriangleMesh m;
  m.id = 7;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.indices = {0, 1, 3};
  try {
    RayTracer tracer({m});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("id 7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("past the 3 positions"), std::string::npos) << e.what();
  }
  m.indices = {0, 1};
  EXPECT_THROW(RayTracer({m}), std::invalid_argument);
  m.indices = {0, 1, 2};
  m.normals = {{0, 0, 1}};
  EXPECT_THROW(RayTracer({m}), std::invalid_argument);
}

// --- integrate_lobe -----------------------------------------------------------

TEST(IntegrateLobe, ConstantRadianceIsExact) {
  const glm::dvec3 c(0.2, 0.5, 0.9);
  for (double n : {0.0, 1.0, 64.0, 1e6}) {
    LobeEstimate e = integrate_lobe(glm::dvec3(0.3, 0.9, -0.2), glm::dvec3(0.0, 1.0, 0.2), n, 2000, 3,
                                    [&](const glm::dvec3&) { return c; });
    EXPECT_GT(e.accepted, 0);
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_NEAR(e.mean[ch], c[ch], 1e-14) << "n " << n;
      EXPECT_LE(e.standard_error[ch], 1e-14) << "n " << n;
    }
  }
}

TEST(IntegrateLobe, MatchesTheAnalyticLobeMean) {
  // With normal = R nothing is rejected, and the lobe mean of ω is
  // E[cos θ] R = (n+1)/(n+2) R (cos θ has density (n+1) c^n on [0, 1]).
  // Radiance (ω.y, ω.x, ω.z) checks that mean per channel. The axis R's
  // exercise the basis at its special cases (±Z for Duff's, ±Y for the room).
  std::vector<glm::dvec3> axes = {{0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0},
                                  glm::normalize(glm::dvec3(0.3, -0.5, 0.8))};
  double worst = 0.0;
  for (const glm::dvec3& R : axes)
    for (double n : {0.0, 1.0, 10.0, 200.0}) {
      double worst_len = 0.0, worst_dot = 1.0;
      LobeEstimate e = integrate_lobe(R, R, n, 20000, 11, [&](const glm::dvec3& w) {
        worst_len = std::max(worst_len, std::abs(glm::length(w) - 1.0));
        worst_dot = std::min(worst_dot, glm::dot(w, R));
        return glm::dvec3(w.y, w.x, w.z);
      });
      EXPECT_EQ(e.accepted, 20000);
      EXPECT_LT(worst_len, 1e-12);
      EXPECT_GE(worst_dot, 0.0);
      const glm::dvec3 expect = (n + 1.0) / (n + 2.0) * glm::dvec3(R.y, R.x, R.z);
      for (int ch = 0; ch < 3; ++ch) {
        double err = std::abs(e.mean[ch] - expect[ch]);
        // A channel whose value is constant over the lobe (R = ±Y, n = 0 is
        // not one) can have a zero error; guard the ratio.
        double se = std::max(e.standard_error[ch], 1e-15);
        worst = std::max(worst, err / se);
        EXPECT_LE(err, 4.0 * se + 1e-14) << "R " << R.x << "," << R.y << "," << R.z << " n " << n << " ch " << ch;
      }
    }
  std::printf("analytic lobe mean: worst error %.2f standard errors\n", worst);
}

// ∫ w(ω) ω.y dω / ∫ w(ω) dω for the restricted lobe, by a midpoint rule in
// (cos θ, φ) about R: the independent check of the rejection step.
double quadrature_restricted_mean_y(const glm::dvec3& R, const glm::dvec3& N, double n) {
  glm::dvec3 t = glm::normalize(glm::cross(std::abs(R.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0), R));
  glm::dvec3 b = glm::cross(R, t);
  const int nc = 1500, np = 3000;
  double num = 0.0, den = 0.0;
  for (int i = 0; i < nc; ++i) {
    // Substitute c = s^(1/(n+1)) so the cells follow the lobe's own mass.
    double s = (i + 0.5) / nc;
    double c = std::pow(s, 1.0 / (n + 1.0));
    double sn = std::sqrt(std::max(0.0, 1.0 - c * c));
    for (int j = 0; j < np; ++j) {
      double phi = 2.0 * std::numbers::pi * (j + 0.5) / np;
      glm::dvec3 w = sn * std::cos(phi) * t + sn * std::sin(phi) * b + c * R;
      if (glm::dot(w, N) <= 0.0) continue;
      num += w.y;
      den += 1.0;
    }
  }
  return num / den;
}

TEST(IntegrateLobe, RestrictedLobeMatchesQuadrature) {
  const glm::dvec3 N(0.0, 1.0, 0.0);
  double worst = 0.0;
  for (double tilt_deg : {50.0, 80.0})
    for (double n : {0.0, 8.0}) {
      double tilt = tilt_deg * std::numbers::pi / 180.0;
      glm::dvec3 R(std::sin(tilt), std::cos(tilt), 0.0);
      LobeEstimate e =
          integrate_lobe(R, N, n, 100000, 21, [](const glm::dvec3& w) { return glm::dvec3(w.y, 0.0, 0.0); });
      EXPECT_LT(e.accepted, e.samples);  // some were rejected
      double expect = quadrature_restricted_mean_y(R, N, n);
      double ratio = std::abs(e.mean.x - expect) / e.standard_error.x;
      worst = std::max(worst, ratio);
      EXPECT_LE(ratio, 4.0) << "tilt " << tilt_deg << " n " << n << ": " << e.mean.x << " vs " << expect;
    }
  std::printf("restricted lobe vs quadrature: worst error %.2f standard errors\n", worst);
}

TEST(IntegrateLobe, StandardErrorMatchesTheSpreadOverSeeds) {
  const glm::dvec3 R = glm::normalize(glm::dvec3(0.6, 0.7, -0.3)), N(0.0, 1.0, 0.0);
  auto radiance = [](const glm::dvec3& w) { return glm::dvec3(w.y, w.x * w.x, std::exp(2.0 * w.z)); };
  for (double n : {2.0, 40.0}) {
    const int seeds = 20;
    std::vector<glm::dvec3> means;
    glm::dvec3 stated2(0.0);
    for (int s = 0; s < seeds; ++s) {
      LobeEstimate e = integrate_lobe(R, N, n, 4000, uint64_t(1000 + s), radiance);
      means.push_back(e.mean);
      stated2 += e.standard_error * e.standard_error;
    }
    glm::dvec3 avg(0.0);
    for (auto& m : means) avg += m / double(seeds);
    glm::dvec3 spread2(0.0);
    for (auto& m : means) spread2 += (m - avg) * (m - avg) / double(seeds - 1);
    for (int ch = 0; ch < 3; ++ch) {
      double observed = std::sqrt(spread2[ch]), stated = std::sqrt(stated2[ch] / seeds);
      double ratio = observed / stated;
      std::printf("n %g channel %d: observed spread %.3g, stated standard error %.3g, ratio %.3f\n", n, ch, observed,
                  stated, ratio);
      EXPECT_GT(ratio, 1.0 / 1.5);
      EXPECT_LT(ratio, 1.5);
    }
  }
}

TEST(IntegrateLobe, HugeExponentIsTheMirror) {
  const glm::dvec3 R = glm::normalize(glm::dvec3(-0.2, 0.5, 0.7)), N(0.0, 0.0, 1.0);
  auto radiance = [](const glm::dvec3& w) { return glm::dvec3(w.x, w.y + 1.0, std::sin(3.0 * w.z)); };
  const glm::dvec3 mirror = radiance(R);
  LobeEstimate e = integrate_lobe(R, N, 1e6, 1000, 4, radiance);
  EXPECT_EQ(e.accepted, 1000);
  // The lobe is ~sqrt(2/n) = 1.4e-3 rad wide and the radiance's gradient is
  // at most 3, so each sample is within ~5e-3 of L(R): the mean is L(R) up to
  // its noise (and a curvature bias of ~1e-5).
  for (int ch = 0; ch < 3; ++ch) {
    double err = std::abs(e.mean[ch] - mirror[ch]);
    std::printf("n 1e6 channel %d: |mean - L(R)| %.3g, standard error %.3g\n", ch, err, e.standard_error[ch]);
    EXPECT_LE(err, 4.0 * e.standard_error[ch] + 2e-5);
    EXPECT_LT(err, 2e-4);
  }
  LobeEstimate inf = integrate_lobe(R, N, std::numeric_limits<double>::infinity(), 1000, 4, radiance);
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(inf.mean[ch], mirror[ch], 1e-14);
  EXPECT_EQ(inf.standard_error, glm::dvec3(0.0));
  EXPECT_EQ(inf.samples, 1);
}

TEST(IntegrateLobe, LobeBelowTheSurfaceGivesTheRadianceAlongR) {
  const glm::dvec3 R(0.0, -1.0, 0.0), N(0.0, 1.0, 0.0);
  auto radiance = [](const glm::dvec3& w) { return glm::dvec3(w.y, 2.0, 3.0); };
  LobeEstimate e = integrate_lobe(R, N, 1e4, 500, 9, radiance);
  EXPECT_EQ(e.accepted, 0);
  EXPECT_EQ(e.samples, 500);
  EXPECT_EQ(e.mean, glm::dvec3(-1.0, 2.0, 3.0));
  EXPECT_EQ(e.standard_error, glm::dvec3(0.0));
}

TEST(IntegrateLobe, InvalidArgumentsThrow) {
  auto one = [](const glm::dvec3&) { return glm::dvec3(1.0); };
  const glm::dvec3 y(0, 1, 0);
  EXPECT_THROW(integrate_lobe(y, y, -1.0, 10, 0, one), std::invalid_argument);
  EXPECT_THROW(integrate_lobe(y, y, std::nan(""), 10, 0, one), std::invalid_argument);
  EXPECT_THROW(integrate_lobe(y, y, 1.0, 0, 0, one), std::invalid_argument);
  EXPECT_THROW(integrate_lobe(glm::dvec3(0.0), y, 1.0, 10, 0, one), std::invalid_argument);
  EXPECT_THROW(integrate_lobe(y, glm::dvec3(0, std::nan(""), 0), 1.0, 10, 0, one), std::invalid_argument);
}

// --- many pixels on several threads ----------------------------------------------

// A small view from inside the box: each pixel traces the eye ray, then the
// blurred reflection at the hit (a lobe of traced rays), as the truth pass does.
std::vector<glm::dvec3> render(const RayTracer& tracer, int threads) {
  const int w = 40, h = 30;
  std::vector<glm::dvec3> image(size_t(w * h), glm::dvec3(-1.0));
  auto shade = [&](const glm::dvec3& o, const glm::dvec3& d) {
    auto hit = tracer.trace(o, d, 1e-6);
    return hit ? glm::dvec3(hit->uv, double(hit->mesh_id)) : glm::dvec3(0.0);
  };
  glint::truth::for_each_pixel(image.size(), threads, [&](size_t i) {
    const glm::dvec3 eye(0.5, 0.5, 0.9);
    glm::dvec3 d = glm::normalize(glm::dvec3((double(i % w) + 0.5) / w - 0.5, (double(i / w) + 0.5) / h - 0.5, -1.0));
    auto hit = tracer.trace(eye, d, 0.0);
    if (!hit) return;
    glm::dvec3 R = glm::reflect(d, hit->normal);
    image[i] = integrate_lobe(R, hit->normal, 30.0, 64, glint::truth::pixel_seed(7, i),
                              [&](const glm::dvec3& wdir) { return shade(hit->position, wdir); })
                   .mean;
  });
  return image;
}

TEST(Parallel, ResultsDoNotDependOnTheThreadCount) {
  RayTracer tracer(unit_box(2));
  std::vector<glm::dvec3> one = render(tracer, 1), two = render(tracer, 2);
  size_t differing = 0, covered = 0;
  for (size_t i = 0; i < one.size(); ++i) {
    if (one[i] != two[i]) ++differing;
    if (one[i].x >= 0.0) ++covered;
  }
  std::printf("1 vs 2 threads: %zu of %zu pixels differ\n", differing, one.size());
  EXPECT_EQ(differing, 0u);
  EXPECT_EQ(covered, one.size());  // every eye ray inside the closed box hits
}

TEST(Parallel, TheLowestFailingPixelIsReported) {
  for (int threads : {1, 2}) {
    try {
      glint::truth::for_each_pixel(200, threads, [](size_t i) {
        if (i == 37 || i == 80 || i == 150) throw std::runtime_error("pixel " + std::to_string(i));
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "pixel 37") << threads << " threads";
    }
  }
  EXPECT_NE(glint::truth::pixel_seed(1, 0), glint::truth::pixel_seed(1, 1));
  EXPECT_NE(glint::truth::pixel_seed(1, 0), glint::truth::pixel_seed(2, 0));
}

}  // namespace
