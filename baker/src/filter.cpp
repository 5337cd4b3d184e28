#include "glint/baker/filter.hpp"

namespace glint::bake {

const char* method_name(Method m) {
  switch (m) {
    case Method::exact: return "exact";
    case Method::cone: return "cone";
    case Method::fast: return "fast";
    case Method::importance: return "importance";
    case Method::vulkan: return "vulkan";
  }
  return "?";
}

std::optional<Method> parse_method(const std::string& name) {
  for (Method m : {Method::exact, Method::cone, Method::fast, Method::importance, Method::vulkan})
    if (name == method_name(m)) return m;
  return std::nullopt;
}

double default_quality(Method m) {
  switch (m) {
    case Method::cone: return 4.0;  // cut at 1e-4 of the peak
    case Method::fast: return 1.0;  // pyramid texels no wider than the lobe
    default: return 0.0;
  }
}

int default_samples() { return 256; }

Lobe level_lobe(int level, int levels, const FilterOptions& o) {
  return Lobe{o.lobe, level_exponent(level, levels, o.gloss_scale, o.gloss_bias)};
}

FilterResult filter_chain(const cube::Level& level0, int levels, const FilterOptions& o) {
  switch (o.method) {
    case Method::exact: return {filter_exact(level0, levels, o), {}};
    case Method::cone: return {filter_cone(level0, levels, o), {}};
    case Method::fast: return {filter_fast(level0, levels, o), {}};
    case Method::importance: return {filter_importance(level0, levels, o), {}};
    case Method::vulkan: return filter_vulkan(level0, levels, o);
  }
  return {{}, "unknown method"};
}

}  // namespace glint::bake
