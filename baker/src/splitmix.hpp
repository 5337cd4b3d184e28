// SplitMix64: a fixed, documented generator, unlike the std distributions,
// whose output differs between standard libraries; the baker's texel subsets
// and lookup sets are the same on every platform for a seed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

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

// A direction uniformly distributed over the sphere.
inline glm::dvec3 uniform_direction(SplitMix64& r) {
  const double z = 1.0 - 2.0 * r.uniform(), phi = 2.0 * std::numbers::pi * r.uniform();
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {s * std::cos(phi), s * std::sin(phi), z};
}

// A direction uniformly within `angle` radians of the unit vector `axis`.
inline glm::dvec3 direction_in_cap(SplitMix64& r, const glm::dvec3& axis, double angle) {
  const double c = 1.0 - r.uniform() * (1.0 - std::cos(angle)), phi = 2.0 * std::numbers::pi * r.uniform();
  const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
  const glm::dvec3 helper = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 t = glm::normalize(glm::cross(axis, helper)), b = glm::cross(axis, t);
  return glm::normalize(c * axis + s * (std::cos(phi) * t + std::sin(phi) * b));
}

}  // namespace glint::bake
