// SplitMix64: a fixed, documented generator, unlike the std distributions,
// whose output differs between standard libraries; the baker's texel subsets
// and lookup sets are the same on every platform for a seed.
#pragma once

#include <cstddef>
#include <cstdint>

namespace glint::bake {

struct SplitMix64 {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // The modulo bias is below n / 2^64: irrelevant for choosing texels.
  size_t below(size_t n) { return size_t(next() % uint64_t(n)); }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
};

}  // namespace glint::bake
