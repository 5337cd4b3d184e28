#include "glint/base/budget.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace glint {

std::optional<uint64_t> parse_bytes(std::string_view text) {
  std::string s(text);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || !(v >= 0) || !std::isfinite(v)) return std::nullopt;
  std::string unit(end);
  double scale = 1;
  if (!unit.empty()) {
    const char u = unit[0];
    scale = u == 'K' || u == 'k' ? 0x1p10 : u == 'M' ? 0x1p20 : u == 'G' ? 0x1p30 : u == 'T' ? 0x1p40 : 0;
    const std::string rest = unit.substr(1);
    if (scale == 0 || !(rest.empty() || rest == "B" || rest == "iB")) return std::nullopt;
  }
  const double bytes = v * scale;
  if (bytes > 0x1p63) return std::nullopt;
  return uint64_t(bytes);
}

uint64_t default_memory_budget() {
  if (const char* e = std::getenv("GLINT_MEMORY_BUDGET"))
    if (auto b = parse_bytes(e)) return *b;
  return kDefaultMemoryBudget;
}

std::string bytes_text(uint64_t b) {
  char buf[32];
  const double d = double(b);
  if (d >= 0x1p30) std::snprintf(buf, sizeof buf, "%.1f GiB", d / 0x1p30);
  else if (d >= 0x1p20) std::snprintf(buf, sizeof buf, "%.0f MiB", d / 0x1p20);
  else if (d >= 0x1p10) std::snprintf(buf, sizeof buf, "%.0f KiB", d / 0x1p10);
  else std::snprintf(buf, sizeof buf, "%llu B", static_cast<unsigned long long>(b));
  return buf;
}

std::string over_budget(const std::string& what, uint64_t need, uint64_t budget) {
  if (need <= budget) return {};
  return what + " needs about " + bytes_text(need) + ", over the memory budget of " + bytes_text(budget) +
         " (--memory-budget or GLINT_MEMORY_BUDGET raises it)";
}

}  // namespace glint
