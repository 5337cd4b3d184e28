// `importance`: lobe-distributed samples read with mip-filtered trilinear
// lookups (GPU Gems 3, ch. 20). `vulkan` (filter_vulkan.cpp) runs the same
// algorithm in a compute shader, in float, so the two can be compared.
//
// Source: box_pyramid(level0), solid-angle-weighted box mips down to 1²,
// read with seamless trilinear lookups (cube::sample_trilinear; on the GPU a
// samplerCube over all mips, linear/linear/mipmap-linear, clamp to edge).
//
// Output texel (f, i, j) of level ℓ (face n), lobe = level_lobe(ℓ), N
// samples (o.samples, 0 → default_samples()). Sample k = 0..N−1:
//  - footprint position (R2 sequence, so the texel's whole footprint is
//    covered, not only its centre; a lobe can be much narrower than a texel):
//      s = (i + frac(0.5 + k·a1)) / n,  t = (j + frac(0.5 + k·a2)) / n,
//      a1 = 0.7548776662466927, a2 = 0.5698402909980532,
//    R = normalize(cube::direction(f, s, t));
//  - lobe direction (Hammersley): u1 = (k + 0.5)/N, u2 = radical inverse
//    base 2 of k; cos θ = lobe.sample_cos(u1), φ = 2π·u2;
//    ω = sin θ cos φ·T + sin θ sin φ·B + cos θ·R, with T, B the branchless
//    orthonormal basis of Duff et al. 2017;
//  - mip level (GPU Gems 3, "mip-filtered samples"): the sample stands for
//    Ωs = 1/(N·pdf(cos θ)) of the sphere, a level-0 texel for
//    Ωp = 4π/(6·S²), so lod = clamp(0.5·log2(Ωs/Ωp) + 1, 0, last pyramid
//    level); the +1 blurs one level more, which hides the sampling pattern;
//  - texel = Σ a_k·lookup_k / Σ a_k with a_k = |direction(f, s, t)|^-3, the
//    solid angle per unit of face plane at the footprint position. The lobe
//    needs no weight (its pdf is the normalised lobe itself), but the
//    footprint positions are uniform on the face plane, not on the sphere,
//    and an output texel is the solid-angle mean over its footprint (as in
//    `exact`). A plain mean over-weights the footprint's corners: on coarse
//    levels, whose texels span a large part of a face, that is a bias that
//    no sample count removes (16², 5 levels, N = 4096, smooth map: 2 % rel
//    RMSE against `exact` on the 2² level unweighted, 0.08 % weighted).
// The mirror (exponent +inf) reads level 0 bilinearly at each footprint
// position (θ = 0, lod 0): a solid-angle-weighted box filter of level 0 over
// the texel.
//
// Both sequences are evaluated in 32-bit integers and kept to 24 bits, so
// the CPU (double) and the GPU (float) use exactly the same points. pdf
// is taken as a logarithm, log pdf(1) + log_weight(c), which stays finite
// for exponents whose weight or normaliser would overflow.
#include <cmath>
#include <cstdint>
#include <numbers>

#include <glm/geometric.hpp>

#include "filter_common.hpp"
#include "glint/base/basis.hpp"
#include "glint/baker/filter.hpp"
#include "glint/baker/pyramid.hpp"

namespace glint::bake {
namespace {

// frac(0.5 + k·a) with a = alpha / 2^32, exact modulo 1, kept to 24 bits.
double r2_offset(uint32_t k, uint32_t alpha) { return double((0x80000000u + k * alpha) >> 8) * 0x1p-24; }
constexpr uint32_t kR2Alpha1 = 3242174889u;  // 0.7548776662466927 · 2^32
constexpr uint32_t kR2Alpha2 = 2447445414u;  // 0.5698402909980532 · 2^32

double radical_inverse2(uint32_t k) {
  k = (k << 16) | (k >> 16);
  k = ((k & 0x00ff00ffu) << 8) | ((k & 0xff00ff00u) >> 8);
  k = ((k & 0x0f0f0f0fu) << 4) | ((k & 0xf0f0f0f0u) >> 4);
  k = ((k & 0x33333333u) << 2) | ((k & 0xccccccccu) >> 2);
  k = ((k & 0x55555555u) << 1) | ((k & 0xaaaaaaaau) >> 1);
  return double(k >> 8) * 0x1p-24;
}


}  // namespace

cube::Chain filter_importance(const cube::Level& level0, int levels, const FilterOptions& o) {
  const cube::Chain pyramid = box_pyramid(level0);
  const int samples = o.samples > 0 ? o.samples : default_samples();
  const double lod_max = double(pyramid.level_count() - 1);
  const double s0 = double(level0.size);
  const double log2_omega_p = std::log2(4.0 * std::numbers::pi / (6.0 * s0 * s0));
  const double log2_n = std::log2(double(samples));
  return filter_per_texel(level0, levels, o, [&](const Lobe& lobe, int, int n, int f, int i, int j) {
    const bool mirror = lobe.is_mirror();
    const double log_pdf1 = mirror ? 0.0 : std::log(lobe.pdf(1.0));  // the normaliser: weight(1) = 1
    glm::dvec3 sum(0.0);
    double wsum = 0.0;
    for (int k = 0; k < samples; ++k) {
      const uint32_t uk = uint32_t(k);
      const double s = (i + r2_offset(uk, kR2Alpha1)) / n, t = (j + r2_offset(uk, kR2Alpha2)) / n;
      const glm::dvec3 raw = cube::direction(f, s, t);
      const glm::dvec3 r = glm::normalize(raw);
      const double area = 1.0 / std::pow(glm::dot(raw, raw), 1.5);  // solid angle per unit of face plane
      wsum += area;
      if (mirror) {
        sum += area * glm::dvec3(cube::sample_bilinear(pyramid.levels[0], r));
        continue;
      }
      const double c = lobe.sample_cos((k + 0.5) / samples);
      const double sin_t = std::sqrt(std::max(0.0, 1.0 - c * c));
      const double phi = 2.0 * std::numbers::pi * radical_inverse2(uk);
      glm::dvec3 tx, bx;
      orthonormal_basis(r, tx, bx);
      const glm::dvec3 w = sin_t * std::cos(phi) * tx + sin_t * std::sin(phi) * bx + c * r;
      const double log2_pdf = (log_pdf1 + lobe.log_weight(c)) / std::numbers::ln2;
      const double lod = std::clamp(0.5 * (-log2_n - log2_pdf - log2_omega_p) + 1.0, 0.0, lod_max);
      sum += area * glm::dvec3(cube::sample_trilinear(pyramid, lod, w));
    }
    return sum / wsum;
  });
}

}  // namespace glint::bake
