// Branch-free float log and exp over lanes of 4 (GCC/Clang vector
// extensions; compilers will not vectorise libm calls), for the fast
// filter's tap loop. Relative error below 3e-7 over the ranges used there,
// and the same bits on every machine: no reassociation, no FMA contraction
// choices left to the compiler beyond what scalar code has.
#pragma once

#include <cstdint>

namespace glint::bake::simd {

typedef float f8 __attribute__((vector_size(16)));
typedef int32_t i8 __attribute__((vector_size(16)));

inline f8 splat(float v) { return f8{} + v; }
inline f8 select(i8 mask, f8 a, f8 b) { return (f8)((mask & (i8)a) | (~mask & (i8)b)); }
inline f8 max(f8 a, f8 b) { return select(a > b, a, b); }

// log(x) for finite x > 0.
inline f8 log(f8 x) {
  const i8 bits = (i8)x;
  i8 e = ((bits >> 23) & 0xff) - 127;
  f8 m = (f8)((bits & 0x7fffff) | 0x3f800000);  // [1, 2)
  const i8 high = m > splat(1.41421356f);       // fold to [√½, √2): |t| ≤ 0.1716
  m = select(high, m * 0.5f, m);
  e -= high;  // high is -1 where true
  const f8 t = (m - 1.0f) / (m + 1.0f), t2 = t * t;
  // log m = 2 atanh t
  const f8 p = 1.0f + t2 * (1.0f / 3 + t2 * (1.0f / 5 + t2 * (1.0f / 7 + t2 * (1.0f / 9))));
  return __builtin_convertvector(e, f8) * 0.693147181f + 2.0f * t * p;
}

// exp(y) for y ≤ 0; results below e^-87 flush to 0.
inline f8 exp(f8 y) {
  const i8 live = y >= splat(-87.0f);
  const f8 z = max(y, splat(-87.0f)) * 1.44269504f;  // log2(e)·y
  i8 i = __builtin_convertvector(z, i8);             // truncates towards 0
  i += (__builtin_convertvector(i, f8) > z);         // floor (true is -1)
  const f8 x = (z - __builtin_convertvector(i, f8) - 0.5f) * 0.693147181f;  // |x| ≤ ln2/2
  const f8 p =
      1.0f + x * (1.0f + x * (0.5f + x * (1.0f / 6 + x * (1.0f / 24 + x * (1.0f / 120 + x * (1.0f / 720))))));
  const f8 scale = (f8)((i + 127) << 23);
  return select(live, scale * p * 1.41421356f, splat(0.0f));  // 2^i · 2^(f−½) · √2
}

}  // namespace glint::bake::simd
