#include "glint/scene_build/plan.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "glint/base/gltf_values.hpp"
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

namespace {

// A probe's (or the environment's) plan from the draws that sample it: the
// sharpest gloss they reach sizes the face (up to `cap`), and the levels
// they read are the ones baked.
ProbePlan plan_probe(std::string name, const scene::Probe* probe, int cap, const std::vector<size_t>& users,
                     std::vector<DrawPlan>& draws, const PlanSettings& settings) {
  ProbePlan pp;
  pp.name = std::move(name);
  pp.probe = probe;
  for (size_t i : users) {
    const DrawPlan& d = draws[i];
    pp.users.push_back(d.label());
    pp.mirror = pp.mirror || d.gloss.mirror;
    // Distance-aware blur can sharpen to gloss 1 (docs/shading.md).
    pp.sharpest_gloss = std::max(pp.sharpest_gloss, d.gloss.mirror || d.gloss.all_levels ? 1.0 : d.gloss.max);
    if (d.features.correction == CorrectionKind::depth) pp.distance = true;
  }
  if (settings.max_probe_size > 0) cap = std::min(cap, settings.max_probe_size);
  // An environment nobody reflects is still the captures' and views'
  // background: its level 0 at its own size.
  pp.face_size = users.empty() ? std::max(cap, 1)
                               : face_size_for(pp.sharpest_gloss, pp.mirror, settings.probe_quality, cap, settings.gloss);
  pp.layout = probe_layout(pp.face_size, settings);
  pp.levels = pp.layout.levels();
  pp.mask.assign(size_t(pp.levels), false);
  pp.mask[0] = true;
  for (size_t i : users) {
    DrawPlan& d = draws[i];
    d.levels = sampled_levels(d.gloss, pp.layout.lod, pp.levels);
    for (int l : d.levels) pp.mask[size_t(l)] = true;
  }
  for (int l = 0; l < pp.levels; ++l)
    if (pp.mask[size_t(l)]) pp.baked.push_back(l);
  return pp;
}

}  // namespace

BuildPlan plan_build(const probes::ResolvedScene& rs, const PlanSettings& settings) {
  BuildPlan plan;
  std::map<const scene::Probe*, std::vector<size_t>> users;  // draw indices per probe
  std::vector<size_t> environment_users;
  auto add = [&](const probes::SceneDraw& d, const std::string& view) {
    DrawPlan p;
    p.name = d.instance->name;
    p.view = view;
    p.material = d.material->name;
    p.features = d.features;
    p.key = d.features.key();
    if (d.reflective()) p.gloss = gloss_use(*d.material, d.features);
    if (d.reflective() && d.probe) {
      p.probe = d.probe->name;
      users[d.probe].push_back(plan.draws.size());
    } else if (d.reflects_environment) {
      p.environment = true;
      environment_users.push_back(plan.draws.size());
    }
    for (const Param& param : d.material->params) {
      const glm::dvec3 v = d.instance->params.count(param.name) ? d.instance->params.at(param.name) : param.default_value;
      p.params[param.name] = param.type == ParamType::color ? std::vector<double>{v.x, v.y, v.z} : std::vector<double>{v.x};
    }
    for (Term t : kAllTerms)
      if (const auto& name = d.material->term_texture(t); name && is_gltf_texture(*name) && d.instance->gltf) {
        const auto& tex = gltf_texture_slot(*name) == "base_color" ? d.instance->gltf->base_color_texture
                                                                    : d.instance->gltf->emissive_texture;
        if (tex) p.gltf_textures.emplace_back(t, tex);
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

  for (const auto& probe : rs.scene.probes)
    if (auto it = users.find(&probe); it != users.end())
      plan.probes.push_back(plan_probe(probe.name, &probe, probe.face_size, it->second, plan.draws, settings));
  if (rs.scene.environment)
    plan.environment =
        plan_probe("environment", nullptr, rs.scene.environment->face_size, environment_users, plan.draws, settings);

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
