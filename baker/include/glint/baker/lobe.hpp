// The blur lobes of the mip chain (docs/method.md §4, §7). A lobe is a function
// of cos θ between the reflection vector R and a direction ω:
//   phong: max(cos θ, 0)^n                      (the method's lobe)
//   blinn: cos(θ/2)^n = ((1 + cos θ)/2)^(n/2)   (Blinn-Phong about R: the
//          half-vector angle is θ/2, so it matches phong of exponent ≈ n/4)
// Every filter normalises the lobe over the sphere, so only its shape matters.
#pragma once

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
  // Density with respect to solid angle (the normalised lobe) at cos θ = c.
  double pdf(double c) const;
  // cos θ of a sample drawn with density pdf from u in [0, 1).
  double sample_cos(double u) const;
};

// Exponent of level `level` of `levels` (§7): n = 2^(scale·g + bias),
// g = 1 − level/(levels−1). Level 0 is the mirror (+inf), and so is an
// exponent past double range.
double level_exponent(int level, int levels, double scale, double bias);

}  // namespace glint::bake
