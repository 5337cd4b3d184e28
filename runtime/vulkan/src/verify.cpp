#include "glint/runtime/verify.hpp"

#include <cmath>

#include <fmt/format.h>

namespace glint::vk {

Tolerance tolerance_for(Precision p) {
  // fp32: the GPU evaluates the same formulas in single precision against a
  // double reference; the sample library's worst error on lavapipe is
  // 1.3e-5, so 1e-4 leaves room for other drivers' filtering and
  // transcendental precision while a real shading error (>= 1e-2) fails.
  // relaxed: mediump may run in fp16 (11-bit significand, 4.9e-4 relative
  // per step) on real hardware; ~10 rounding steps give 5e-3.
  if (p == Precision::full) return {1e-4, 1e-4};
  return {5e-3, 5e-3};
}

std::string Comparison::summary() const {
  return fmt::format("{} px, max abs {:.3g}, max rel {:.3g}, RMSE {:.3g}, PSNR {:.1f} dB, {} over tolerance{}{}", pixels,
                     max_abs, max_rel, rmse, psnr, over, non_finite ? fmt::format(", {} NaN/Inf", non_finite) : "",
                     coverage_mismatch ? fmt::format(", {} pixels covered by one pass only", coverage_mismatch) : "");
}

glm::dvec3 sample_texture(const ImageRGBA& img, const glm::dvec2& uv) {
  const double x = uv.x * img.width - 0.5, y = uv.y * img.height - 0.5;
  const double fx0 = std::floor(x), fy0 = std::floor(y);
  const double ax = x - fx0, ay = y - fy0;
  auto wrap = [](long v, int n) { return int(((v % n) + n) % n); };
  auto at = [&](long i, long j) { return glm::dvec3(img.at(wrap(i, img.width), wrap(j, img.height))); };
  const long i0 = long(fx0), j0 = long(fy0);
  return (1 - ax) * (1 - ay) * at(i0, j0) + ax * (1 - ay) * at(i0 + 1, j0) + (1 - ax) * ay * at(i0, j0 + 1) +
         ax * ay * at(i0 + 1, j0 + 1);
}

Comparison compare(const Frame& frame, const Draw& draw, const Features& features, Tolerance tol, ImageRGBA* heat) {
  Comparison c;
  // The reference gets the inputs the GPU received: uniforms are fp32, so
  // round them the same way (a grazing light's N.L depends on it).
  auto f32 = [](const glm::dvec3& v) { return glm::dvec3(glm::vec3(v)); };
  reference::Scene scene;
  scene.eye = f32(draw.eye());
  scene.lights = draw.lights;
  for (auto& l : scene.lights) l = {f32(l.position), f32(l.diffuse), f32(l.specular)};
  scene.environment = draw.environment;
  scene.probe = draw.probe;
  scene.probe.center = f32(scene.probe.center);
  scene.probe.box_min = f32(scene.probe.box_min);
  scene.probe.box_max = f32(scene.probe.box_max);
  scene.probe.radius = double(float(scene.probe.radius));
  scene.probe.offset_distance = double(float(scene.probe.offset_distance));
  reference::MaterialValues material = draw.material;
  for (auto& color : material.color) color = f32(color);
  for (auto& i : material.intensity) i = double(float(i));
  material.power = double(float(material.power));
  material.reflectance = double(float(material.reflectance));
  material.gloss = double(float(material.gloss));
  reference::TextureLookup lookup = [&](Term t, const glm::dvec2& uv) {
    const ImageRGBA* img = draw.textures[size_t(t)];
    return img ? sample_texture(*img, uv) : glm::dvec3(1.0);
  };
  if (heat) *heat = ImageRGBA{frame.color.width, frame.color.height,
                              std::vector<glm::vec4>(frame.color.pixels.size(), glm::vec4(0.0f))};
  double sum_sq = 0.0, peak = 0.0;
  for (int y = 0; y < frame.color.height; ++y)
    for (int x = 0; x < frame.color.width; ++x) {
      const glm::vec4 pos = frame.position.at(x, y), gpu = frame.color.at(x, y);
      // The variant must draw exactly the pixels the AOV pass covers.
      if ((pos.w == 1.0f) != (gpu.a != 0.0f)) ++c.coverage_mismatch;
      if (pos.w != 1.0f || gpu.a == 0.0f) continue;
      reference::PixelInputs px{glm::dvec3(pos), glm::dvec3(frame.normal.at(x, y)),
                                glm::dvec2(frame.uv.at(x, y).x, frame.uv.at(x, y).y)};
      const glm::dvec3 ref = reference::shade(features, material, scene, px, lookup);
      ++c.pixels;
      bool bad = false;
      double pixel_err = 0.0;
      for (int ch = 0; ch < 3; ++ch) {
        const double g = gpu[ch], r = ref[ch];
        if (!std::isfinite(g)) {
          ++c.non_finite;
          bad = true;
          pixel_err = INFINITY;  // shows as the hottest pixel in the heat map
          continue;
        }
        const double e = std::abs(g - r);
        pixel_err = std::max(pixel_err, e);
        c.max_abs = std::max(c.max_abs, e);
        c.max_rel = std::max(c.max_rel, e / std::max(std::abs(r), 1e-3));
        sum_sq += e * e;
        peak = std::max(peak, std::abs(r));
        if (e > tol.abs + tol.rel * std::abs(r)) bad = true;
      }
      c.over += bad;
      if (heat) heat->at(x, y) = glm::vec4(float(pixel_err), float(pixel_err), float(pixel_err), 1.0f);
    }
  if (c.pixels) {
    c.rmse = std::sqrt(sum_sq / double(3 * c.pixels));
    c.psnr = c.rmse > 0 ? 20.0 * std::log10(std::max(peak, 1e-6) / c.rmse) : INFINITY;
  }
  return c;
}

reference::MaterialValues material_values(const Material& m) {
  reference::MaterialValues v;
  const LightTerm* terms[3] = {&m.ambient, &m.diffuse, &m.specular};
  for (int t = 0; t < 3; ++t) {
    v.color[size_t(t)] = m.value(terms[t]->color);
    v.intensity[size_t(t)] = m.value(terms[t]->intensity);
  }
  v.color[3] = m.value(m.emissive);
  v.power = m.value(m.power);
  v.reflectance = m.reflection.present ? m.value(m.reflection.reflectance) : 0.0;
  v.gloss = m.value(m.reflection.gloss);
  return v;
}

reference::MaterialValues material_values(const Material& m, const std::map<std::string, glm::dvec3>& params) {
  Material with = m;
  for (Param& p : with.params)
    if (auto it = params.find(p.name); it != params.end()) p.default_value = it->second;
  return material_values(with);
}

}  // namespace glint::vk
