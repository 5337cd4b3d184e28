#include "glint/baker/synthetic.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glint/cubemap/cube.hpp"

namespace glint::bake {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Sub-texels per side where a texel may touch the disc's rim. They split the
// texel into equal areas (uniform in φ and cos θ), so the covered fraction
// is the disc's share of the texel's solid angle.
constexpr int kCoverageSamples = 32;

struct Sun {
  const char* name;
  glm::dvec3 direction;
};

// Every synthetic map: names (after kSyntheticPrefix) and sun directions.
const std::vector<Sun>& suns() {
  static const std::vector<Sun> all = {
      {"sun-centre", {0.0, 0.0, -1.0}},
      {"sun-edge", glm::normalize(glm::dvec3(1.0, 1.0, 0.0))},
      {"sun-corner", glm::normalize(glm::dvec3(1.0, 1.0, 1.0))},
  };
  return all;
}

const Sun* find_sun(const std::string& name) {
  for (const Sun& s : suns())
    if (name == std::string(kSyntheticPrefix) + s.name) return &s;
  return nullptr;
}

}  // namespace

std::vector<std::string> synthetic_names() {
  std::vector<std::string> names;
  for (const Sun& s : suns()) names.push_back(std::string(kSyntheticPrefix) + s.name);
  return names;
}

bool is_synthetic(const std::string& path) { return path.rfind(kSyntheticPrefix, 0) == 0; }

std::optional<glm::dvec3> synthetic_sun_direction(const std::string& name) {
  if (const Sun* s = find_sun(name)) return s->direction;
  return std::nullopt;
}

glm::dvec3 synthetic_sky(const glm::dvec3& direction) {
  const double t = 0.5 + 0.25 * (1.0 + glm::normalize(direction).y);  // 0.5 .. 1
  return t * glm::dvec3(0.9, 0.95, 1.0);
}

bool synthetic_latlong(const std::string& name, LatLong& out, std::string& error) {
  const Sun* sun = find_sun(name);
  if (!sun) {
    std::string known;
    for (const std::string& n : synthetic_names()) known += (known.empty() ? "" : ", ") + n;
    return error = fmt::format("{}: unknown synthetic map (known: {})", name, known), false;
  }
  const int w = kSyntheticWidth, h = kSyntheticWidth / 2;
  out = LatLong{w, h, std::vector<glm::vec3>(size_t(w) * size_t(h)), 0, 0};
  const double radius = 0.5 * kSunDiameterDegrees * kPi / 180.0, cos_radius = std::cos(radius);
  const double dtheta = kPi / h, dphi = 2.0 * kPi / w;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double theta = (y + 0.5) * dtheta;
      const glm::dvec3 d = cube::latlong_direction((x + 0.5) / w, (y + 0.5) / h);
      double coverage = 0.0;
      // Only texels whose centre lies within the disc's radius plus the
      // texel's diagonal can touch it.
      const double diagonal = std::hypot(dtheta, std::sin(theta) * dphi);
      if (std::acos(std::clamp(glm::dot(d, sun->direction), -1.0, 1.0)) < radius + diagonal) {
        const double ca = std::cos(y * dtheta), cb = std::cos((y + 1) * dtheta);
        int hits = 0;
        for (int sy = 0; sy < kCoverageSamples; ++sy)
          for (int sx = 0; sx < kCoverageSamples; ++sx) {
            const double c = ca + (cb - ca) * (sy + 0.5) / kCoverageSamples;
            const glm::dvec3 s = cube::latlong_direction((x + (sx + 0.5) / kCoverageSamples) / w,
                                                         std::acos(std::clamp(c, -1.0, 1.0)) / kPi);
            hits += glm::dot(s, sun->direction) >= cos_radius;
          }
        coverage = double(hits) / (kCoverageSamples * kCoverageSamples);
      }
      out.pixels[size_t(y) * size_t(w) + size_t(x)] = glm::vec3(synthetic_sky(d) + coverage * glm::dvec3(kSunRadiance));
    }
  return true;
}

}  // namespace glint::bake
