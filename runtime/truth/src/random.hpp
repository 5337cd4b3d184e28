// Seeded random numbers for the Monte Carlo estimates: PCG32 (O'Neill 2014),
// with streams derived from a 64-bit seed through SplitMix64 so that nearby
// seeds give unrelated sequences.
#pragma once

#include <cstdint>

namespace glint::truth::detail {

inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

class Pcg32 {
 public:
  explicit Pcg32(uint64_t seed) {
    uint64_t init_state = splitmix64(seed);
    inc_ = (splitmix64(init_state) << 1u) | 1u;
    next();
    state_ += init_state;
    next();
  }
  uint32_t next() {
    uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    auto xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
    auto rot = uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() {
    uint64_t a = next() >> 5, b = next() >> 6;
    return (double(a) * 67108864.0 + double(b)) * (1.0 / 9007199254740992.0);
  }

 private:
  uint64_t state_ = 0, inc_ = 1;
};

}  // namespace glint::truth::detail
