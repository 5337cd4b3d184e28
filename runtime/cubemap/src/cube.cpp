#include "glint/cubemap/cube.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace glint::cube {

FaceCoord face_coord(const glm::dvec3& d) {
  const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  double sc, tc, ma;
  int face;
  if (ax >= ay && ax >= az) {
    if (ax == 0.0) return {pos_x, 0.5, 0.5};
    face = d.x >= 0 ? pos_x : neg_x;
    sc = d.x >= 0 ? -d.z : d.z;
    tc = -d.y;
    ma = ax;
  } else if (ay >= az) {
    face = d.y >= 0 ? pos_y : neg_y;
    sc = d.x;
    tc = d.y >= 0 ? d.z : -d.z;
    ma = ay;
  } else {
    face = d.z >= 0 ? pos_z : neg_z;
    sc = d.z >= 0 ? d.x : -d.x;
    tc = -d.y;
    ma = az;
  }
  return {face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0)};
}

glm::dvec3 direction(int face, double s, double t) {
  const double sc = 2.0 * s - 1.0, tc = 2.0 * t - 1.0;
  switch (face) {
    case pos_x: return {1.0, -tc, -sc};
    case neg_x: return {-1.0, -tc, sc};
    case pos_y: return {sc, 1.0, tc};
    case neg_y: return {sc, -1.0, -tc};
    case pos_z: return {sc, -tc, 1.0};
    default: return {-sc, -tc, -1.0};
  }
}

glm::dvec3 texel_direction(int face, int size, int i, int j) {
  return direction(face, (i + 0.5) / size, (j + 0.5) / size);
}

static double area_element(double x, double y) { return std::atan2(x * y, std::sqrt(x * x + y * y + 1.0)); }

double texel_solid_angle(int size, int i, int j) {
  const double x0 = 2.0 * i / size - 1.0, x1 = 2.0 * (i + 1) / size - 1.0;
  const double y0 = 2.0 * j / size - 1.0, y1 = 2.0 * (j + 1) / size - 1.0;
  return area_element(x1, y1) - area_element(x0, y1) - area_element(x1, y0) + area_element(x0, y0);
}

std::vector<double> face_solid_angles(int size) {
  const size_t n = size_t(std::max(size, 0)), c = n + 1;
  std::vector<double> corner(c * c), out(n * n);
  for (size_t j = 0; j < c; ++j)
    for (size_t i = 0; i < c; ++i)
      corner[j * c + i] = area_element(2.0 * double(i) / size - 1.0, 2.0 * double(j) / size - 1.0);
  for (size_t j = 0; j < n; ++j)
    for (size_t i = 0; i < n; ++i)
      out[j * n + i] = corner[(j + 1) * c + i + 1] - corner[(j + 1) * c + i] - corner[j * c + i + 1] + corner[j * c + i];
  return out;
}

glm::dvec3 latlong_direction(double u, double v) {
  const double phi = 2.0 * M_PI * (u - 0.5), theta = M_PI * v;
  return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

namespace {
// The zero vector maps to (0.5, 0.5); the length decides it for both halves.
double length_of(const glm::dvec3& d) { return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z); }
double u_of(const glm::dvec3& d) { return std::atan2(d.x, -d.z) / (2.0 * M_PI) + 0.5; }
double v_of(const glm::dvec3& d, double len) { return std::acos(std::clamp(d.y / len, -1.0, 1.0)) / M_PI; }
}  // namespace

double latlong_u(const glm::dvec3& d) { return length_of(d) == 0.0 ? 0.5 : u_of(d); }

double latlong_v(const glm::dvec3& d) {
  const double len = length_of(d);
  return len == 0.0 ? 0.5 : v_of(d, len);
}

void latlong_uv(const glm::dvec3& d, double& u, double& v) {
  const double len = length_of(d);
  if (len == 0.0) {
    u = v = 0.5;
    return;
  }
  u = u_of(d);
  v = v_of(d, len);
}

int max_levels(int size) {
  int n = 1;
  while ((size >> n) > 0) ++n;
  return n;
}

Chain make_chain(int size, int levels) {
  Chain c;
  for (int l = 0; l < levels; ++l) {
    Level lv;
    lv.size = level_size(size, l);
    for (auto& f : lv.faces) f.assign(size_t(lv.size) * size_t(lv.size), glm::vec4(0.0f));
    c.levels.push_back(std::move(lv));
  }
  return c;
}

// Texel (i, j) of `face` with weight w, following the extended plane onto
// the neighbour face when (i, j) lies outside across one edge; beyond a
// corner, the three texels that meet there with w/3 each.
static void add_tap(int n, int face, int i, int j, double w, BilinearTaps& out) {
  const bool out_i = i < 0 || i >= n, out_j = j < 0 || j >= n;
  if (out_i && out_j) {
    const int ci = std::clamp(i, 0, n - 1), cj = std::clamp(j, 0, n - 1);
    add_tap(n, face, ci, cj, w / 3.0, out);
    add_tap(n, face, i, cj, w / 3.0, out);
    add_tap(n, face, ci, j, w / 3.0, out);
    return;
  }
  if (out_i || out_j) {
    FaceCoord fc = face_coord(texel_direction(face, n, i, j));
    face = fc.face;
    i = std::clamp(int(std::floor(fc.s * n)), 0, n - 1);
    j = std::clamp(int(std::floor(fc.t * n)), 0, n - 1);
  }
  out.taps[size_t(out.count++)] = {face, i, j, w};
}

BilinearTaps bilinear_taps(int size, const glm::dvec3& dir) {
  FaceCoord fc = face_coord(dir);
  const double x = fc.s * size - 0.5, y = fc.t * size - 0.5;
  const int i0 = int(std::floor(x)), j0 = int(std::floor(y));
  const double fx = x - i0, fy = y - j0;
  BilinearTaps t;
  add_tap(size, fc.face, i0, j0, (1 - fx) * (1 - fy), t);
  add_tap(size, fc.face, i0 + 1, j0, fx * (1 - fy), t);
  add_tap(size, fc.face, i0, j0 + 1, (1 - fx) * fy, t);
  add_tap(size, fc.face, i0 + 1, j0 + 1, fx * fy, t);
  return t;
}

glm::dvec4 sample_bilinear(const Level& lv, const glm::dvec3& dir) {
  const BilinearTaps t = bilinear_taps(lv.size, dir);
  glm::dvec4 sum(0.0);
  for (int k = 0; k < t.count; ++k) {
    const Tap& tap = t.taps[size_t(k)];
    sum += tap.weight * glm::dvec4(lv.at(tap.face, tap.i, tap.j));
  }
  return sum;
}

LevelBlend trilinear_levels(int levels, double lod) {
  const int last = std::max(levels - 1, 0);
  lod = std::clamp(std::isfinite(lod) ? lod : 0.0, 0.0, double(last));
  const int l0 = int(std::floor(lod));
  return {l0, std::min(l0 + 1, last), lod - l0};
}

glm::dvec4 sample_trilinear(const Chain& chain, double lod, const glm::dvec3& dir) {
  const LevelBlend b = trilinear_levels(chain.level_count(), lod);
  glm::dvec4 a = sample_bilinear(chain.levels[size_t(b.l0)], dir);
  if (b.f == 0.0 || b.l1 == b.l0) return a;
  return (1 - b.f) * a + b.f * sample_bilinear(chain.levels[size_t(b.l1)], dir);
}

glm::dvec4 test_pattern_texel(int face, int level, int level_count, double s, double t, int size) {
  static const glm::dvec3 kFaceColors[6] = {{1.0, 0.25, 0.25}, {0.25, 1.0, 1.0}, {0.25, 1.0, 0.25},
                                            {1.0, 0.25, 1.0},  {0.25, 0.25, 1.0}, {1.0, 1.0, 0.25}};
  glm::dvec3 c = kFaceColors[face] * (0.35 + 0.4 * s + 0.25 * t);
  // Grid lines every 1/8 of the face, one texel wide (at least at level 0).
  const double cells = 8.0;
  const double line = std::max(1.0 / size, 1.0 / 64.0);
  const double gs = s * cells - std::floor(s * cells), gt = t * cells - std::floor(t * cells);
  if (gs < line * cells || gt < line * cells) c *= 0.15;
  // Levels get darker, so a wrong level is visible.
  const double dim = level_count > 1 ? 1.0 - 0.6 * level / (level_count - 1) : 1.0;
  return glm::dvec4(c * dim, 1.0);
}

Chain make_test_pattern(int size, int levels) {
  Chain c = make_chain(size, levels);
  for (int l = 0; l < levels; ++l) {
    Level& lv = c.levels[size_t(l)];
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < lv.size; ++j)
        for (int i = 0; i < lv.size; ++i)
          lv.at(f, i, j) = glm::vec4(test_pattern_texel(f, l, levels, (i + 0.5) / lv.size, (j + 0.5) / lv.size, lv.size));
  }
  return c;
}

Level constant_level(int size, const glm::vec3& rgb) {
  Level lv;
  lv.size = size;
  for (auto& f : lv.faces) f.assign(size_t(size) * size_t(size), glm::vec4(rgb, 1.0f));
  return lv;
}

double level_energy(const Level& level, int channel) {
  double e = 0.0;
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < level.size; ++j)
      for (int i = 0; i < level.size; ++i)
        e += double(level.at(f, i, j)[channel]) * texel_solid_angle(level.size, i, j);
  return e;
}

}  // namespace glint::cube

namespace glint::cube {

}  // namespace glint::cube
