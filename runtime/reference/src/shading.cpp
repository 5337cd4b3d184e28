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

namespace {

// The cube lookup needs only a direction; a (near) zero vector has none.
glm::dvec3 direction_or(const glm::dvec3& v, const glm::dvec3& fallback) { return usable(v) ? v : fallback; }

// Distance from P' (inside the box) to where the unit ray leaves it. Axes the
// ray does not move along (±0) never bound it, so no 0 * inf.
double box_exit(const glm::dvec3& Pc, const glm::dvec3& R, const glm::dvec3& bmin, const glm::dvec3& bmax) {
  double t = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (R[a] > 0.0) t = std::min(t, (bmax[a] - Pc[a]) / R[a]);
    if (R[a] < 0.0) t = std::min(t, (bmin[a] - Pc[a]) / R[a]);
  }
  return std::isfinite(t) ? std::max(t, 0.0) : 0.0;  // a unit R always has a bounding axis
}

}  // namespace

Corrected correct_offset(const glm::dvec3& P, const glm::dvec3& R, const glm::dvec3& C, double d) {
  Corrected c;
  c.hit = P + d * R;
  c.t = d;
  c.direction = direction_or((P - C) + d * R, R);
  return c;
}

Corrected correct_sphere(const glm::dvec3& P, const glm::dvec3& R, const glm::dvec3& C, double radius) {
  // Work in units of the radius so huge proxies stay finite. A point outside
  // the sphere starts from its nearest point on it, which keeps R'
  // continuous as P leaves the sphere.
  const double r = std::max(radius, 1e-30);
  glm::dvec3 D = (P - C) / r;
  const double len2 = glm::dot(D, D);
  if (len2 > 1.0) D /= std::sqrt(len2);
  const double b = glm::dot(D, R);
  // Far root, |R| = 1; >= 0 also where rounding put D a hair outside.
  const double t = std::max(-b + std::sqrt(std::max(b * b - (glm::dot(D, D) - 1.0), 0.0)), 0.0);
  const glm::dvec3 h = D + t * R;  // (X - C) / r
  Corrected c;
  c.hit = C + r * h;
  c.t = r * t;
  c.direction = direction_or(h, R);
  return c;
}

Corrected correct_box(const glm::dvec3& P, const glm::dvec3& R, const glm::dvec3& C, const glm::dvec3& bmin,
                      const glm::dvec3& bmax) {
  // A point outside the room starts from its nearest point on the box, so a
  // face, and just outside it, behave as the face does.
  const glm::dvec3 Pc = glm::clamp(P, bmin, bmax);
  Corrected c;
  c.t = box_exit(Pc, R, bmin, bmax);
  c.hit = Pc + c.t * R;
  c.direction = direction_or(c.hit - C, R);
  return c;
}

Corrected correct_depth(const glm::dvec3& P, const glm::dvec3& R, const ProbeValues& probe, int steps) {
  const glm::dvec3 C = probe.center;
  Corrected c = correct_box(P, R, C, probe.box_min, probe.box_max);
  if (!probe.inverse_distance || probe.inverse_distance->levels.empty()) return c;
  const cube::Level& cube = probe.inverse_distance->levels[0];
  const glm::dvec3 Pc = glm::clamp(P, probe.box_min, probe.box_max);
  auto w_at = [&](const glm::dvec3& XC) { return cube::sample_bilinear(cube, direction_or(XC, R)).r; };
  // f < 0 in front of the captured surface (seen from C), > 0 behind it.
  auto f = [&](double t) {
    const glm::dvec3 XC = Pc + t * R - C;
    return glm::length(XC) * w_at(XC) - 1.0;
  };
  // A linear search over `steps` evenly spaced points from P to the box exit
  // finds the first point behind the captured surface; P itself counts as in
  // front (the camera sees it, and f's sign there is a rounding decision).
  // Regula falsi then refines that bracket, and the hit is the latest
  // iterate, which a sign decision at f ~ 0 (fp32 against double) cannot
  // move far. With no point behind, the box exit stands.
  const double tb = c.t;
  double t = tb;
  if (steps > 0) {
    double t0 = 0.0, f0 = -1.0, t1 = tb, f1 = 0.0;
    bool bracket = false;
    for (int i = 1; i <= steps; ++i) {
      const double ti = tb * double(i) / double(steps), fi = f(ti);
      if (fi >= 0.0) {
        t1 = ti, f1 = fi, bracket = true;
        break;
      }
      t0 = ti, f0 = fi;
    }
    if (bracket) {
      t = t1;
      double ft = f1;
      for (int i = 0; i < steps; ++i) {
        if (std::abs(f1 - f0) < 1e-6) break;
        t = std::clamp(t0 - f0 * (t1 - t0) / (f1 - f0), t0, t1);
        ft = f(t);
        if (ft < 0.0) t0 = t, f0 = ft;
        else t1 = t, f1 = ft;
      }
      // Ends that do not meet mark an occlusion edge seen from C, where the
      // captured distance jumps: not a surface, so the box hit stands.
      if (std::abs(ft) > kDepthSurfaceTolerance) t = tb;
    }
  }
  c.t = t;
  c.hit = Pc + t * R;
  c.direction = direction_or(c.hit - C, R);
  if (w_at(c.hit - C) <= 0.0) {  // nothing was hit there: the sky is at infinity
    c.direction = R;
    c.at_infinity = true;
  }
  return c;
}

Corrected correct(const Features& f, const glm::dvec3& P, const glm::dvec3& R, const ProbeValues& probe) {
  switch (f.correction) {
    case CorrectionKind::none: break;
    case CorrectionKind::offset: return correct_offset(P, R, probe.center, probe.offset_distance);
    case CorrectionKind::sphere: return correct_sphere(P, R, probe.center, probe.radius);
    case CorrectionKind::box: return correct_box(P, R, probe.center, probe.box_min, probe.box_max);
    case CorrectionKind::depth: return correct_depth(P, R, probe, f.depth_steps);
  }
  Corrected c;
  c.direction = R;
  c.at_infinity = true;
  return c;
}

double hit_ratio(const Corrected& c, const glm::dvec3& C) {
  const double len = glm::length(c.hit - C);
  return c.at_infinity || len < 1e-6 ? 1.0 : c.t / len;
}

double distance_blur_level(double gloss, const GlossLod& lod, double ratio) {
  // n = 2^(10 g + 1) and a lobe width ~ n^-1/2: a hit r times as far from P
  // as from C needs g' = g - 0.2 log2(r) for the same footprint.
  const double g = std::clamp(gloss, 0.0, 1.0) - kDistanceBlurGlossPerOctave * std::log2(std::max(ratio, 1e-30));
  return lod.level(g);
}

SurfaceFrame surface_frame(const glm::dvec3& eye, const glm::dvec3& P, const glm::dvec3& normal, bool has_eye) {
  // Degenerate vectors (docs/shading.md): a zero normal faces the eye, an eye
  // on the surface looks along the normal, both at once: +Y.
  const glm::dvec3 up(0.0, 1.0, 0.0);
  const glm::dvec3 n_or_up = unit_or(normal, up);
  const glm::dvec3 V = unit_or(eye - P, n_or_up);
  // Variants without an eye fall back to +Y directly (they have no V).
  return {V, has_eye ? unit_or(normal, V) : n_or_up};
}

glm::dvec3 mirror_direction(const SurfaceFrame& s) {
  const glm::dvec3 I = -s.V;  // normalize(P - E)
  return I - 2.0 * glm::dot(s.N, I) * s.N;
}

glm::dvec3 shade(const Features& f, const MaterialValues& m, const Scene& scene, const PixelInputs& px,
                 const TextureLookup& texture) {
  const glm::dvec3 P = px.position;
  const auto [V, N] = surface_frame(scene.eye, P, px.normal, f.needs_eye());
  // Relaxed variants keep every colour in fp16's finite range at the same
  // points the generated shader does (docs/shading.md).
  const bool relaxed = f.precision == Precision::relaxed;
  auto limit = [&](const glm::dvec3& c) { return relaxed ? glm::clamp(c, glm::dvec3(0.0), glm::dvec3(65504.0)) : c; };

  auto term_color = [&](Term t) {
    glm::dvec3 c = m.color[size_t(t)];
    if (f.is_textured(t) && texture) c *= texture(t, px.uv);
    return c;
  };

  const bool local = f.has_local();
  glm::dvec3 sum(0.0);
  if (f.has(Term::ambient)) sum = limit(sum + limit(term_color(Term::ambient) * m.intensity[0]));  // §1: C_a I_a
  const glm::dvec3 c_diffuse = limit(term_color(Term::diffuse) * m.intensity[1]);
  const glm::dvec3 c_specular = limit(term_color(Term::specular) * m.intensity[2]);
  for (int i = 0; i < f.lights && i < int(scene.lights.size()); ++i) {
    const PointLight& light = scene.lights[size_t(i)];
    const glm::dvec3 L = unit_or(light.position - P, N);
    if (f.has(Term::diffuse))  // §1: C_d I_d max(N.L, 0)
      sum = limit(sum + limit(c_diffuse * light.diffuse * std::max(glm::dot(N, L), 0.0)));
    if (f.has(Term::specular)) {  // §1: C_s I_s max(R.L, 0)^n, and 0 when N.L <= 0
      double lobe;
      if (glm::dot(N, L) <= 0.0) {
        lobe = 0.0;  // a light behind the surface gives no highlight
      } else if (f.model == SpecularModel::phong) {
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
  glm::dvec3 R = mirror_direction({V, N});
  // §3: corrected lookup, from the draw's probe.
  const Corrected corrected = correct(f, P, R, scene.probe);
  if (f.correction != CorrectionKind::none) R = corrected.direction;
  // §4 / §7: gloss g samples the level the chain's table gives it (the
  // linear layout: (1 - g)(L - 1)), trilinear; the distance blur corrects g
  // by the hit's distances from P and from C.
  const GlossLod table = scene.environment->gloss_lod();
  const double gloss = std::clamp(m.gloss, 0.0, 1.0);
  double lod = f.reflection == ReflectionMode::blurred ? table.level(gloss) : 0.0;
  if (f.distance_blur) lod = distance_blur_level(gloss, table, hit_ratio(corrected, scene.probe.center));
  const glm::dvec3 env = limit(glm::dvec3(cube::sample_trilinear(*scene.environment, lod, R)));
  // §5: mix by reflectance; without local terms the local colour is 0.
  const double k = std::clamp(m.reflectance, 0.0, 1.0);
  return limit(local ? c_local * (1.0 - k) + env * k : env * k);
}

}  // namespace glint::reference
