#include "glint/base/gloss.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace glint {

double GlossLod::level(double gloss) const {
  const double l = 1.0 + (gloss1 - gloss) * (gloss > gloss1 ? mirror_slope : slope);
  return std::clamp(l, 0.0, std::max(last, 0.0));
}

double GlossLod::gloss(double level) const {
  if (level <= 1.0) return mirror_slope > 0.0 ? gloss1 + (1.0 - level) / mirror_slope : 1.0;
  return slope > 0.0 ? gloss1 - (level - 1.0) / slope : gloss1;
}

GlossLod GlossLod::linear(int levels) {
  const double s = double(std::max(levels - 1, 0));
  return {s, levels > 1 ? 1.0 - 1.0 / s : 1.0, s, s};
}

bool lod_from_exponents(const std::vector<double>& e, const GlossMapping& mapping, GlossLod& out,
                        std::string& error) {
  const int levels = int(e.size());
  if (levels < 1 || !std::isinf(e[0]) || e[0] < 0) return error = "level 0 must be the mirror (inf)", false;
  if (!(mapping.scale > 0.0)) return error = "the gloss scale must be positive", false;
  for (int l = 1; l < levels; ++l)
    if (!(e[size_t(l)] > 0.0) || std::isinf(e[size_t(l)]))
      return error = "level exponents must be positive and finite past level 0", false;
  if (levels == 1) return out = GlossLod::linear(1), true;
  auto close = [](double a, double b) { return std::abs(a - b) <= 1e-4; };  // on log2 n
  out.gloss1 = mapping.gloss(e[1]);
  if (!(out.gloss1 < 1.0)) return error = "level 1's exponent must lie below gloss 1", false;
  out.mirror_slope = 1.0 / (1.0 - out.gloss1);
  out.last = double(levels - 1);
  out.slope = out.mirror_slope;  // two levels: one segment
  if (levels > 2) {
    const double step = std::log2(e[1]) - std::log2(e[2]);
    if (!(step > 0.0)) return error = "level exponents must fall from level to level", false;
    for (int l = 3; l < levels; ++l)
      if (!close(std::log2(e[size_t(l - 1)]) - std::log2(e[size_t(l)]), step))
        return error = "level exponents must fall by a constant factor after level 1", false;
    out.slope = mapping.scale / step;
  }
  return true;
}

double linear_level_exponent(int level, int levels, const GlossMapping& mapping) {
  if (level == 0 || levels <= 1) return INFINITY;
  return mapping.exponent(1.0 - double(level) / double(levels - 1));
}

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

}  // namespace glint
