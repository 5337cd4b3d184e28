#include "glint/cubemap/half_float.hpp"

#include <algorithm>
#include <cstring>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <cpuid.h>
#include <immintrin.h>
#define GLINT_HALF_F16C 1
#endif

namespace glint::cube {

uint16_t half_from_float(float f) {
  f = std::clamp(f, -kHalfMax, kHalfMax);
  uint32_t u;
  std::memcpy(&u, &f, 4);
  const uint32_t sign = (u >> 16) & 0x8000u;
  u &= 0x7fffffffu;
  if (u < (113u << 23)) {
    // Below half's smallest normal (2^-14): adding 0.5f puts the result's
    // ten significand bits at the bottom of a float, and the FPU's own
    // round-to-nearest-even does the rounding.
    float a;
    std::memcpy(&a, &u, 4);
    a += 0.5f;
    uint32_t b;
    std::memcpy(&b, &a, 4);
    return uint16_t(sign | (b - 0x3f000000u));
  }
  // Normal: rebias the exponent (127 → 15) and round the 13 dropped bits to
  // nearest, ties to the even significand.
  const uint32_t odd = (u >> 13) & 1u;
  u += (uint32_t(15 - 127) << 23) + 0xfffu + odd;
  return uint16_t(sign | (u >> 13));
}

namespace {

void pack_scalar(const float* in, size_t count, uint16_t* out) {
  for (size_t i = 0; i < count; ++i) out[i] = half_from_float(in[i]);
}

#ifdef GLINT_HALF_F16C
__attribute__((target("avx,f16c"))) void pack_f16c(const float* in, size_t count, uint16_t* out) {
  const __m256 hi = _mm256_set1_ps(kHalfMax), lo = _mm256_set1_ps(-kHalfMax);
  size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    const __m256 v = _mm256_min_ps(_mm256_max_ps(_mm256_loadu_ps(in + i), lo), hi);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), _mm256_cvtps_ph(v, _MM_FROUND_TO_NEAREST_INT));
  }
  pack_scalar(in + i, count - i, out + i);
}
#endif

}  // namespace

void pack_halves(const float* in, size_t count, uint16_t* out) {
#ifdef GLINT_HALF_F16C
  // AVX usable (the OS saves ymm state) and F16C in CPUID leaf 1; clang 14
  // knows no "f16c" for __builtin_cpu_supports, so that bit is read directly.
  static const bool f16c = [] {
    unsigned a = 0, b = 0, c = 0, d = 0;
    return __builtin_cpu_supports("avx") && __get_cpuid(1, &a, &b, &c, &d) && (c & bit_F16C) != 0;
  }();
  if (f16c) return pack_f16c(in, count, out);
#endif
  pack_scalar(in, count, out);
}

}  // namespace glint::cube
