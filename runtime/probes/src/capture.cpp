#include "glint/probes/capture.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "glint/probes/environment.hpp"
#include "glint/runtime/scene_renderer.hpp"

namespace glint::probes {
namespace {

std::string vec_text(const glm::dvec3& v) { return fmt::format("{} {} {}", v.x, v.y, v.z); }

}  // namespace

std::vector<Features> capture_variants(const ResolvedScene& rs, int bounces) {
  std::vector<Features> out;
  for (const auto& d : rs.draws) {
    if (d.is_view_object) continue;
    const Features local = capture_features(d);
    if (d.reflective() && bounces > 0) out.push_back(d.features);
    if (local.has_local()) out.push_back(local);
  }
  return out;
}

uint64_t capture_bytes(int face_size) {
  const uint64_t s = uint64_t(std::max(face_size, 1));
  return 192 * 6 * s * s + (uint64_t(64) << 20);
}

int chain_levels(const CaptureOptions& o, int face_size) {
  if (o.levels > 0) return o.levels;
  return o.filter.layout ? o.filter.layout->levels() : cube::max_levels(face_size);
}

Capture capture_probe(FrameRenderer& renderer, const ResolvedScene& rs, const VariantSet& variants,
                      const scene::Probe& probe, const CaptureOptions& o) {
  const int size = o.face_size > 0 ? o.face_size : probe.face_size;
  const int levels = chain_levels(o, size);
  if (levels > cube::max_levels(size))
    throw std::runtime_error(fmt::format("{} levels exceed the {} a {}² chain has", levels, cube::max_levels(size), size));
  const reference::ProbeValues probe_v = probe_values(probe);
  // Clip planes that hold the whole scene from C.
  // An object probe leaves its own object out.
  auto captured_draw = [&](const SceneDraw& d) { return !d.is_view_object && !probe.leaves_out(*d.instance); };
  std::vector<SceneDraw> captured;
  for (const auto& d : rs.draws)
    if (captured_draw(d)) captured.push_back(d);
  const ClipPlanes clip = clip_planes(bounds_of(captured), probe.center);
  Capture cap;
  std::array<std::vector<bool>, 6> covered;  // pass 0's coverage, for every bounce
  cap.inverse_distance = cube::make_chain(size, 1);
  cube::Chain previous;  // the last bounce's chain, seen by reflective draws
  const int passes = 1 + std::max(0, o.bounces);
  for (int pass = 0; pass < passes; ++pass) {
    std::vector<DrawItem> items;
    for (const auto& d : rs.draws) {
      if (!captured_draw(d)) continue;
      DrawItem it;
      it.draw = &d;
      if (d.reflective() && pass > 0) {
        it.variant = &variants.at(d.features);
        it.environment = &previous;
        it.probe = d.probe ? probe_values(*d.probe) : probe_v;
        it.probe.inverse_distance = &cap.inverse_distance;
      } else {
        const Features local = capture_features(d);
        // A surface with no local term at all (a folded mirror has none
        // left) shows black in the capture: it is not drawn.
        if (!local.has_local()) continue;
        it.variant = &variants.at(local);
      }
      items.push_back(it);
    }
    cube::Level level0;
    level0.size = size;
    for (int face = 0; face < 6; ++face) {
      FrameView view;
      view.view_proj = vk::cube_face_view_proj(face, probe.center, clip.near, clip.far);
      view.eye = probe.center;
      view.width = view.height = size;
      view.aovs = pass == 0;  // distances are the same every bounce
      SceneFrame f = renderer.render(items, view);
      cap.capture_seconds += f.seconds;
      auto& texels = level0.faces[size_t(face)];
      texels.resize(size_t(size) * size_t(size));
      if (pass == 0) covered[size_t(face)].assign(texels.size(), false);
      for (size_t i = 0; i < texels.size(); ++i) {
        if (pass == 0) {
          const glm::vec4 p = f.position.pixels[i];
          float w = 0.0f;
          if (p.w == 1.0f) {
            covered[size_t(face)][i] = true;
            ++cap.covered[size_t(face)];
            const double dist = glm::length(glm::dvec3(p) - probe.center);
            w = dist > 0.0 ? float(1.0 / dist) : 0.0f;
          }
          cap.inverse_distance.levels[0].faces[size_t(face)][i] = glm::vec4(w, w, w, 1.0f);
        }
        // Nothing drawn: the environment through the texel (black without one).
        const glm::dvec3 c = covered[size_t(face)][i]
                                 ? glm::dvec3(f.color.pixels[i])
                                 : environment_radiance(o.background, cube::texel_direction(face, size, int(i % size_t(size)),
                                                                                            int(i / size_t(size))));
        texels[i] = glm::vec4(glm::vec3(c), 1.0f);
      }
      if (o.progress) o.progress("capture", size_t(pass * 6 + face + 1), size_t(passes * 6));
    }
    const auto t0 = std::chrono::steady_clock::now();
    bake::FilterOptions fo = o.filter;
    if (o.progress) fo.progress = [&](size_t done, size_t total) { o.progress("bake", done, total); };
    bake::FilterResult r = bake::filter_chain(level0, levels, fo);
    if (!r.error.empty()) throw std::runtime_error(r.error);
    cap.bake_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    renderer.forget(&previous);
    previous = std::move(r.chain);
  }
  cap.environment = std::move(previous);
  return cap;
}

std::map<std::string, std::string> capture_key_values(const scene::Probe& probe, const CaptureOptions& o,
                                                      bool inverse_distance, const std::string& environment) {
  const reference::ProbeValues v = probe_values(probe);
  std::map<std::string, std::string> kv = {
      {"KTXwriter", "glint"},
      {"glint.probe", probe.name},
      {"glint.probe.center", vec_text(probe.center)},
      {"glint.probe.box_min", vec_text(v.box_min)},
      {"glint.probe.box_max", vec_text(v.box_max)},
      {"glint.probe.radius", fmt::format("{}", v.radius)},
      {"glint.probe.offset_distance", fmt::format("{}", v.offset_distance)},
      {"glint.capture.bounces", fmt::format("{}", o.bounces)},
      {"glint.capture.environment", environment.empty() ? "none" : environment},
  };
  if (inverse_distance) {
    kv["glint.content"] = "inverse distance 1/|X - C| in every channel; 0 = nothing hit";
  } else {
    kv["glint.content"] = "radiance";
    const int size = o.face_size > 0 ? o.face_size : probe.face_size;
    std::string baked;
    for (int l : bake::baked_levels(o.filter, chain_levels(o, size)))
      baked += (baked.empty() ? "" : " ") + std::to_string(l);
    kv["glint.levels_baked"] = baked;  // the others are 2×2 box placeholders
    const int levels = chain_levels(o, size);
    kv.merge(bake::chain_key_values(o.filter, bake::chain_layout(o.filter, levels)));
  }
  return kv;
}

}  // namespace glint::probes
