#include "glint/baker/lobe.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <numbers>
#include <algorithm>

namespace glint::bake {

const char* lobe_name(LobeKind k) { return k == LobeKind::phong ? "phong" : "blinn"; }

bool Lobe::is_mirror() const { return std::isinf(exponent); }

double Lobe::log_weight(double c) const {
  if (kind == LobeKind::phong) return c > 0.0 ? exponent * std::log(c) : -INFINITY;
  const double h = 0.5 * (1.0 + c);
  return h > 0.0 ? 0.5 * exponent * std::log(h) : -INFINITY;
}

double Lobe::weight(double c) const { return std::exp(log_weight(c)); }

double Lobe::cutoff_cos(double eps) const {
  if (is_mirror()) return 1.0;
  if (kind == LobeKind::phong) return std::exp(std::log(eps) / exponent);
  // ((1 + c)/2)^(n/2) = eps
  return std::max(-1.0, 2.0 * std::exp(std::log(eps) / (0.5 * exponent)) - 1.0);
}

double Lobe::phong_equivalent() const { return kind == LobeKind::phong ? exponent : exponent / 4.0; }

double Lobe::width() const { return 1.0 / std::sqrt(phong_equivalent()); }

double Lobe::pdf(double c) const {
  // ∫ max(c,0)^n dω = 2π/(n+1); ∫ cos(θ/2)^n dω = 8π/(n+2).
  if (kind == LobeKind::phong) return (exponent + 1.0) / (2.0 * std::numbers::pi) * weight(c);
  return (exponent + 2.0) / (8.0 * std::numbers::pi) * weight(c);
}

double Lobe::sample_cos(double u) const {
  if (is_mirror()) return 1.0;
  const double v = 1.0 - u;  // in (0, 1]: never log(0)
  if (kind == LobeKind::phong) return std::exp(std::log(v) / (exponent + 1.0));
  // cos θ_h = v^(1/(n+2)) for the half angle θ_h = θ/2; cos θ = 2cos²θ_h − 1.
  const double ch = std::exp(std::log(v) / (exponent + 2.0));
  return 2.0 * ch * ch - 1.0;
}

}  // namespace glint::bake

namespace glint::bake {

const char* layout_name(LayoutKind k) { return k == LayoutKind::linear ? "linear" : "texel"; }

std::optional<LayoutKind> parse_layout(const std::string& name) {
  if (name == "linear") return LayoutKind::linear;
  if (name == "texel") return LayoutKind::texel;
  return std::nullopt;
}

Layout linear_layout(int levels, const GlossMapping& mapping) {
  Layout out;
  out.kind = LayoutKind::linear;
  levels = std::max(levels, 1);
  for (int l = 0; l < levels; ++l) out.exponents.push_back(linear_level_exponent(l, levels, mapping));
  out.lod = GlossLod::linear(levels);
  return out;
}

Layout texel_layout(int size, const GlossMapping& mapping, LobeKind lobe, double texels, int max_levels,
                    int min_face) {
  const double scale = mapping.scale, bias = mapping.bias;
  Layout out;
  out.kind = LayoutKind::texel;
  out.exponents.push_back(INFINITY);
  const int s1 = size >> 1;
  if (s1 < 1 || scale <= 0.0) return out;  // the mirror alone
  // phong-equivalent width n_e^-1/2 ≥ texels · 2/S_1  →  n_e ≤ (S_1 / 2·texels)².
  const double to_phong = lobe == LobeKind::blinn ? 0.25 : 1.0;
  double log2_n1 = 2.0 * std::log2(double(s1) / (2.0 * texels)) - std::log2(to_phong);
  log2_n1 = std::min(log2_n1, mapping.log2_exponent(1.0 - 1.0 / scale));  // not past gloss 1 − 1/scale
  const double g1 = mapping.gloss_of_log2(log2_n1);
  // Blurred levels 1 .. B on faces S/2 .. min_face (at least one level, never
  // a face below 1²); the last holds gloss 0 unless level 1 is already there.
  int blurred = 1;
  while (blurred < 30 && (size >> (blurred + 1)) >= std::max(min_face, 1)) ++blurred;
  const double step = blurred > 1 && g1 > 0.0 ? (log2_n1 - bias) / double(blurred - 1) : 0.0;
  if (step <= 0.0) blurred = 1;
  out.lod.gloss1 = g1;
  out.lod.mirror_slope = 1.0 / (1.0 - g1);
  for (int l = 1; l <= blurred; ++l) {
    if (max_levels > 0 && out.levels() >= max_levels) break;
    // The last level lands on gloss 0 exactly (n = 2^bias), not by rounding.
    const double log2_n = l == blurred && blurred > 1 ? bias : log2_n1 - double(l - 1) * step;
    out.exponents.push_back(std::exp2(log2_n));
  }
  out.lod.last = double(out.levels() - 1);
  // log2 n falls `step` per level below level 1; a chain of one blurred
  // level has one segment (and there step may be 0).
  out.lod.slope = out.levels() > 2 ? scale / step : out.lod.mirror_slope;
  return out;
}

}  // namespace glint::bake


namespace glint::bake {

}  // namespace glint::bake
