// Permutation planner: a pure function (materials, scene filter) → sorted,
// unique variants. No backend, no I/O; unit-tested on its own.
//
// Constant folding decides the static features of a material (a constant-zero
// term is absent, reflectance 0 removes reflection, a parameter keeps its
// feature live). The remaining free axes (light count, precision) are what a
// scene chooses; the SceneFilter narrows them, so a scene-driven build plugs in
// here without touching the rest of the compiler.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "glint/base/features.hpp"
#include "glint/compiler/material.hpp"

namespace glint {

// What a scene actually draws. Every field left empty means "anything".
struct SceneFilter {
  std::optional<std::set<std::string>> materials;
  std::optional<std::set<int>> light_counts;       // applies to lit variants only
  std::optional<std::set<Precision>> precisions;
  std::optional<std::set<uint64_t>> keys;          // exact variant keys

  bool accepts(const Material& m, const Features& f) const;
};

struct PlanOptions {
  int max_lights = kDefaultMaxLights;  // upper end of the light-count axis (1..)
  // Also each reflective material's uncorrected variants
  // (Features::uncorrected): what a scene's draws that have no probe and
  // reflect its environment draw with.
  bool uncorrected = false;
};

struct Variant {
  uint64_t key = 0;
  std::string name;
  Features features;
};

// The funnel of one material: the whole axis product, those consistent with
// the material's folded features, and those the filter selected.
struct MaterialPlan {
  std::string material;
  uint64_t space = 0;
  uint64_t valid = 0;
  std::vector<uint64_t> variants;  // selected keys, sorted
};

struct Plan {
  std::vector<MaterialPlan> materials;  // sorted by material name
  std::vector<Variant> variants;        // unique over all materials, sorted by key
  const Variant* find(uint64_t key) const;
};

// The static features a material implies after constant folding. Light
// count and precision are left at 0 / full: they are the scene's axes.
Features fold_material(const Material& m);

// For each selected variant, the first material (by name) that uses it: the
// material whose values a verification or preview of the variant uses.
std::map<uint64_t, std::string> first_material_per_variant(const Plan& plan);

Plan plan_variants(const std::vector<const Material*>& materials, const SceneFilter& filter,
                   const PlanOptions& options = {});

}  // namespace glint
