#include "glint/probes/truth.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "glint/base/thread_pool.hpp"
#include "glint/probes/environment.hpp"

namespace glint::probes {
namespace {

// Rays start this far along their direction (metres): past the surface
// they leave, short of anything a room holds.
constexpr double kRayOffset = 1e-4;

// The local part of a reflective draw: its own features without reflection.
Features local_part(Features f) {
  f.reflection = ReflectionMode::off;
  f.correction = CorrectionKind::none;
  f.depth_steps = 0;
  f.distance_blur = false;
  return f;
}

glm::dvec3 shade_local(const SceneDraw& d, const Features& f, const glm::dvec3& eye, const reference::PixelInputs& px) {
  return f.has_local() ? shade_point(d, f, eye, px) : glm::dvec3(0.0);
}

// A reflective pixel as the shader mixes it (method §5): its local terms
// against the environment radiance `env` by the reflectance.
glm::dvec3 mix_reflection(const SceneDraw& d, const glm::dvec3& eye, const reference::PixelInputs& px,
                          const glm::dvec3& env) {
  const double k = std::clamp(d.values.reflectance, 0.0, 1.0);
  return shade_local(d, local_part(d.features), eye, px) * (1.0 - k) + env * k;
}

reference::PixelInputs pixel_inputs(const SceneFrame& f, size_t i) {
  return {glm::dvec3(f.position.pixels[i]), glm::dvec3(f.normal.pixels[i]),
          glm::dvec2(f.uv.pixels[i].x, f.uv.pixels[i].y)};
}

}  // namespace

SceneTracer::SceneTracer(const ResolvedScene& rs, const cube::Chain* environment) : environment_(environment) {
  std::vector<truth::TriangleMesh> meshes;
  for (const auto& d : rs.draws) {
    if (d.is_view_object) continue;
    const scene::Instance& in = *d.instance;
    truth::TriangleMesh m;
    m.id = uint32_t(draws_.size());
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(in.world)));
    for (size_t i = 0; i < in.mesh->positions.size(); ++i) {
      m.positions.push_back(glm::vec3(in.world * glm::dvec4(glm::dvec3(in.mesh->positions[i]), 1.0)));
      m.normals.push_back(glm::vec3(normal_matrix * glm::dvec3(in.mesh->normals[i])));
    }
    m.uvs = in.mesh->uvs;
    m.indices = in.mesh->indices;
    meshes.push_back(std::move(m));
    draws_.push_back(&d);
  }
  tracer_ = std::make_unique<truth::RayTracer>(meshes);
}

std::optional<truth::Hit> SceneTracer::trace(const glm::dvec3& origin, const glm::dvec3& dir) const {
  return tracer_->trace(origin, dir, kRayOffset);
}

glm::dvec3 SceneTracer::shade(const glm::dvec3& origin, const truth::Hit& hit) const {
  return local_color(*draws_[hit.mesh_id], origin, {hit.position, hit.normal, hit.uv});
}

glm::dvec3 SceneTracer::radiance(const glm::dvec3& origin, const glm::dvec3& dir) const {
  const auto hit = trace(origin, dir);
  return hit ? shade(origin, *hit) : background(dir);  // as the capture's background
}

glm::dvec3 SceneTracer::background(const glm::dvec3& dir) const { return environment_radiance(environment_, dir); }

TruthImage render_truth(const SceneTracer& tracer, const std::vector<DrawItem>& draws, const SceneFrame& frame,
                        const FrameView& view, const TruthOptions& o) {
  const int w = frame.color.width, h = frame.color.height;
  TruthImage out;
  out.color = ImageRGBA{w, h, std::vector<glm::vec4>(size_t(w) * size_t(h), glm::vec4(0.0f))};
  out.hit = out.color;
  out.std_error = out.color;
  parallel_for(size_t(w) * size_t(h), o.threads, [&](size_t i) {
    const int k = frame.draw[i];
    if (k < 0) return;
    const SceneDraw& d = *draws[size_t(k)].draw;
    const reference::PixelInputs px = pixel_inputs(frame, i);
    if (!d.reflective()) {
      out.color.pixels[i] = glm::vec4(glm::vec3(shade_local(d, d.features, view.eye, px)), 1.0f);
      return;
    }
    // The mirror direction with the reference's fallbacks for degenerate
    // normals and eyes.
    const glm::dvec3 P = px.position;
    const reference::SurfaceFrame s = reference::surface_frame(view.eye, P, px.normal, true);
    const glm::dvec3 R = reference::mirror_direction(s);
    const auto hit = tracer.trace(P, R);
    glm::dvec3 env = hit ? tracer.shade(P, *hit) : tracer.background(R);
    if (hit) out.hit.pixels[i] = glm::vec4(glm::vec3(hit->position), 1.0f);
    if (d.features.reflection == ReflectionMode::blurred) {
      const double n = GlossMapping{}.exponent(std::clamp(d.values.gloss, 0.0, 1.0));
      const truth::LobeEstimate e = truth::integrate_lobe(
          R, s.N, n, o.samples, o.seed * 0x9e3779b97f4a7c15ull + i,
          [&](const glm::dvec3& dir) { return tracer.radiance(P, dir); });
      env = e.mean;
      out.std_error.pixels[i] = glm::vec4(glm::vec3(e.standard_error), 1.0f);
    }
    out.color.pixels[i] = glm::vec4(glm::vec3(mix_reflection(d, view.eye, px, env)), 1.0f);
  });
  return out;
}

ImageRGBA render_floor(const std::vector<DrawItem>& draws, const SceneFrame& frame, const TruthImage& truth,
                       const FrameView& view) {
  ImageRGBA out = truth.color;
  for (size_t i = 0; i < out.pixels.size(); ++i) {
    const int k = frame.draw[i];
    if (k < 0 || !draws[size_t(k)].draw->reflective() || !draws[size_t(k)].environment) continue;
    const DrawItem& item = draws[size_t(k)];
    const SceneDraw& d = *item.draw;
    const reference::PixelInputs px = pixel_inputs(frame, i);
    const glm::dvec3 R = reference::mirror_direction(reference::surface_frame(view.eye, px.position, px.normal, true));
    const glm::vec4 hit = truth.hit.pixels[i];
    const glm::dvec3 dir = hit.w == 1.0f ? glm::dvec3(hit) - item.probe.center : R;
    const double lod = d.features.reflection == ReflectionMode::blurred
                           ? item.environment->gloss_lod().level(std::clamp(d.values.gloss, 0.0, 1.0))
                           : 0.0;
    const glm::dvec3 env = glm::dvec3(cube::sample_trilinear(*item.environment, lod, dir));
    out.pixels[i] = glm::vec4(glm::vec3(mix_reflection(d, view.eye, px, env)), 1.0f);
  }
  return out;
}

}  // namespace glint::probes
