#include "glint/baker/metrics.hpp"

#include "splitmix.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_set>

#include <glm/geometric.hpp>

namespace glint::bake {
namespace {

// Keeps a NaN once seen: std::max would drop it and hide a broken texel.
void take_max(double& m, double x) {
  if (!std::isnan(m) && !(x <= m)) m = x;
}

// `each(f)` calls f(got, ref) once per compared texel. Two passes: the
// max_rel floor depends on the rms of the whole reference.
template <class Each>
ErrorStats error_stats(const Each& each) {
  double d2 = 0, r2 = 0;
  size_t n = 0;
  each([&](const glm::dvec3& got, const glm::dvec3& ref) {
    const glm::dvec3 d = got - ref;
    d2 += glm::dot(d, d);
    r2 += glm::dot(ref, ref);
    ++n;
  });
  ErrorStats s;
  s.texels = n;
  if (n == 0) return s;
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (r2 > 0)
    s.rel_rmse = std::sqrt(d2) / std::sqrt(r2);
  else
    s.rel_rmse = d2 == 0 ? 0.0 : (std::isnan(d2) ? d2 : inf);
  const double noise_floor = 1e-3 * std::sqrt(r2 / double(n));
  each([&](const glm::dvec3& got, const glm::dvec3& ref) {
    const double d = glm::length(got - ref);
    const double den = glm::length(ref) + noise_floor;
    // 0/0 (exact black texel under an all-black reference) is no error.
    take_max(s.max_rel, d == 0 ? 0.0 : (den > 0 ? d / den : (std::isnan(d) ? d : inf)));
  });
  return s;
}

void check_faces(const cube::Level& lv, const char* what) {
  const size_t want = size_t(lv.size) * size_t(lv.size);
  for (const auto& f : lv.faces)
    if (f.size() != want)
      throw std::invalid_argument(std::string(what) + ": a face does not hold size² texels");
}

glm::dvec3 rgb(const glm::vec4& v) { return glm::dvec3(v.x, v.y, v.z); }


}  // namespace

ErrorStats compare_level(const cube::Level& got, const cube::Level& ref) {
  if (got.size != ref.size)
    throw std::invalid_argument("compare_level: face sizes differ (" + std::to_string(got.size) + " and " +
                                std::to_string(ref.size) + ")");
  check_faces(got, "compare_level");
  check_faces(ref, "compare_level");
  return error_stats([&](const auto& f) {
    for (size_t face = 0; face < 6; ++face)
      for (size_t k = 0; k < got.faces[face].size(); ++k) f(rgb(got.faces[face][k]), rgb(ref.faces[face][k]));
  });
}

ErrorStats compare_texels(const cube::Chain& got, const std::vector<TexelRef>& where,
                          const std::vector<glm::dvec3>& ref, int level) {
  if (where.size() != ref.size())
    throw std::invalid_argument("compare_texels: " + std::to_string(where.size()) + " texels but " +
                                std::to_string(ref.size()) + " reference values");
  if (level < 0 || level >= got.level_count())
    throw std::invalid_argument("compare_texels: level " + std::to_string(level) + " is not in the chain");
  const cube::Level& lv = got.levels[size_t(level)];
  check_faces(lv, "compare_texels");
  for (const TexelRef& t : where)
    if (t.level == level && (t.face < 0 || t.face >= 6 || t.i < 0 || t.i >= lv.size || t.j < 0 || t.j >= lv.size))
      throw std::invalid_argument("compare_texels: texel (" + std::to_string(t.face) + ", " + std::to_string(t.i) +
                                  ", " + std::to_string(t.j) + ") is outside level " + std::to_string(level));
  return error_stats([&](const auto& f) {
    for (size_t k = 0; k < where.size(); ++k)
      if (where[k].level == level) f(rgb(lv.at(where[k].face, where[k].i, where[k].j)), ref[k]);
  });
}

ErrorStats combine(const std::vector<ErrorStats>& per_level) {
  ErrorStats out;
  double sum2 = 0;
  size_t used = 0;
  for (const ErrorStats& s : per_level) {
    if (s.texels == 0) continue;
    sum2 += s.rel_rmse * s.rel_rmse;
    take_max(out.max_rel, s.max_rel);
    out.texels += s.texels;
    ++used;
  }
  if (used > 0) out.rel_rmse = std::sqrt(sum2 / double(used));
  return out;
}

std::vector<TexelRef> reference_subset(int size, int levels, int per_level, uint64_t seed) {
  std::vector<TexelRef> out;
  if (size <= 0 || levels <= 0 || per_level <= 0) return out;
  for (int level = 0; level < levels; ++level) {
    const int s = cube::level_size(size, level);
    const size_t ss = size_t(s), total = 6 * ss * ss;
    const size_t want = std::min(size_t(per_level), total);
    // Texels as indices in memory order: (face · s + j) · s + i.
    auto linear = [&](int face, int i, int j) { return (size_t(face) * ss + size_t(j)) * ss + size_t(i); };
    std::unordered_set<size_t> chosen;
    std::vector<size_t> picks;
    auto add = [&](size_t k) {
      if (picks.size() < want && chosen.insert(k).second) picks.push_back(k);
    };
    for (int face = 0; face < 6; ++face)
      for (int j : {0, s - 1})
        for (int i : {0, s - 1}) add(linear(face, i, j));
    const int m0 = (s - 1) / 2, m1 = s / 2;  // the same texel when s is odd
    for (int face = 0; face < 6; ++face)
      for (int m : {m0, m1}) {
        add(linear(face, m, 0));
        add(linear(face, m, s - 1));
        add(linear(face, 0, m));
        add(linear(face, s - 1, m));
      }
    // A different stream per level, so levels do not repeat one pattern.
    SplitMix64 rng{seed ^ (0xd1b54a32d192ed03ull * uint64_t(level + 1))};
    const size_t unpicked = total - picks.size(), need = want - picks.size();
    if (2 * need <= unpicked) {
      // Rejection needs at most two draws per pick on average here.
      while (picks.size() < want) add(rng.below(total));
    } else {
      // Mostly full: draw the few texels to leave out instead.
      std::unordered_set<size_t> skip;
      while (skip.size() < unpicked - need) {
        const size_t k = rng.below(total);
        if (!chosen.count(k)) skip.insert(k);
      }
      for (size_t k = 0; k < total; ++k)
        if (!skip.count(k)) add(k);
    }
    std::sort(picks.begin(), picks.end());
    for (size_t k : picks)
      out.push_back(TexelRef{level, int(k / (ss * ss)), int(k % ss), int(k / ss % ss)});
  }
  return out;
}

}  // namespace glint::bake
