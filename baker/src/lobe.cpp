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

namespace glint::bake {

const char* layout_name(LayoutKind k) { return k == LayoutKind::linear ? "linear" : "texel"; }

std::optional<LayoutKind> parse_layout(const std::string& name) {
  if (name == "linear") return LayoutKind::linear;
  if (name == "texel") return LayoutKind::texel;
  return std::nullopt;
}

double Layout::level(double gloss) const {
  const double last = double(std::max(levels() - 1, 0));
  const double l = 1.0 + (gloss1 - gloss) * (gloss > gloss1 ? mirror_slope : slope);
  return std::clamp(l, 0.0, last);
}

Layout linear_layout(int levels, double scale, double bias) {
  Layout out;
  out.kind = LayoutKind::linear;
  levels = std::max(levels, 1);
  for (int l = 0; l < levels; ++l) out.exponents.push_back(level_exponent(l, levels, scale, bias));
  const double s = double(levels - 1);
  out.mirror_slope = s;
  out.slope = s;
  out.gloss1 = levels > 1 ? 1.0 - 1.0 / s : 1.0;
  return out;
}

Layout texel_layout(int size, double scale, double bias, LobeKind lobe, double texels, int max_levels, double step) {
  Layout out;
  out.kind = LayoutKind::texel;
  out.exponents.push_back(INFINITY);
  const int s1 = size >> 1;
  if (s1 < 1 || scale <= 0.0) {
    out.mirror_slope = 0.0;
    return out;
  }
  // phong-equivalent width n_e^-1/2 ≥ texels · 2/S_1  →  n_e ≤ (S_1 / 2·texels)².
  const double to_phong = lobe == LobeKind::blinn ? 0.25 : 1.0;
  double log2_n1 = 2.0 * std::log2(double(s1) / (2.0 * texels)) - std::log2(to_phong);
  log2_n1 = std::min(log2_n1, scale * (1.0 - 1.0 / scale) + bias);  // not past gloss 1 − 1/scale
  const double g1 = (log2_n1 - bias) / scale;
  out.gloss1 = g1;
  out.mirror_slope = 1.0 / std::max(1.0 - g1, 1e-9);
  out.slope = scale / step;  // log2 n falls `step` per level
  for (int l = 1;; ++l) {
    const double g = g1 - double(l - 1) * step / scale;
    out.exponents.push_back(std::exp2(scale * g + bias));
    if (g <= 1e-6 || (size >> (l + 1)) < 1) break;  // gloss 0 is covered, or the next face would be 0²
    if (max_levels > 0 && int(out.exponents.size()) >= max_levels) break;
  }
  return out;
}

std::optional<Layout> layout_from_exponents(const std::vector<double>& e, double scale, double bias,
                                            std::string& error) {
  const int levels = int(e.size());
  if (levels < 1 || !std::isinf(e[0])) {
    error = "level 0 must be the mirror (inf)";
    return std::nullopt;
  }
  auto close = [](double a, double b) { return std::abs(a - b) <= 1e-4; };  // on log2 n
  const Layout lin = linear_layout(levels, scale, bias);
  bool linear = true;
  for (int l = 1; l < levels; ++l) linear = linear && close(std::log2(e[size_t(l)]), std::log2(lin.exponents[size_t(l)]));
  if (linear) return lin;
  for (int l = 1; l < levels; ++l)
    if (!(e[size_t(l)] > 0.0) || std::isinf(e[size_t(l)])) {
      error = "level exponents must be positive and finite past level 0";
      return std::nullopt;
    }
  Layout out;
  out.kind = LayoutKind::texel;
  out.exponents = e;
  out.gloss1 = (std::log2(e[1]) - bias) / scale;
  out.mirror_slope = 1.0 / std::max(1.0 - out.gloss1, 1e-9);
  out.slope = scale / 2.0;
  if (levels > 2) {
    const double step = std::log2(e[1]) - std::log2(e[2]);
    for (int l = 2; l < levels; ++l)
      if (!close(std::log2(e[size_t(l - 1)]) - std::log2(e[size_t(l)]), step) || step <= 0.0) {
        error = "level exponents must fall by a constant factor after level 1";
        return std::nullopt;
      }
    out.slope = scale / step;
  }
  return out;
}

}  // namespace glint::bake


namespace glint::bake {

std::string format_exponents(const std::vector<double>& e) {
  std::string out;
  char buf[40];
  for (size_t i = 0; i < e.size(); ++i) {
    if (i) out += ' ';
    if (std::isinf(e[i])) {
      out += "inf";
      continue;
    }
    std::snprintf(buf, sizeof buf, "%.17g", e[i]);
    out += buf;
  }
  return out;
}

bool parse_exponents(const std::string& text, std::vector<double>& e) {
  e.clear();
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    if (word == "inf") {
      e.push_back(INFINITY);
      continue;
    }
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0' || !std::isfinite(v)) return false;
    e.push_back(v);
  }
  return !e.empty();
}

}  // namespace glint::bake
