// integrate_lobe: importance sampling of the normalised Phong lobe, cut by
// the surface's hemisphere. See raytracer.hpp for the exact definition.
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "glint/base/basis.hpp"
#include "glint/truth/raytracer.hpp"
#include "random.hpp"

namespace glint::truth {
namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

glm::dvec3 unit_or_throw(const glm::dvec3& v, const char* name) {
  double len = glm::length(v);
  if (!finite(v) || !(len > 0.0) || !std::isfinite(len))
    throw std::invalid_argument(std::string("glint::truth::integrate_lobe: ") + name +
                                " must be a finite, non-zero vector");
  return v / len;
}


}  // namespace

LobeEstimate integrate_lobe(const glm::dvec3& R, const glm::dvec3& normal, double n, int samples, uint64_t seed,
                            const std::function<glm::dvec3(const glm::dvec3& direction)>& radiance) {
  if (!(n >= 0.0)) throw std::invalid_argument("glint::truth::integrate_lobe: n must be >= 0, got " + std::to_string(n));
  if (samples < 1)
    throw std::invalid_argument("glint::truth::integrate_lobe: samples must be >= 1, got " + std::to_string(samples));
  if (!radiance) throw std::invalid_argument("glint::truth::integrate_lobe: no radiance function");
  const glm::dvec3 r = unit_or_throw(R, "R");
  const glm::dvec3 nrm = unit_or_throw(normal, "normal");

  LobeEstimate out;
  if (std::isinf(n)) {  // the mirror limit
    out.mean = radiance(r);
    out.samples = 1;
    out.accepted = 1;
    return out;
  }

  glm::dvec3 t, b;
  orthonormal_basis(r, t, b);
  detail::Pcg32 rng(seed);
  const double exponent = 1.0 / (n + 1.0);
  // Welford's running mean and sum of squared deviations, per channel.
  glm::dvec3 mean(0.0), m2(0.0);
  int k = 0;
  for (int i = 0; i < samples; ++i) {
    const double u = 1.0 - rng.uniform();  // (0, 1]
    const double phi = 2.0 * std::numbers::pi * rng.uniform();
    // cos θ = u^(1/(n+1)); 1 − cos θ through expm1 keeps sin θ accurate for huge n.
    const double x = std::log(u) * exponent;
    const double cos_theta = std::exp(x);
    const double one_minus = -std::expm1(x);
    const double sin_theta = std::sqrt(std::max(0.0, one_minus * (1.0 + cos_theta)));
    const glm::dvec3 w = sin_theta * std::cos(phi) * t + sin_theta * std::sin(phi) * b + cos_theta * r;
    if (!(glm::dot(w, nrm) > 0.0)) continue;
    const glm::dvec3 value = radiance(w);
    ++k;
    const glm::dvec3 delta = value - mean;
    mean += delta / double(k);
    m2 += delta * (value - mean);
  }
  out.samples = samples;
  out.accepted = k;
  if (k == 0) {
    out.mean = radiance(r);  // the whole lobe is below the surface: defined as L(R)
    return out;
  }
  out.mean = mean;
  if (k == 1) {
    out.standard_error = glm::dvec3(std::numeric_limits<double>::infinity());
    return out;
  }
  out.standard_error = glm::sqrt(m2 / double(k - 1) / double(k));
  return out;
}

}  // namespace glint::truth
