// Enumerating the texels of a cube level that lie inside a cone (a spherical
// cap) around a direction, face by face and row by row, without visiting the
// rest of the sphere: the inner loop of the cone and fast filters.
//
// On face f a texel centre is the direction ma + sc·su + tc·tv (sc, tc in
// [-1, 1], docs/method.md §7). A point (sc, tc) lies in the cap {ω : r·ω ≥ c0}
// when a + b·sc ≥ c0·sqrt(q + sc²) with a = r·ma + tc·(r·tv), b = r·su and
// q = 1 + tc². Solving that for sc gives each row's span; the same form, with
// the row's best column substituted, gives the span of rows.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "glint/cubemap/cube.hpp"

namespace glint::bake {

struct FaceFrame {
  glm::dvec3 ma, su, tv;  // direction(f, s, t) = ma + (2s−1)·su + (2t−1)·tv
};

inline const std::array<FaceFrame, 6>& face_frames() {
  static const std::array<FaceFrame, 6> frames = [] {
    std::array<FaceFrame, 6> a{};
    for (int f = 0; f < 6; ++f) {
      const glm::dvec3 c = cube::direction(f, 0.5, 0.5);
      a[size_t(f)] = {c, cube::direction(f, 1.0, 0.5) - c, cube::direction(f, 0.5, 1.0) - c};
    }
    return a;
  }();
  return frames;
}

struct Span {
  double lo = -INFINITY, hi = INFINITY;
  bool empty() const { return !(lo <= hi); }
};

// The x with a + b·x ≥ c0·sqrt(q + x²), for 0 < c0 ≤ 1 (a convex cone cut
// by a line: one interval, possibly unbounded), given k = c0², A = b² − k
// and half_inv_a = 1/(2A), which a caller sweeping a over rows computes
// once. Degenerate cases return the whole line: callers still test each
// texel, so erring wide is safe.
inline __attribute__((always_inline)) Span cap_span(double a, double b, double k, double A, double half_inv_a,
                                                    double q) {
  const double B = 2.0 * a * b, C = a * a - k * q;
  const double disc = B * B - 4.0 * A * C;
  if (std::abs(A) < 1e-12) return {};
  if (disc < 0.0) return A < 0.0 ? Span{1.0, -1.0} : Span{};
  const double sq = std::sqrt(disc);
  double x1 = (-B - sq) * half_inv_a, x2 = (-B + sq) * half_inv_a;
  if (x1 > x2) std::swap(x1, x2);
  if (A < 0.0) {
    // Between the roots, on the nappe facing r (a + b·x > 0).
    const double mid = 0.5 * (x1 + x2);
    return a + b * mid > 0.0 ? Span{x1, x2} : Span{1.0, -1.0};
  }
  // The line's direction lies inside the cone: a ray towards it.
  return b > 0.0 ? Span{x2, INFINITY} : Span{-INFINITY, x1};
}
inline __attribute__((always_inline)) Span cap_span(double a, double b, double c0, double q) {
  const double k = c0 * c0, A = b * b - k;
  return cap_span(a, b, k, A, 0.5 / A, q);
}

// Index range [first, last] of an n-texel axis whose centres fall in span,
// with a thousandth of a texel of slack for the roots' rounding; first > last
// when none.
inline __attribute__((always_inline)) void span_indices(const Span& s, int n, int& first, int& last) {
  if (s.empty()) {
    first = 1, last = 0;
    return;
  }
  const double lo = std::max(s.lo, -2.0), hi = std::min(s.hi, 2.0);
  first = std::max(0, int(std::ceil((lo + 1.0) * 0.5 * n - 0.5 - 1e-3)));
  last = std::min(n - 1, int(std::floor((hi + 1.0) * 0.5 * n - 0.5 + 1e-3)));
}

// The widest angle between a texel centre of an n² face and a point of its
// footprint: the face-plane distance to a corner, √2/n, bounds the chord
// (projecting onto the unit sphere from outside it shortens distances).
inline double footprint_reach(int n) { return 2.0 * std::asin(std::min(1.0, std::sqrt(0.5) / n)); }

// Which texels a cap enumeration must visit: those whose centre lies in the
// cap (taps at texel centres), or those whose footprint meets it (taps at a
// point inside the texel, such as a centroid).
enum class CapTexels { centres, footprints };

// What an enumeration needs of a cap on an n² level, computed once per
// lobe and level: the cut-off it tests rows against (widened for
// footprints) and the least r·(face centre) of a face it can reach.
struct CapBounds {
  double c0 = -1.0, min_rw = -2.0;
};
inline CapBounds cap_bounds(int n, double c0, CapTexels which = CapTexels::centres) {
  double theta = c0 >= 1.0 ? 0.0 : std::acos(std::max(-1.0, c0));
  if (which == CapTexels::footprints) {
    // A footprint meets the cap when its centre lies in the cap widened by
    // the footprint's reach.
    theta += footprint_reach(n);
    c0 = theta < M_PI ? std::cos(theta) : -1.0;
  }
  // A face is reachable when r is within theta + (centre-to-corner angle,
  // acos(1/√3)) of its centre.
  const double reach = theta + 0.9553166181245093;  // acos(1/√3)
  return {c0, reach < M_PI ? std::cos(reach) - 1e-9 : -2.0};
}

// Calls row(face, j, i_first, i_last) for every row of an n² level with
// texels within the cap around unit direction r, per the CapTexels the
// bounds were made for. The spans are tight: a texel visited may still lie
// just outside, so callers test each one.
template <class Row>
inline __attribute__((always_inline)) void for_each_cap_row(int n, const glm::dvec3& r, const CapBounds& cap,
                                                            const Row& row) {
  const double c0 = cap.c0;
  for (int f = 0; f < 6; ++f) {
    const FaceFrame& fr = face_frames()[size_t(f)];
    const double rw = glm::dot(r, fr.ma), ru = glm::dot(r, fr.su), rv = glm::dot(r, fr.tv);
    if (rw < cap.min_rw) continue;
    int j0 = 0, j1 = n - 1;
    if (c0 > 0.0 && ru * ru < c0 * c0) {
      // Rows meeting the cap: the row's best column turns the condition into
      // rw + tc·rv ≥ sqrt(c0² − ru²)·sqrt(1 + tc²).
      span_indices(cap_span(rw, rv, std::sqrt(c0 * c0 - ru * ru), 1.0), n, j0, j1);
    }
    // Each row's columns: the same quadratic in sc with a = rw + tc·rv.
    // Spans are computed a chunk of rows ahead of the calls: the rows are
    // independent, so their square roots and roundings overlap instead of
    // each waiting behind the previous row's taps.
    const double k = c0 * c0, A = ru * ru - k, half_inv_a = 0.5 / A;
    constexpr int kChunk = 16;
    int first[kChunk], last[kChunk];
    for (int jc = j0; jc <= j1; jc += kChunk) {
      const int count = std::min(kChunk, j1 - jc + 1);
      for (int t = 0; t < count; ++t) {
        const double tc = (2.0 * (jc + t) + 1.0) / n - 1.0;
        first[t] = 0, last[t] = n - 1;
        if (c0 > 0.0) span_indices(cap_span(rw + tc * rv, ru, k, A, half_inv_a, 1.0 + tc * tc), n, first[t], last[t]);
      }
      for (int t = 0; t < count; ++t)
        if (first[t] <= last[t]) row(f, jc + t, first[t], last[t]);
    }
  }
}

// The same for the cap r·ω ≥ c0.
template <class Row>
inline __attribute__((always_inline)) void for_each_cap_row(int n, const glm::dvec3& r, double c0, const Row& row,
                                                            CapTexels which = CapTexels::centres) {
  for_each_cap_row(n, r, cap_bounds(n, c0, which), row);
}

}  // namespace glint::bake
