// The blur lobes of the mip chain (docs/method.md §4, §7). A lobe is a function
// of cos θ between the reflection vector R and a direction ω:
//   phong: max(cos θ, 0)^n                      (the method's lobe)
//   blinn: cos(θ/2)^n = ((1 + cos θ)/2)^(n/2)   (Blinn-Phong about R: the
//          half-vector angle is θ/2, so it matches phong of exponent ≈ n/4)
// Every filter normalises the lobe over the sphere, so only its shape matters.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "glint/cubemap/cube.hpp"

namespace glint::bake {

enum class LobeKind { phong, blinn };
const char* lobe_name(LobeKind k);

struct Lobe {
  LobeKind kind = LobeKind::phong;
  double exponent = 1.0;  // n; +inf is the mirror

  bool is_mirror() const;
  // Unnormalised weight at cos θ = c (0 outside the lobe's support).
  double weight(double c) const;
  // log of weight(c), -inf outside the support; finite for huge exponents.
  double log_weight(double c) const;
  // cos θ at which weight falls to `eps` of its peak (-1: the whole sphere).
  double cutoff_cos(double eps) const;
  // Exponent of the phong lobe with the same width at the peak: n (phong),
  // n/4 (blinn). Near the peak weight ≈ exp(-θ²·e/2), e = phong_equivalent.
  double phong_equivalent() const;
  // Angular width at the peak, 1/sqrt(phong_equivalent()) rad (0: the mirror).
  double width() const;
  // Density with respect to solid angle (the normalised lobe) at cos θ = c.
  double pdf(double c) const;
  // cos θ of a sample drawn with density pdf from u in [0, 1).
  double sample_cos(double u) const;
};

// Which exponent each level of a chain holds, and the shader's way back from
// gloss to a fractional level (docs/method.md §7, docs/baking.md "Layouts").
//   linear  level ℓ holds gloss g = 1 − ℓ/(L−1): the original layout, and
//           cmft's; the 4², 2², 1² levels hold lobes narrower than a texel.
//   texel   level 1 is as sharp as its texels allow: its lobe spans at least
//           `texels` texels at a face centre (a texel there is ≈ 2/S_1 rad,
//           a lobe ≈ n^-1/2 wide, so n_1 = (S_1 / 2·texels)², at most gloss
//           1 − 1/scale). The chain stops at `min_face`² (2²) instead of 1²,
//           and its last level holds gloss 0; between them log2 n falls in
//           equal steps. The steps come out at 1.3–1.8 octaves for 128²–512²
//           faces, so neighbouring levels differ 2.4–3.5× in exponent: lobes
//           shrink a little faster than texels down the chain (the 2² level's
//           n = 2 lobe spans 0.7 texels), and blending two levels costs less
//           than a 4× step would (docs/baking.md "Layouts").
// Both are read by the shader as
//   level = clamp(1 + (g_1 − g)·(g > g_1 ? mirror_slope : slope), 0, L − 1)
// with mirror_slope = 1/(1 − g_1): the inverse of the table, exact at every
// level, linear in log2 n between levels 1..L−1, and a blend of the mirror
// with level 1 above g_1 (the linear layout: both slopes L − 1).
enum class LayoutKind { linear, texel };
const char* layout_name(LayoutKind k);
std::optional<LayoutKind> parse_layout(const std::string& name);

struct Layout {
  LayoutKind kind = LayoutKind::linear;
  std::vector<double> exponents;  // per level; [0] = +inf (the mirror)
  GlossLod lod;             // the shader's gloss → level
  int levels() const { return int(exponents.size()); }
  // The fractional level the shader samples for gloss g (any real g).
  double level(double gloss) const { return lod.level(gloss); }
};

// The default texels per lobe width at level 1 of the texel layout, and the
// face its chain stops at.
inline constexpr double kLayoutTexels = 1.0;
inline constexpr int kLayoutMinFace = 2;

// The linear layout of `levels` levels (linear_level_exponent, gloss.hpp).
Layout linear_layout(int levels, const GlossMapping& mapping);
// The texel layout of an S² chain; `max_levels` > 0 caps the level count
// (the chain then stops above gloss 0 and the shader clamps there).
// `phong_equivalent` converts an exponent to the phong exponent of the same
// width (blinn: n/4), so both lobes get the same texel rule.
Layout texel_layout(int size, const GlossMapping& mapping, LobeKind lobe = LobeKind::phong,
                    double texels = kLayoutTexels, int max_levels = 0, int min_face = kLayoutMinFace);
// KTX2's glint.level_exponents: format_exponents / parse_exponents.

}  // namespace glint::bake
