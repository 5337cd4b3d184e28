// The scene build's planner (`glint build`, docs/cli.md): a resolved scene
// in, what the build must produce out — every draw's exact variant, the
// probes reflective draws sample with each one's face size and the levels
// worth filtering, and the views. Pure: no I/O, no Vulkan, no clock.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "glint/baker/lobe.hpp"
#include "glint/base/features.hpp"
#include "glint/probes/scene_setup.hpp"

namespace glint::scene_build {

struct PlanSettings {
  // Probe texels per width of the sharpest lobe a probe serves
  // (`--probe-quality`, docs/scene.md "Probe quality").
  double probe_quality = 2.0;
  int max_probe_size = 0;   // caps every probe's face size (0: the probe's own face_size only)
  double view_scale = 1.0;  // multiplies every view's size
  GlossMapping gloss;       // the chain's gloss mapping (docs/method.md §7)
};

// What one reflective draw can sample: a gloss interval, or every level.
struct GlossUse {
  double min = 1.0, max = 1.0;  // gloss values the draw can take
  bool mirror = false;          // a mirror reflection reads level 0 only
  bool all_levels = false;      // distance-aware blur may read any level
};

struct DrawPlan {
  std::string name;           // instance or view object
  std::string view;           // the view of a view object; "" for the scene's instances
  std::string material;
  Features features;          // exact: light count, precision, correction
  uint64_t key = 0;
  std::string probe;          // the probe it samples; "" for none
  bool environment = false;   // reflective with no probe: samples the scene's environment, uncorrected
  GlossUse gloss;
  std::vector<int> levels;    // the probe levels it samples
  // Its material's parameters as the draw uses them (1 value, or 3 for a
  // colour), and the glTF textures it samples per term: what the package's
  // draw record carries.
  std::map<std::string, std::vector<double>> params;
  std::vector<std::pair<Term, std::shared_ptr<const scene::GltfTexture>>> gltf_textures;
  // How the package, the report and `glint check` name it: NAME, or
  // VIEW/NAME for a view's own object.
  std::string label() const { return view.empty() ? name : view + "/" + name; }
};

struct ProbePlan {
  std::string name;
  const scene::Probe* probe = nullptr;  // null for the scene's environment
  int face_size = 0, levels = 0;
  bake::Layout layout;             // the chain's exponents and gloss → level (probe_layout)
  double sharpest_gloss = 0.0;     // the largest gloss served (a mirror counts as 1)
  bool mirror = false;             // some draw reflects it as a mirror
  std::vector<bool> mask;          // per level: filtered (level 0 always)
  std::vector<int> baked;          // the filtered levels, 0 first
  bool distance = false;           // a depth draw needs the inverse-distance cube
  std::vector<std::string> users;  // the draws that sample it
};

struct ViewPlan {
  std::string name;
  const scene::View* view = nullptr;
  int width = 0, height = 0;
};

struct BuildPlan {
  std::vector<DrawPlan> draws;    // scene instances in order, then every view's objects
  std::vector<ProbePlan> probes;  // in scene order; only those some draw samples
  // The scene's environment map, baked: what draws without a probe
  // reflect, and the background of captures and views (level 0 always).
  std::optional<ProbePlan> environment;
  std::vector<ViewPlan> views;
  std::set<uint64_t> keys;        // the package's variants
  std::vector<Features> features; // one per key, in key order
};

// The gloss a draw's material lets it take: a constant, or the declared
// range of the parameter that drives it.
GlossUse gloss_use(const Material& m, const Features& f);

// The layout a scene build bakes a probe of `face_size`² in: glint bake's
// default, the texel layout (docs/baking.md "Layouts"), under the settings'
// gloss mapping.
bake::Layout probe_layout(int face_size, const PlanSettings& settings);

// The fractional levels lod.level(g) a gloss interval reaches, and the
// levels trilinear filtering reads for them: floor..ceil of the range, plus
// level 0; a mirror: level 0; all_levels: 0..levels−1. Sorted, unique.
std::vector<int> sampled_levels(const GlossUse& g, const GlossLod& lod, int levels);

// The face size a probe needs: the sharpest lobe it serves (gloss g,
// exponent n (gloss.hpp), width ~ n^−1/2 radians) spread over `quality`
// texels of 2/S radians at a face's centre: S ≥ 2·quality·√n, rounded up to
// a power of two and capped by `cap`; a mirror needs `cap`.
int face_size_for(double sharpest_gloss, bool mirror, double quality, int cap, const GlossMapping& gloss = {});

BuildPlan plan_build(const probes::ResolvedScene& rs, const PlanSettings& settings);

}  // namespace glint::scene_build
