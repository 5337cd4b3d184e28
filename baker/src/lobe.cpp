#include "glint/baker/lobe.hpp"

#include <cmath>
#include <numbers>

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

double level_exponent(int level, int levels, double scale, double bias) {
  if (level == 0 || levels <= 1) return INFINITY;
  const double g = 1.0 - double(level) / double(levels - 1);
  return std::exp2(scale * g + bias);  // overflows to +inf: the mirror
}

}  // namespace glint::bake
