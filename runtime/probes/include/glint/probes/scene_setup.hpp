// A loaded scene made drawable: its glint materials analysed, every
// instance given its material, the lights that reach it, its probe, its
// textures and the static features of the variant it draws with. Pure data
// and the compiler front end; no Vulkan.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "glint/base/features.hpp"
#include "glint/compiler/sema.hpp"
#include "glint/reference/shading.hpp"
#include "glint/scene/scene.hpp"

namespace glint::probes {

// One draw of the scene, resolved.
struct SceneDraw {
  const scene::Instance* instance = nullptr;
  const Material* material = nullptr;
  bool is_view_object = false;                   // a view's extra object: never captured
  reference::MaterialValues values;              // constants and parameter defaults
  std::array<const ImageRGBA*, 4> textures{};    // per Term, for textured inputs
  std::vector<reference::PointLight> lights;     // the nearest policy.max_lights lights
  const scene::Probe* probe = nullptr;           // reflective draws: the probe assigned to it
  bool reflects_environment = false;             // reflective, no probe: the scene's environment, uncorrected
  Features features;                             // as the material asks, lights, precision and correction set
  bool reflective() const { return features.reflection != ReflectionMode::off; }
};

struct ResolvedScene {
  scene::Scene scene;
  Library library;
  std::vector<SceneDraw> draws;  // the scene's instances, in scene order
};

// A draw's world-space axis-aligned bounding box.
struct Bounds {
  glm::dvec3 min{0.0}, max{0.0};
};
Bounds world_bounds(const scene::Instance& in);
// The box around every draw of `draws` (empty: a unit box at the origin).
Bounds bounds_of(const std::vector<SceneDraw>& draws);

// Clip planes that hold the whole box from `eye` (docs/scene.md, "Views"):
// far just past the box's farthest corner, near at 1/10^4 of it (or, from
// outside the box, just short of it).
struct ClipPlanes {
  double near = 0.05, far = 100.0;
};
ClipPlanes clip_planes(const Bounds& b, const glm::dvec3& eye);

// The probe the influence rule gives a draw with bounds `b`: among those
// whose influence volume holds the bounds centre, the one whose capture
// centre is nearest it (the first in scene order among equals); null when
// none holds it.
const scene::Probe* assigned_probe(const scene::Scene& s, const Bounds& b);
// Euclidean distance from p to the box (0 inside it).
double distance_to_bounds(const glm::dvec3& p, const Bounds& b);
// The lights that reach a draw with bounds `b`: those whose distance to the
// box is at most their range, nearest to the box's centre first (ties in
// scene order), at most `max_lights` of them. Indices into `lights`.
std::vector<size_t> reaching_lights(const std::vector<scene::Light>& lights, const Bounds& b, int max_lights);

// Analyses the materials the scene binds and resolves every instance. Errors
// ("FILE: FIELD: message", or the material diagnostics) go to `errors`.
std::optional<ResolvedScene> resolve_scene(scene::Scene scene, std::vector<std::string>& errors);

// The draws of one view: the scene's instances plus the view's own objects.
std::vector<SceneDraw> view_draws(const ResolvedScene& rs, const scene::View& view);

// The features a draw renders with in a capture: its local terms only (a
// reflective surface shows its own colour in the capture; the reflectance
// is ignored there, so a mirror shows its local terms unfolded).
Features capture_features(const SceneDraw& d);

// The CPU reference shading of a draw's point with features `f` (the
// draw's lights, values and textures; eye `eye`; no environment).
glm::dvec3 shade_point(const SceneDraw& d, const Features& f, const glm::dvec3& eye, const reference::PixelInputs& px);

// The local colour a capture shows at a surface point, with eye `eye`: the
// reference shading of capture_features (used by the ray-traced truth).
glm::dvec3 local_color(const SceneDraw& d, const glm::dvec3& eye, const reference::PixelInputs& px);

// A draw's features with another correction kind (and blur mode); features
// without reflection are returned unchanged.
Features with_correction(Features f, CorrectionKind kind, int depth_steps, bool distance_blur);

// The probe as the shaders see it: C, the box, the sphere radius and
// offset(d)'s distance; `inverse_distance` is left for the caller to set.
reference::ProbeValues probe_values(const scene::Probe& p);

}  // namespace glint::probes
