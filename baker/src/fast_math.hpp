// Branch-free float log and exp over lanes (GCC/Clang vector extensions;
// compilers will not vectorise libm calls), for the fast filter's tap loop.
// F is a float vector type such as `float __attribute__((vector_size(16)))`.
// Relative error below 2e-7 over the ranges used there (2.5e-7 for the
// series near 1). Everything is always_inline so a caller compiled for a
// wider instruction set (see filter_fast.cpp) gets these compiled for it too.
#pragma once

#include <cstdint>

#define GLINT_INLINE inline __attribute__((always_inline))

namespace glint::bake::simd {

template <int L>
struct Lanes {
  typedef float F __attribute__((vector_size(4 * L)));
};

template <class F>
using IntOf = decltype(F{} < F{});  // the comparison result: int32 lanes, -1 where true

template <class F>
GLINT_INLINE F splat(float v) {
  return F{} + v;
}
template <class F>
GLINT_INLINE F select(IntOf<F> mask, F a, F b) {
  using I = IntOf<F>;
  return (F)((mask & (I)a) | (~mask & (I)b));
}
template <class F>
GLINT_INLINE F max(F a, F b) {
  return select<F>(a > b, a, b);
}

// Splits x > 0 into m in [√½, √2) and e with x = m·2^e.
template <class F>
GLINT_INLINE void frexp_sqrt2(F x, F& m, IntOf<F>& e) {
  using I = IntOf<F>;
  const I bits = (I)x;
  e = ((bits >> 23) & 0xff) - 127;
  m = (F)((bits & 0x7fffff) | 0x3f800000);  // [1, 2)
  const I high = m > splat<F>(1.41421356f);
  m = select<F>(high, m * 0.5f, m);
  e -= high;  // high is -1 where true
}

// 2·atanh(t) = log((1 + t)/(1 − t)) for |t| ≤ 0.1716.
template <class F>
GLINT_INLINE F atanh2(F t) {
  const F t2 = t * t;
  return 2.0f * t * (1.0f + t2 * (1.0f / 3 + t2 * (1.0f / 5 + t2 * (1.0f / 7 + t2 * (1.0f / 9)))));
}

// log(x) for finite x > 0.
template <class F>
GLINT_INLINE F log(F x) {
  F m;
  IntOf<F> e;
  frexp_sqrt2(x, m, e);
  return __builtin_convertvector(e, F) * 0.693147181f + atanh2((m - 1.0f) / (m + 1.0f));
}

// Where log_near_one holds: x in [1 − kNearOneReach, 1].
constexpr double kNearOneReach = 0.1;

// log(x) near 1 as the series −Σ δ^k/k to δ⁶ (δ = 1 − x): within 2.5e-7 of
// the logarithm (relative) for δ ≤ kNearOneReach (the truncation is 1.5e-7
// at δ = 0.1, the rest float rounding), with no frexp and no division; x
// slightly above 1 (a float cosine) is fine too.
template <class F>
GLINT_INLINE F log_near_one(F x) {
  const F d = 1.0f - x;
  return -d * (1.0f + d * (0.5f + d * (1.0f / 3 + d * (0.25f + d * (0.2f + d * (1.0f / 6))))));
}

// exp(y) for y ≤ 0; results below e^-87 flush to 0.
template <class F>
GLINT_INLINE F exp(F y) {
  using I = IntOf<F>;
  const I live = y >= splat<F>(-87.0f);
  const F z = max(y, splat<F>(-87.0f)) * 1.44269504f;  // log2(e)·y, in [-125.6, 0]
  // z rounded to the nearest integer i by adding 1.5·2^23: the sum's
  // mantissa then holds i in its low bits, so i and its float come from
  // two subtractions instead of two conversions and a floor correction.
  constexpr float kShift = 12582912.0f;
  const F shifted = z + kShift;
  const I i = (I)shifted - (I)splat<F>(kShift);
  const F x = (z - (shifted - kShift)) * 0.693147181f;  // |x| ≤ ln2/2
  const F p =
      1.0f + x * (1.0f + x * (0.5f + x * (1.0f / 6 + x * (1.0f / 24 + x * (1.0f / 120 + x * (1.0f / 720))))));
  const F scale = (F)((i + 127) << 23);  // 2^i, normal for i ≥ -126
  return select<F>(live, scale * p, splat<F>(0.0f));
}

}  // namespace glint::bake::simd
