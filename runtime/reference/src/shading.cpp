#include "glint/reference/shading.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace glint::reference {
namespace {

constexpr double kTiny = 1e-30;  // below this a squared length counts as zero

bool usable(const glm::dvec3& v) { return glm::dot(v, v) > kTiny; }
glm::dvec3 unit_or(const glm::dvec3& v, const glm::dvec3& fallback) {
  return usable(v) ? glm::normalize(v) : fallback;
}

}  // namespace

double lobe_power(double x, double n) {
  if (n <= 0.0) return 1.0;
  if (x <= 0.0) return 0.0;
  return std::pow(std::min(x, 1.0), n);
}

glm::dvec3 correct_sphere(const glm::dvec3& P, const glm::dvec3& R, const glm::dvec3& C, double radius) {
  // |P + tR - C| = r, far root. Work relative to the radius so huge proxies
  // stay finite; outside the sphere the correction does not apply.
  const glm::dvec3 D = (P - C) / radius;
  const double c = glm::dot(D, D) - 1.0;
  if (c > 0.0) return R;
  const double b = glm::dot(D, R);
  const double t = -b + std::sqrt(std::max(b * b - c, 0.0));
  const glm::dvec3 hit = D + t * R;  // (P + tR - C) / r
  return usable(hit) ? hit : R;
}

glm::dvec3 correct_box(const glm::dvec3& P, const glm::dvec3& R, const glm::dvec3& C, const glm::dvec3& bmin,
                       const glm::dvec3& bmax) {
  for (int a = 0; a < 3; ++a)
    if (P[a] < bmin[a] || P[a] > bmax[a]) return R;  // outside the room: no correction
  // Exit distance: the nearest of the three slabs the ray leaves through.
  // Axes the ray does not move along never bound it (no 0 * inf).
  double t = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (R[a] > 0.0) t = std::min(t, (bmax[a] - P[a]) / R[a]);
    if (R[a] < 0.0) t = std::min(t, (bmin[a] - P[a]) / R[a]);
  }
  if (!std::isfinite(t)) return R;
  t = std::max(t, 0.0);
  const glm::dvec3 hit = P + t * R - C;
  return usable(hit) ? hit : R;
}

glm::dvec3 shade(const Features& f, const MaterialValues& m, const Scene& scene, const PixelInputs& px,
                 const TextureLookup& texture) {
  const glm::dvec3 P = px.position;
  // Degenerate vectors (docs/shading.md): a zero normal faces the eye, an eye
  // on the surface looks along the normal, both at once: +Y.
  const glm::dvec3 up(0.0, 1.0, 0.0);
  const glm::dvec3 n_or_up = unit_or(px.normal, up);
  const glm::dvec3 V = unit_or(scene.eye - P, n_or_up);
  // Variants without an eye fall back to +Y directly (they have no V).
  const glm::dvec3 N = f.needs_eye() ? unit_or(px.normal, V) : n_or_up;
  // Relaxed variants keep every colour in fp16's finite range at the same
  // points the generated shader does (docs/shading.md).
  const bool relaxed = f.precision == Precision::relaxed;
  auto limit = [&](const glm::dvec3& c) { return relaxed ? glm::clamp(c, glm::dvec3(0.0), glm::dvec3(65504.0)) : c; };

  auto term_color = [&](Term t) {
    glm::dvec3 c = m.color[size_t(t)];
    if (f.is_textured(t) && texture) c *= texture(t, px.uv);
    return c;
  };

  const bool local = f.has(Term::ambient) || f.has(Term::diffuse) || f.has(Term::specular) || f.has(Term::emissive);
  glm::dvec3 sum(0.0);
  if (f.has(Term::ambient)) sum = limit(sum + limit(term_color(Term::ambient) * m.intensity[0]));  // §1: C_a I_a
  const glm::dvec3 c_diffuse = limit(term_color(Term::diffuse) * m.intensity[1]);
  const glm::dvec3 c_specular = limit(term_color(Term::specular) * m.intensity[2]);
  for (int i = 0; i < f.lights && i < int(scene.lights.size()); ++i) {
    const PointLight& light = scene.lights[size_t(i)];
    const glm::dvec3 L = unit_or(light.position - P, N);
    if (f.has(Term::diffuse))  // §1: C_d I_d max(N.L, 0)
      sum = limit(sum + limit(c_diffuse * light.diffuse * std::max(glm::dot(N, L), 0.0)));
    if (f.has(Term::specular)) {  // §1: C_s I_s max(R.L, 0)^n, no N.L gate
      double lobe;
      if (f.model == SpecularModel::phong) {
        const glm::dvec3 R = -V + 2.0 * glm::dot(N, V) * N;  // reflect(-V, N)
        lobe = lobe_power(std::max(glm::dot(R, L), 0.0), m.power);
      } else {
        const glm::dvec3 H = unit_or(L + V, L);
        lobe = lobe_power(std::max(glm::dot(N, H), 0.0), m.power);
      }
      sum = limit(sum + limit(c_specular * light.specular * lobe));
    }
  }
  glm::dvec3 c_local = sum;
  if (f.has(Term::emissive)) c_local = glm::max(limit(term_color(Term::emissive)), sum);  // §1: component-wise max

  if (f.reflection == ReflectionMode::off || !scene.environment) return limit(c_local);

  // §2: mirror direction of the incident ray, in world space.
  const glm::dvec3 I = -V;
  glm::dvec3 R = I - 2.0 * glm::dot(N, I) * N;
  // §3: corrected lookup.
  if (f.correction == CorrectionKind::sphere) R = correct_sphere(P, R, m.probe_center, m.sphere_radius);
  if (f.correction == CorrectionKind::box) R = correct_box(P, R, m.probe_center, m.box_min, m.box_max);
  // §4 / §7: gloss g samples level (1 - g)(L - 1), trilinear.
  const int levels = scene.environment->level_count();
  const double gloss = std::clamp(m.gloss, 0.0, 1.0);
  const double lod = f.reflection == ReflectionMode::blurred ? (1.0 - gloss) * std::max(levels - 1, 0) : 0.0;
  const glm::dvec3 env = limit(glm::dvec3(cube::sample_trilinear(*scene.environment, lod, R)));
  // §5: mix by reflectance; without local terms the local colour is 0.
  const double k = std::clamp(m.reflectance, 0.0, 1.0);
  return limit(local ? c_local * (1.0 - k) + env * k : env * k);
}

}  // namespace glint::reference
