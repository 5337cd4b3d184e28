#include "glint/scene_build/plan.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "glint/cubemap/cube.hpp"

namespace glint::scene_build {

GlossUse gloss_use(const Material& m, const Features& f) {
  GlossUse g;
  if (f.reflection == ReflectionMode::mirror) {
    g.mirror = true;
    return g;
  }
  if (f.distance_blur) g.all_levels = true;
  const ScalarInput& in = m.reflection.gloss;
  if (in.param) {
    if (const Param* p = m.find_param(*in.param)) {
      g.min = std::clamp(p->min, 0.0, 1.0);
      g.max = std::clamp(p->max, 0.0, 1.0);
      return g;
    }
  }
  g.min = g.max = std::clamp(m.value(in), 0.0, 1.0);
  return g;
}

bake::Layout probe_layout(int face_size, const PlanSettings& settings) {
  return bake::texel_layout(face_size, settings.gloss);
}

std::vector<int> sampled_levels(const GlossUse& g, const GlossLod& lod, int levels) {
  std::vector<int> out{0};
  if (levels <= 1 || g.mirror) return out;
  if (g.all_levels) {
    for (int l = 1; l < levels; ++l) out.push_back(l);
    return out;
  }
  // The level falls as gloss rises.
  const double lo = lod.level(g.max), hi = lod.level(g.min);
  const int first = std::clamp(int(std::floor(lo)), 0, levels - 1);
  const int last = std::clamp(int(std::ceil(hi)), 0, levels - 1);
  for (int l = std::max(1, first); l <= last; ++l) out.push_back(l);
  return out;
}

int face_size_for(double sharpest_gloss, bool mirror, double quality, int cap, const GlossMapping& gloss) {
  if (cap < 1) return 1;
  if (mirror) return cap;
  const double n = gloss.exponent(std::clamp(sharpest_gloss, 0.0, 1.0));
  const double need = 2.0 * std::max(quality, 1e-3) * std::sqrt(n);
  int s = 1;
  while (s < cap && double(s) < need) s *= 2;
  return std::min(s, cap);
}

BuildPlan plan_build(const probes::ResolvedScene& rs, const PlanSettings& settings) {
  BuildPlan plan;
  std::map<const scene::Probe*, std::vector<size_t>> users;  // draw indices per probe
  auto add = [&](const probes::SceneDraw& d, const std::string& view) {
    DrawPlan p;
    p.name = d.instance->name;
    p.view = view;
    p.material = d.material->name;
    p.features = d.features;
    p.key = d.features.key();
    if (d.reflective() && d.probe) {
      p.probe = d.probe->name;
      p.gloss = gloss_use(*d.material, d.features);
      users[d.probe].push_back(plan.draws.size());
    }
    plan.keys.insert(p.key);
    plan.draws.push_back(std::move(p));
  };
  for (const auto& d : rs.draws) add(d, "");
  for (const auto& v : rs.scene.views) {
    const std::vector<probes::SceneDraw> draws = probes::view_draws(rs, v);
    for (const auto& d : draws)
      if (d.is_view_object) add(d, v.name);
  }
  std::map<uint64_t, Features> by_key;
  for (const auto& d : plan.draws) by_key.emplace(d.key, d.features);
  for (const auto& [k, f] : by_key) plan.features.push_back(f);

  for (const auto& probe : rs.scene.probes) {
    auto it = users.find(&probe);
    if (it == users.end()) continue;
    ProbePlan pp;
    pp.name = probe.name;
    pp.probe = &probe;
    for (size_t i : it->second) {
      const DrawPlan& d = plan.draws[i];
      pp.users.push_back(d.label());
      pp.mirror = pp.mirror || d.gloss.mirror;
      // Distance-aware blur can sharpen to gloss 1 (docs/shading.md).
      pp.sharpest_gloss = std::max(pp.sharpest_gloss, d.gloss.mirror || d.gloss.all_levels ? 1.0 : d.gloss.max);
      if (d.features.correction == CorrectionKind::depth) pp.distance = true;
    }
    int cap = probe.face_size;
    if (settings.max_probe_size > 0) cap = std::min(cap, settings.max_probe_size);
    pp.face_size = face_size_for(pp.sharpest_gloss, pp.mirror, settings.probe_quality, cap, settings.gloss);
    pp.layout = probe_layout(pp.face_size, settings);
    pp.levels = pp.layout.levels();
    pp.mask.assign(size_t(pp.levels), false);
    pp.mask[0] = true;
    for (size_t i : it->second) {
      DrawPlan& d = plan.draws[i];
      d.levels = sampled_levels(d.gloss, pp.layout.lod, pp.levels);
      for (int l : d.levels) pp.mask[size_t(l)] = true;
    }
    for (int l = 0; l < pp.levels; ++l)
      if (pp.mask[size_t(l)]) pp.baked.push_back(l);
    plan.probes.push_back(std::move(pp));
  }

  for (const auto& v : rs.scene.views) {
    ViewPlan vp;
    vp.name = v.name;
    vp.view = &v;
    vp.width = std::max(1, int(std::lround(v.width * settings.view_scale)));
    vp.height = std::max(1, int(std::lround(v.height * settings.view_scale)));
    plan.views.push_back(vp);
  }
  return plan;
}

}  // namespace glint::scene_build
