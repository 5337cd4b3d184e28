#include "glint/baker/filter.hpp"
#include "glint/cubemap/ktx2.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace glint::bake {

const char* method_name(Method m) {
  switch (m) {
    case Method::exact: return "exact";
    case Method::cone: return "cone";
    case Method::fast: return "fast";
    case Method::importance: return "importance";
    case Method::vulkan: return "vulkan";
    case Method::fit: return "fit";
  }
  return "?";
}

std::optional<Method> parse_method(const std::string& name) {
  for (Method m : kMethods)
    if (name == method_name(m)) return m;
  return std::nullopt;
}

double default_quality(Method m) {
  switch (m) {
    case Method::cone: return 4.0;  // cut at 1e-4 of the peak
    case Method::fast: return 0.5;  // pyramid texels up to twice the lobe's width
    case Method::fit: return 4.0;   // lods ℓ, ℓ + 1/4, ℓ + 1/2, ℓ + 3/4 (kFitDefaultSteps)
    default: return 0.0;
  }
}

int default_samples() { return 256; }

Lobe level_lobe(int level, int levels, const FilterOptions& o) {
  if (o.layout && size_t(level) < o.layout->exponents.size()) return Lobe{o.lobe, o.layout->exponents[size_t(level)]};
  return Lobe{o.lobe, linear_level_exponent(level, levels, o.gloss)};
}

std::map<std::string, std::string> chain_key_values(const FilterOptions& o, const Layout& layout) {
  std::map<std::string, std::string> kv{{"glint.lobe", lobe_name(o.lobe)},
                                        {"glint.method", method_name(o.method)},
                                        {"glint.layout", layout_name(layout.kind)}};
  cube::set_gloss_key_values(kv, o.gloss, layout.exponents);
  return kv;
}

Layout chain_layout(const FilterOptions& o, int levels) {
  if (o.layout && o.layout->levels() == levels) return *o.layout;
  return linear_layout(levels, o.gloss);
}

std::vector<int> baked_levels(const FilterOptions& o, int levels) {
  std::vector<int> out;
  for (int l = 0; l < levels; ++l)
    if (l == 0 || o.filters(l)) out.push_back(l);
  return out;
}

cube::Level box_reduce(const cube::Level& above) {
  const int n = std::max(1, above.size / 2);
  cube::Level out;
  out.size = n;
  for (int f = 0; f < 6; ++f) {
    auto& dst = out.faces[size_t(f)];
    dst.resize(size_t(n) * size_t(n));
    if (above.size == 1) {
      dst = above.faces[size_t(f)];
      continue;
    }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        out.at(f, i, j) = 0.25f * (above.at(f, 2 * i, 2 * j) + above.at(f, 2 * i + 1, 2 * j) +
                                   above.at(f, 2 * i, 2 * j + 1) + above.at(f, 2 * i + 1, 2 * j + 1));
  }
  return out;
}

uint64_t bake_bytes(int face_size) {
  const uint64_t s = uint64_t(std::max(face_size, 1));
  return 64 * 6 * s * s + (uint64_t(32) << 20);
}

namespace {

FilterResult filter_masked(const cube::Level& level0, int levels, const FilterOptions& o) {
  switch (o.method) {
    case Method::exact: return {filter_exact(level0, levels, o), {}};
    case Method::cone: return {filter_cone(level0, levels, o), {}};
    case Method::fast: return {filter_fast(level0, levels, o), {}};
    case Method::importance: return {filter_importance(level0, levels, o), {}};
    case Method::vulkan:
      if (o.vulkan) return o.vulkan(level0, levels, o);
      return {{}, "the vulkan method is not linked into this program (glint_baker_vulkan, FilterOptions::vulkan)"};
    case Method::fit: return {filter_fit(level0, levels, o), {}};
  }
  return {{}, "unknown method"};
}

}  // namespace

const cube::Level& filter_source(const cube::Level& level0, const FilterOptions& o) {
  return o.detail ? *o.detail : level0;
}

double finest_useful_texel(const Layout& layout, LobeKind lobe) {
  double sharpest = 0.0;
  for (double n : layout.exponents)
    if (std::isfinite(n)) sharpest = std::max(sharpest, Lobe{lobe, n}.phong_equivalent());
  return sharpest > 0.0 ? 0.5 / std::sqrt(sharpest) : 0.0;
}

FilterResult filter_chain(const cube::Level& level0, int levels, const FilterOptions& o) {
  if (o.detail) {
    const int d = o.detail->size, n0 = level0.size;
    if (n0 < 1 || d < n0 || d % n0 != 0 || ((d / n0) & (d / n0 - 1)) != 0)
      return {{}, fmt::format("the detail cube's {}² faces are not level 0's {}² times a power of two", d, n0)};
  }
  FilterResult r = filter_masked(level0, levels, o);
  if (!r.error.empty()) return r;
  // Placeholders, coarsest last: each from the (filtered or placeholder) level above.
  for (int l = 1; l < levels && size_t(l) < r.chain.levels.size(); ++l)
    if (!o.filters(l)) r.chain.levels[size_t(l)] = box_reduce(r.chain.levels[size_t(l) - 1]);
  if (o.layout) r.chain.lod = chain_layout(o, levels).lod;
  return r;
}

}  // namespace glint::bake
