// IEEE binary16 ("half") from float, as KTX2's RGBA16F levels store it.
// Round to nearest, ties to even (what F16C's vcvtps2ph does), after
// clamping to ±65504 so nothing becomes infinite: the clip is reported
// elsewhere (ktx2.hpp check_range). One definition, a scalar one and an
// 8-wide F16C one chosen at run time, bit-identical on finite input.
#pragma once

#include <cstddef>
#include <cstdint>

namespace glint::cube {

// fp16's largest finite value: RGBA16F output clamps every channel to ±this.
inline constexpr float kHalfMax = 65504.0f;

// The half nearest to f (ties to even), f clamped to ±65504; f finite.
uint16_t half_from_float(float f);

// out[i] = half_from_float(in[i]) for i < count, 8 at a time where the CPU
// has F16C.
void pack_halves(const float* in, size_t count, uint16_t* out);

}  // namespace glint::cube
