// The gloss table every part of glint shares (docs/method.md §7): gloss g
// means the Phong exponent n = 2^(scale·g + bias), scale 10 and bias 1 by
// default, and a chain records which exponent each of its levels holds and
// how a shader turns gloss back into the fractional level it samples
// (GlossLod). The baker, the capture pass, the scene planner, the package
// writer and reader, the renderers and the CPU reference all use this one
// definition.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace glint {

inline constexpr double kDefaultGlossScale = 10.0;
inline constexpr double kDefaultGlossBias = 1.0;

// gloss ↔ exponent. Gloss 1 is not special here: callers that treat it as
// the mirror say so.
struct GlossMapping {
  double scale = kDefaultGlossScale, bias = kDefaultGlossBias;
  double log2_exponent(double gloss) const { return scale * gloss + bias; }
  double exponent(double gloss) const { return std::exp2(log2_exponent(gloss)); }  // overflows to +inf: the mirror
  double gloss_of_log2(double log2_n) const { return (log2_n - bias) / scale; }
  double gloss(double exponent) const { return gloss_of_log2(std::log2(exponent)); }
  friend bool operator==(const GlossMapping&, const GlossMapping&) = default;
};

// The distance-aware blur (contact hardening, docs/shading.md): a lobe of
// exponent n is ~n^-1/2 wide, so a hit r times as far from P as from C keeps
// its footprint at gloss g' = g − (2/scale)·log2(r), with the default scale:
// 0.2 per octave of r. The emitter writes it into the shader and the CPU
// reference uses it, from here.
inline constexpr double kDistanceBlurGlossPerOctave = 2.0 / kDefaultGlossScale;

// How a shader turns gloss g into the fractional level it samples
// (docs/baking.md "Layouts"):
//   level = clamp(1 + (g1 − g)·(g > g1 ? mirror_slope : slope), 0, last)
// g1 is the gloss level 1 holds, mirror_slope = 1/(1 − g1) blends the mirror
// (level 0, gloss 1) with level 1, and slope is levels per unit gloss below
// g1 (log2 n falls by scale/slope per level). The linear layout of L levels
// is (L − 1, 1 − 1/(L − 1), L − 1, L − 1): level = (1 − g)(L − 1). The
// shader's `environment_lod` holds (mirror_slope, g1, slope, last), and the
// package manifest's probes[].gloss.lod the same four numbers.
struct GlossLod {
  double mirror_slope = 0.0, gloss1 = 1.0, slope = 0.0, last = 0.0;
  double level(double gloss) const;
  // The inverse on [0, last]: the gloss the shader maps to `level` (1 at
  // level 0, the mirror).
  double gloss(double level) const;
  // The four numbers as `environment_lod` holds them, x y z w.
  std::vector<double> components() const { return {mirror_slope, gloss1, slope, last}; }
  static GlossLod linear(int levels);
};

// The exponent level `level` of a `levels` chain holds in the linear layout:
// gloss 1 − level/(levels − 1); level 0 (and a chain of one level) is the
// mirror, +inf.
double linear_level_exponent(int level, int levels, const GlossMapping& mapping);

// The GlossLod of a chain whose level exponents are `exponents` ([0] = +inf,
// the mirror): the linear layout's, or one with a constant ratio between
// levels 1..L−1. False (error set) for any other.
bool lod_from_exponents(const std::vector<double>& exponents, const GlossMapping& mapping, GlossLod& out,
                        std::string& error);

// KTX2's glint.level_exponents and the manifest's gloss.exponents: the
// exponents, space-separated, "inf" for the mirror, each exact to double
// precision (%.17g); and back.
std::string format_exponents(const std::vector<double>& exponents);
bool parse_exponents(const std::string& text, std::vector<double>& exponents);

}  // namespace glint
