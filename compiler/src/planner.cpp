#include "glint/compiler/planner.hpp"

#include <algorithm>
#include <map>

namespace glint {

bool SceneFilter::accepts(const Material& m, const Features& f) const {
  if (materials && !materials->count(m.name)) return false;
  if (light_counts && f.lights > 0 && !light_counts->count(f.lights)) return false;
  if (precisions && !precisions->count(f.precision)) return false;
  if (keys && !keys->count(f.key())) return false;
  return true;
}

const Variant* Plan::find(uint64_t key) const {
  auto it = std::lower_bound(variants.begin(), variants.end(), key,
                             [](const Variant& v, uint64_t k) { return v.key < k; });
  return it != variants.end() && it->key == key ? &*it : nullptr;
}

std::map<uint64_t, std::string> first_material_per_variant(const Plan& plan) {
  std::map<uint64_t, std::string> out;
  for (const auto& mp : plan.materials)
    for (uint64_t k : mp.variants) out.emplace(k, mp.material);
  return out;
}

Features fold_material(const Material& m) {
  Features f;
  const Reflection& r = m.reflection;
  const bool reflect = r.present && !r.reflectance.is_constant(0.0);
  // With constant reflectance 1, mix(local, env, 1) is the environment alone:
  // the local terms cannot show, so they are folded away too.
  const bool local = !(reflect && r.reflectance.is_constant(1.0));
  for (Term t : {Term::ambient, Term::diffuse, Term::specular}) {
    const LightTerm& lt = m.term(t);
    bool live = local && lt.present && !lt.color.is_constant_zero() && !lt.intensity.is_constant(0.0);
    f.term[size_t(t)] = live;
    f.textured[size_t(t)] = live && lt.color.texture.has_value();
  }
  bool emissive = local && m.emissive_present && !m.emissive.is_constant_zero();
  f.term[size_t(Term::emissive)] = emissive;
  f.textured[size_t(Term::emissive)] = emissive && m.emissive.texture.has_value();
  f.model = f.has(Term::specular) ? m.model : SpecularModel::phong;
  if (reflect) {
    f.reflection = r.gloss.is_constant(1.0) ? ReflectionMode::mirror : ReflectionMode::blurred;
    f.correction = r.correction.kind;
    f.depth_steps = f.correction == CorrectionKind::depth ? r.correction.depth_steps : 0;
    // A mirror has no blur to correct: `blur: distance` folds away there.
    f.distance_blur =
        r.blur == BlurMode::distance && f.reflection == ReflectionMode::blurred && has_hit_point(f.correction);
  }
  return f;
}

Plan plan_variants(const std::vector<const Material*>& materials, const SceneFilter& filter,
                   const PlanOptions& options) {
  const int max_lights = std::max(1, options.max_lights);
  const uint64_t space = feature_space_size(max_lights);
  Plan plan;
  std::map<uint64_t, Variant> unique;
  std::vector<const Material*> sorted = materials;
  std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->name < b->name; });
  sorted.erase(std::unique(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->name == b->name; }),
               sorted.end());
  for (const Material* m : sorted) {
    MaterialPlan mp;
    mp.material = m->name;
    mp.space = space;
    // Folding fixes every static axis, so a material's valid variants are
    // its folded features over the axes it leaves to the scene: the light
    // count (1..max when lit, 0 when not) and the precision. The cost
    // follows those, not the whole product.
    const Features folded = fold_material(*m);
    std::vector<Features> forms{folded};
    if (options.uncorrected && folded.uncorrected() != folded) forms.push_back(folded.uncorrected());
    for (Features f : forms)
      for (int lights = f.lit() ? 1 : 0; lights <= (f.lit() ? max_lights : 0); ++lights)
        for (Precision precision : kAllPrecisions) {
          f.lights = lights;
          f.precision = precision;
          if (!f.consistent(max_lights)) continue;
          ++mp.valid;
          if (!filter.accepts(*m, f)) continue;
          const uint64_t key = f.key();
          mp.variants.push_back(key);
          unique.try_emplace(key, Variant{key, f.name(), f});
        }
    std::sort(mp.variants.begin(), mp.variants.end());
    plan.materials.push_back(std::move(mp));
  }
  for (auto& [key, v] : unique) plan.variants.push_back(std::move(v));
  return plan;
}

}  // namespace glint
