#include "glint/baker/end_to_end.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <glm/geometric.hpp>

#include "glint/base/thread_pool.hpp"
#include "filter_common.hpp"
#include "splitmix.hpp"

namespace glint::bake {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Where convolve_source cuts the lobe, relative to its peak.
constexpr double kCutoff = 1e-7;


// k×k quadrature points per source texel, so a lobe narrower than a texel
// is still integrated over the texel's area rather than point-sampled.
int subdivisions(const LatLong& src, const Lobe& lobe) {
  const double texel = kPi / src.height;
  return std::clamp(int(std::ceil(2.0 * texel * std::sqrt(lobe.phong_equivalent()))), 1, 8);
}

// Σ L·w·dΩ / Σ w·dΩ over the sub-texels of rows [y0, y1], with the columns
// of each sub-row chosen by `columns(theta) → (x_first, count)`.
template <class Columns>
glm::dvec3 convolve_rows(const LatLong& src, const glm::dvec3& dir, const Lobe& lobe, int y0, int y1,
                         const Columns& columns) {
  const int k = subdivisions(src, lobe);
  const double dphi = 2.0 * kPi / (double(src.width) * k);
  glm::dvec3 sum(0.0);
  double weight = 0.0;
  for (int y = y0; y <= y1; ++y)
    for (int sy = 0; sy < k; ++sy) {
      const double ta = kPi * (y + double(sy) / k) / src.height, tb = kPi * (y + double(sy + 1) / k) / src.height;
      const double theta = 0.5 * (ta + tb), d_omega = dphi * (std::cos(ta) - std::cos(tb));
      const double st = std::sin(theta), ct = std::cos(theta);
      const auto [first, count] = columns(theta);
      for (int c = 0; c < count; ++c) {
        const int sx = first + c;
        const int xk = ((sx % (src.width * k)) + src.width * k) % (src.width * k);
        const double phi = 2.0 * kPi * ((xk + 0.5) / (double(src.width) * k) - 0.5);
        const glm::dvec3 w_dir(st * std::sin(phi), ct, -st * std::cos(phi));
        const double w = lobe.weight(glm::dot(dir, w_dir)) * d_omega;
        if (w <= 0.0) continue;
        sum += w * glm::dvec3(src.pixels[size_t(y) * size_t(src.width) + size_t(xk / k)]);
        weight += w;
      }
    }
  return weight > 0.0 ? sum / weight : sample_latlong(src, dir);
}

}  // namespace

LookupSets make_lookups(const LatLong& source, size_t per_set, uint64_t seed, double peak_degrees,
                        size_t peak_texels) {
  SplitMix64 r{seed};
  LookupSets s;
  for (size_t i = 0; i < per_set; ++i) {
    Lookup l;
    l.direction = uniform_direction(r);
    l.gloss = r.uniform();
    s.uniform.push_back(l);
  }
  const std::vector<size_t> order = brightest(source.pixels.size(), std::max<size_t>(peak_texels, 1),
                                              [&](size_t k) { return luminance(source.pixels[k]); });
  const size_t top = order.size();
  for (size_t i = 0; i < per_set && top > 0; ++i) {
    const size_t t = order[size_t(r.next() % top)];
    const double u = (double(t % size_t(source.width)) + 0.5) / source.width;
    const double v = (double(t / size_t(source.width)) + 0.5) / source.height;
    Lookup l;
    l.direction = direction_in_cap(r, cube::latlong_direction(u, v), peak_degrees * kPi / 180.0);
    l.gloss = r.uniform();
    s.near_peak.push_back(l);
  }
  return s;
}

double gloss_exponent(double gloss, const FilterOptions& o) {
  if (gloss >= 1.0) return std::numeric_limits<double>::infinity();
  return o.gloss.exponent(gloss);
}

decltype(FilterOptions::source_convolution) source_convolution_of(const LatLong& source) {
  return [&source](const glm::dvec3& d, const Lobe& l) { return convolve_source(source, d, l); };
}

glm::dvec3 convolve_source(const LatLong& src, const glm::dvec3& direction, const Lobe& lobe) {
  if (lobe.is_mirror()) return sample_latlong(src, direction);
  const glm::dvec3 dir = glm::normalize(direction);
  const double cut = lobe.cutoff_cos(kCutoff);
  if (cut <= -1.0) return convolve_source_brute(src, dir, lobe);
  const double alpha = std::acos(std::clamp(cut, -1.0, 1.0));
  const double theta_r = std::acos(std::clamp(dir.y, -1.0, 1.0));
  const double phi_r = std::atan2(dir.x, -dir.z);
  const int y0 = std::max(0, int(std::floor((theta_r - alpha) / kPi * src.height)));
  const int y1 = std::min(src.height - 1, int(std::floor((theta_r + alpha) / kPi * src.height)));
  const int k = subdivisions(src, lobe);
  const int row = src.width * k;
  const double st_r = std::sin(theta_r), ct_r = std::cos(theta_r);
  // Columns of a sub-row whose centres can lie inside the cone: from
  // cos γ = cos θ cos θR + sin θ sin θR cos Δφ ≥ cut.
  return convolve_rows(src, dir, lobe, y0, y1, [&](double theta) -> std::pair<int, int> {
    const double denom = std::sin(theta) * st_r;
    double dphi = kPi;
    if (denom > 1e-12) {
      const double c = (cut - std::cos(theta) * ct_r) / denom;
      if (c > 1.0) return {0, 0};
      if (c > -1.0) dphi = std::acos(c);
    }
    if (dphi >= kPi) return {0, row};
    const double centre = (phi_r / (2.0 * kPi) + 0.5) * row - 0.5;  // sub-column index at φR
    const double half = dphi / (2.0 * kPi) * row;
    const int first = int(std::floor(centre - half)), last = int(std::ceil(centre + half));
    return {first, std::min(last - first + 1, row)};
  });
}

glm::dvec3 convolve_source_brute(const LatLong& src, const glm::dvec3& direction, const Lobe& lobe) {
  if (lobe.is_mirror()) return sample_latlong(src, direction);
  const int row = src.width * subdivisions(src, lobe);
  return convolve_rows(src, glm::normalize(direction), lobe, 0, src.height - 1,
                       [&](double) { return std::pair<int, int>(0, row); });
}

std::vector<glm::dvec3> exact_lookups(const LatLong& source, const std::vector<Lookup>& lookups,
                                      const FilterOptions& o) {
  std::vector<glm::dvec3> out(lookups.size());
  parallel_for(lookups.size(), o.threads, [&](size_t i) {
    out[i] = convolve_source(source, lookups[i].direction, Lobe{o.lobe, gloss_exponent(lookups[i].gloss, o)});
  });
  return out;
}

cube::Chain exact_center_chain(const LatLong& source, int size, int levels, const FilterOptions& o) {
  cube::Chain chain = cube::make_chain(size, levels);
  chain.levels[0] = latlong_to_cube(source, size);
  for (int l = 1; l < levels; ++l) {
    cube::Level& out = chain.levels[size_t(l)];
    const int n = out.size;
    const Lobe lobe = level_lobe(l, levels, o);
    parallel_for(size_t(6) * size_t(n) * size_t(n), o.threads, [&](size_t t) {
      const int f = int(t / (size_t(n) * size_t(n))), j = int(t / size_t(n) % size_t(n)), i = int(t % size_t(n));
      out.at(f, i, j) = glm::vec4(glm::vec3(convolve_source(source, cube::texel_direction(f, n, i, j), lobe)), 1.0f);
    });
  }
  return chain;
}

size_t gloss_band(double gloss) {
  for (size_t b = 1; b < kGlossBandEdges.size(); ++b)
    if (gloss < kGlossBandEdges[b]) return b - 1;
  return kGlossBands - 1;
}

BandErrors judge_chain(const cube::Chain& chain, const std::vector<Lookup>& lookups,
                       const std::vector<glm::dvec3>& truth, const Layout& layout) {
  struct Accum {
    double d2 = 0, r2 = 0;
    std::vector<std::pair<double, double>> pairs;  // (|got − ref|, |ref|)
  };
  std::array<Accum, kGlossBands> acc;
  for (size_t k = 0; k < lookups.size() && k < truth.size(); ++k) {
    const Lookup& l = lookups[k];
    const glm::dvec3 got(cube::sample_trilinear(chain, layout.level(l.gloss), l.direction));
    const glm::dvec3 d = got - truth[k];
    Accum& a = acc[gloss_band(l.gloss)];
    a.d2 += glm::dot(d, d);
    a.r2 += glm::dot(truth[k], truth[k]);
    a.pairs.emplace_back(glm::length(d), glm::length(truth[k]));
  }
  BandErrors out{};
  for (size_t b = 0; b < kGlossBands; ++b) {
    Accum& a = acc[b];
    BandError& e = out[b];
    e.lookups = a.pairs.size();
    if (a.pairs.empty()) continue;
    e.rel_rmse = a.r2 > 0 ? std::sqrt(a.d2 / a.r2) : (a.d2 == 0 ? 0.0 : std::numeric_limits<double>::infinity());
    const double noise = 1e-3 * std::sqrt(a.r2 / double(a.pairs.size()));
    std::vector<double> rel;
    rel.reserve(a.pairs.size());
    for (const auto& [err, ref] : a.pairs) rel.push_back(ref + noise > 0 ? err / (ref + noise) : (err > 0 ? 1.0 : 0.0));
    const size_t at = std::min(rel.size() - 1, size_t(std::ceil(0.99 * double(rel.size()))) - 1);
    std::nth_element(rel.begin(), rel.begin() + std::ptrdiff_t(at), rel.end());
    e.p99 = rel[at];
  }
  return out;
}

LookupTruth lookup_truth(const LatLong& source, LookupSets lookups, const FilterOptions& o) {
  LookupTruth t;
  t.uniform = exact_lookups(source, lookups.uniform, o);
  t.near_peak = exact_lookups(source, lookups.near_peak, o);
  t.lookups = std::move(lookups);
  return t;
}

LayoutFloor layout_floor(const LatLong& source, const LookupTruth& truth, int size, const FilterOptions& o) {
  LayoutFloor f;
  f.layout = chain_layout(o, o.layout ? o.layout->levels() : cube::max_levels(size));
  FilterOptions fo = o;
  fo.layout = f.layout;
  f.chain = exact_center_chain(source, size, f.layout.levels(), fo);
  f.uniform = judge_chain(f.chain, truth.lookups.uniform, truth.uniform, f.layout);
  f.near_peak = judge_chain(f.chain, truth.lookups.near_peak, truth.near_peak, f.layout);
  return f;
}

EndToEnd judge_against(const cube::Chain& chain, const LookupTruth& truth, const LayoutFloor& floor) {
  EndToEnd e;
  e.uniform = judge_chain(chain, truth.lookups.uniform, truth.uniform, floor.layout);
  e.near_peak = judge_chain(chain, truth.lookups.near_peak, truth.near_peak, floor.layout);
  e.floor_uniform = floor.uniform;
  e.floor_near_peak = floor.near_peak;
  return e;
}

EndToEnd judge_end_to_end(const cube::Chain& chain, const LatLong& source, const LookupSets& lookups,
                          const FilterOptions& o) {
  FilterOptions fo = o;
  fo.layout = chain_layout(o, chain.level_count());
  const LookupTruth truth = lookup_truth(source, lookups, fo);
  return judge_against(chain, truth, layout_floor(source, truth, chain.size(), fo));
}

}  // namespace glint::bake
