#include "glint/probes/scene_setup.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <limits>
#include <set>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "glint/base/gltf_values.hpp"
#include "glint/compiler/planner.hpp"
#include "glint/runtime/verify.hpp"

namespace glint::probes {
namespace {

namespace fs = std::filesystem;

glm::dvec3 centre(const Bounds& b) { return 0.5 * (b.min + b.max); }

// The empty box (min above max), which any union replaces.
constexpr double kInf = std::numeric_limits<double>::infinity();
const Bounds kEmpty{glm::dvec3(kInf), glm::dvec3(-kInf)};
Bounds united(const Bounds& a, const Bounds& b) { return {glm::min(a.min, b.min), glm::max(a.max, b.max)}; }
bool is_empty(const Bounds& b) { return b.min.x > b.max.x; }

// What a glTF material gives texture(gltf("SLOT")): its texture, or white
// where it has none (glTF's absent texture multiplies by 1).
const ImageRGBA* gltf_texture(const scene::Instance& in, std::string_view slot) {
  static const ImageRGBA white{1, 1, {glm::vec4(1.0f)}};
  if (!in.gltf) return &white;
  const auto& t = slot == "base_color" ? in.gltf->base_color_texture : in.gltf->emissive_texture;
  return t ? &t->image : &white;
}


struct Resolver {
  const scene::Scene& scene;
  const Library& library;
  std::vector<std::string>& errors;
  const std::string file = scene.file.string();

  void error(const std::string& field, const std::string& message) {
    errors.push_back(fmt::format("{}: {}: {}", file, field, message));
  }

  std::optional<SceneDraw> resolve(const scene::Instance& in, const std::string& field, bool view_object) {
    SceneDraw d;
    d.instance = &in;
    d.is_view_object = view_object;
    d.material = library.find(in.material.name);
    if (!d.material) {
      error(field, fmt::format("material '{}' is not defined in {}", in.material.name, in.material.file.string()));
      return std::nullopt;
    }
    std::error_code ec;
    if (!fs::equivalent(d.material->file, in.material.file, ec)) {
      error(field, fmt::format("material '{}' is defined in {}, not in {}", in.material.name, d.material->file,
                               in.material.file.string()));
      return std::nullopt;
    }
    if (d.material->is_abstract) {
      error(field, fmt::format("material '{}' is abstract; bind a concrete material", in.material.name));
      return std::nullopt;
    }
    d.values = vk::material_values(*d.material, in.params);
    d.features = fold_material(*d.material);
    for (size_t t = 0; t < 4; ++t) {
      const std::optional<std::string>& name = d.material->term_texture(Term(t));
      if (!name) continue;
      if (is_gltf_texture(*name)) {
        d.textures[t] = gltf_texture(in, gltf_texture_slot(*name));
        continue;
      }
      auto it = scene.textures.find(*name);
      if (it == scene.textures.end()) {
        error(field, fmt::format("material '{}' reads texture(\"{}\"), which the scene does not provide",
                                 in.material.name, *name));
        return std::nullopt;
      }
      d.textures[t] = &it->second.image;
    }
    // The lights that reach the draw, nearest first (the policy caps how many).
    for (size_t i : reaching_lights(scene.lights, world_bounds(in), scene.policy.max_lights)) {
      const scene::Light& l = scene.lights[i];
      d.lights.push_back({l.position, l.diffuse, l.specular});
    }
    if (d.features.lit()) {
      if (d.lights.empty()) {
        error(field, scene.lights.empty()
                         ? fmt::format("material '{}' is lit but the scene has no lights", in.material.name)
                         : fmt::format("material '{}' is lit but no light reaches it (every light's range ends "
                                       "short of its bounding box)", in.material.name));
        return std::nullopt;
      }
      d.features.lights = int(d.lights.size());
    }
    d.features.precision = scene.policy.precision == "relaxed" ? Precision::relaxed : Precision::full;
    if (d.reflective() && !assign_probe(in, d)) {
      const glm::dvec3 c = centre(world_bounds(in));
      error(field, fmt::format("reflective draw '{}' (material '{}') has no probe: no probe's influence volume holds "
                               "its centre ({}, {}, {}) and the scene has no environment; assign one "
                               "(placements[].probe, probe_assignments) or give the scene an \"environment\"",
                               in.name, in.material.name, c.x, c.y, c.z));
      return std::nullopt;
    }
    return d;
  }

  // Explicit, else its own object probe, else the influence volume holding
  // the bounds centre (the nearest capture centre among several), else the environment,
  // uncorrected (docs/scene.md, "Probe assignment").
  bool assign_probe(const scene::Instance& in, SceneDraw& d) const {
    if (!in.probe.empty()) return (d.probe = scene.find_probe(in.probe)) != nullptr;
    for (const auto& p : scene.probes)
      if (p.leaves_out(in)) return (d.probe = &p), true;  // its own object probe
    d.probe = assigned_probe(scene, world_bounds(in));
    if (d.probe) return true;
    if (!scene.environment) return false;
    d.reflects_environment = true;
    d.features = d.features.uncorrected();
    return true;
  }
};

// The largest size in pixels the box takes in any of the scene's views (its
// corners projected; a box around the eye fills the view); 0 without views.
double largest_on_screen(const scene::Scene& s, const Bounds& b) {
  double largest = 0.0;
  for (const auto& v : s.views) {
    const glm::dmat4 view = glm::lookAt(v.eye, v.target, v.up);
    const double focal = 0.5 * v.height / std::tan(0.5 * glm::radians(v.fov_degrees));
    glm::dvec2 lo(kInf), hi(-kInf);
    bool behind = false;
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 corner((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z);
      const glm::dvec3 e = glm::dvec3(view * glm::dvec4(corner, 1.0));
      if (e.z > -1e-6) {
        behind = true;
        break;
      }
      const glm::dvec2 px = focal * glm::dvec2(e.x, e.y) / -e.z;
      lo = glm::min(lo, px), hi = glm::max(hi, px);
    }
    const double size = behind ? std::max(v.width, v.height)
                               : std::min(std::max(hi.x - lo.x, hi.y - lo.y), double(std::max(v.width, v.height)));
    largest = std::max(largest, size);
  }
  return largest;
}

// "object_probes": "auto" (docs/scene.md, "Object probes"): an object probe
// for every placement with a reflective draw that takes no probe
// explicitly, unless a probe is already at it or it spans half the scene
// (the room's shell, which its own probes serve). Its face size caps at the
// power of two that holds half its largest on-screen size (a convex mirror
// shows about two cube faces across itself), in [16, 1024]; 128 without views.
void add_auto_object_probes(scene::Scene& s, const Library& library) {
  if (!s.auto_object_probes) return;
  Bounds all = kEmpty;
  std::map<std::string, Bounds> placements;
  std::set<std::string> reflective;
  for (const auto& in : s.instances) {
    const Bounds b = world_bounds(in);
    all = united(all, b);
    if (in.placement.empty()) continue;
    placements.try_emplace(in.placement, kEmpty).first->second = united(placements[in.placement], b);
    const Material* m = library.find(in.material.name);
    if (m && fold_material(*m).reflection != ReflectionMode::off && in.probe.empty()) reflective.insert(in.placement);
  }
  std::set<std::string> names;
  for (const auto& p : s.probes) {
    names.insert(p.name);
    if (!p.at.empty()) reflective.erase(p.at);
  }
  const glm::dvec3 scene_size = all.max - all.min;
  const double half_scene = 0.5 * std::max({scene_size.x, scene_size.y, scene_size.z});
  for (const std::string& placement : reflective) {
    const Bounds& b = placements.at(placement);
    const glm::dvec3 size = b.max - b.min;
    if (std::max({size.x, size.y, size.z}) > half_scene) continue;
    scene::Probe p;
    p.name = names.count(placement) ? placement + "_object" : placement;
    p.at = placement;
    p.proxy_given = false;
    p.influence_min = glm::dvec3(1.0), p.influence_max = glm::dvec3(-1.0);
    const double on_screen = largest_on_screen(s, b);
    int face = on_screen > 0 ? 16 : 128;
    while (on_screen > 0 && face < 1024 && face < 0.5 * on_screen) face *= 2;
    p.face_size = face;
    names.insert(p.name);
    s.probes.push_back(std::move(p));
  }
}

// Object probes (docs/scene.md, "Object probes"): C at the centre of the
// object's world bounds; without a proxy of its own, the box of the room
// probe whose influence holds C, else the scene's bounds; a box that does
// not hold C grows to hold it (the corrections need C inside), with a warning.
void place_object_probes(scene::Scene& s) {
  Bounds all = kEmpty;
  for (const auto& in : s.instances) all = united(all, world_bounds(in));
  for (auto& p : s.probes) {
    if (p.at.empty()) continue;
    Bounds own = kEmpty;
    for (const auto& in : s.instances)
      if (p.leaves_out(in)) own = united(own, world_bounds(in));
    if (is_empty(own)) continue;  // the loader checked the name
    p.center = centre(own);
    if (!p.proxy_given) {
      const scene::Probe* room = nullptr;
      double best = std::numeric_limits<double>::infinity();
      for (const auto& q : s.probes)
        if (q.at.empty() && q.shape == scene::ProxyShape::box && q.influences(p.center))
          if (const double d = glm::length(q.center - p.center); d < best) best = d, room = &q;
      p.shape = scene::ProxyShape::box;
      p.box_min = room ? room->box_min : all.min;
      p.box_max = room ? room->box_max : all.max;
      p.offset_distance = room ? room->offset_distance : scene::default_offset_distance(p.box_min, p.box_max);
    }
    if (p.shape != scene::ProxyShape::box) continue;
    const glm::dvec3 lo = glm::min(p.box_min, p.center), hi = glm::max(p.box_max, p.center);
    if (lo != p.box_min || hi != p.box_max)
      s.warnings.push_back(fmt::format(
          "{}: probe '{}': warning: its object's centre ({:.4g}, {:.4g}, {:.4g}) lies outside its proxy box; the box grows to hold it",
          s.file.string(), p.name, p.center.x, p.center.y, p.center.z));
    p.box_min = lo, p.box_max = hi;
  }
}

}  // namespace

Bounds world_bounds(const scene::Instance& in) {
  Bounds b = kEmpty;
  for (const auto& p : in.mesh->positions) {
    const glm::dvec3 w = glm::dvec3(in.world * glm::dvec4(glm::dvec3(p), 1.0));
    b.min = glm::min(b.min, w);
    b.max = glm::max(b.max, w);
  }
  if (in.mesh->positions.empty()) b.min = b.max = glm::dvec3(in.world[3]);
  return b;
}

Bounds bounds_of(const std::vector<SceneDraw>& draws) {
  Bounds out = kEmpty;
  for (const auto& d : draws) out = united(out, world_bounds(*d.instance));
  if (draws.empty()) out = Bounds{glm::dvec3(-1.0), glm::dvec3(1.0)};
  return out;
}

ClipPlanes clip_planes(const Bounds& b, const glm::dvec3& eye) {
  double farthest = 0.0;
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 corner((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z);
    farthest = std::max(farthest, glm::length(corner - eye));
  }
  ClipPlanes p;
  p.far = std::max(farthest * 1.05, 1e-3);
  p.near = std::max(p.far * 1e-4, 0.95 * distance_to_bounds(eye, b));
  return p;
}

const scene::Probe* assigned_probe(const scene::Scene& s, const Bounds& b) {
  const glm::dvec3 c = centre(b);
  const scene::Probe* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& p : s.probes)
    if (p.influences(c))
      if (const double d = glm::length(p.center - c); d < best_d) best_d = d, best = &p;
  return best;
}

double distance_to_bounds(const glm::dvec3& p, const Bounds& b) {
  const glm::dvec3 d = glm::max(glm::max(b.min - p, p - b.max), glm::dvec3(0.0));
  return glm::length(d);
}

std::vector<size_t> reaching_lights(const std::vector<scene::Light>& lights, const Bounds& b, int max_lights) {
  std::vector<size_t> out;
  for (size_t i = 0; i < lights.size(); ++i)
    if (distance_to_bounds(lights[i].position, b) <= lights[i].range) out.push_back(i);
  const glm::dvec3 c = 0.5 * (b.min + b.max);
  std::stable_sort(out.begin(), out.end(), [&](size_t a, size_t e) {
    const glm::dvec3 da = lights[a].position - c, de = lights[e].position - c;
    return glm::dot(da, da) < glm::dot(de, de);
  });
  if (max_lights >= 0 && out.size() > size_t(max_lights)) out.resize(size_t(max_lights));
  return out;
}

std::optional<ResolvedScene> resolve_scene(scene::Scene sc, std::vector<std::string>& errors) {
  ResolvedScene rs;
  rs.scene = std::move(sc);
  // load_scene analysed every bound file once; a scene assembled in code
  // has its files analysed here, once, the same way.
  if (!rs.scene.materials) {
    std::set<std::string> files;
    for (const auto& in : rs.scene.instances) files.insert(in.material.file.string());
    for (const auto& v : rs.scene.views)
      for (const auto& in : v.objects) files.insert(in.material.file.string());
    rs.scene.materials = std::make_shared<const AnalyzedSources>(load_and_analyze({files.begin(), files.end()}));
  }
  if (!rs.scene.materials->ok()) {
    for (const std::string& e : rs.scene.materials->formatted_errors()) errors.push_back(e);
    return std::nullopt;
  }
  rs.library = rs.scene.materials->library;
  add_auto_object_probes(rs.scene, rs.library);
  place_object_probes(rs.scene);
  Resolver r{rs.scene, rs.library, errors};
  for (size_t i = 0; i < rs.scene.instances.size(); ++i)
    if (auto d = r.resolve(rs.scene.instances[i], fmt::format("instance '{}'", rs.scene.instances[i].name), false))
      rs.draws.push_back(*d);
  for (size_t v = 0; v < rs.scene.views.size(); ++v)
    for (size_t i = 0; i < rs.scene.views[v].objects.size(); ++i)
      r.resolve(rs.scene.views[v].objects[i], fmt::format("views[{}].objects[{}]", v, i), true);
  if (!errors.empty()) return std::nullopt;
  return rs;
}

std::vector<SceneDraw> view_draws(const ResolvedScene& rs, const scene::View& view) {
  std::vector<SceneDraw> out = rs.draws;
  std::vector<std::string> errors;
  Resolver r{rs.scene, rs.library, errors};
  for (const auto& in : view.objects)
    if (auto d = r.resolve(in, view.name, true)) out.push_back(*d);
  return out;
}

Features capture_features(const SceneDraw& d) {
  Material local = *d.material;
  local.reflection.present = false;
  Features f = fold_material(local);
  f.lights = f.lit() ? int(d.lights.size()) : 0;
  f.precision = d.features.precision;
  return f;
}

glm::dvec3 shade_point(const SceneDraw& d, const Features& f, const glm::dvec3& eye, const reference::PixelInputs& px) {
  reference::Scene s;
  s.eye = eye;
  s.lights = d.lights;
  const reference::TextureLookup lookup = [&](Term t, const glm::dvec2& uv) {
    const ImageRGBA* img = d.textures[size_t(t)];
    return img ? vk::sample_texture(*img, uv) : glm::dvec3(1.0);
  };
  return reference::shade(f, d.values, s, px, lookup);
}

glm::dvec3 local_color(const SceneDraw& d, const glm::dvec3& eye, const reference::PixelInputs& px) {
  return shade_point(d, capture_features(d), eye, px);
}

Features with_correction(Features f, CorrectionKind kind, int depth_steps, bool distance_blur) {
  if (f.reflection == ReflectionMode::off) return f;
  f.correction = kind;
  f.depth_steps = kind == CorrectionKind::depth ? depth_steps : 0;
  f.distance_blur = distance_blur && has_hit_point(kind) && f.reflection == ReflectionMode::blurred;
  return f;
}

reference::ProbeValues probe_values(const scene::Probe& p) {
  reference::ProbeValues v;
  v.center = p.center;
  if (p.shape == scene::ProxyShape::box) {
    v.box_min = p.box_min;
    v.box_max = p.box_max;
  } else {
    v.box_min = p.center - glm::dvec3(p.radius);
    v.box_max = p.center + glm::dvec3(p.radius);
  }
  // A box room's sphere proxy (for comparing `sphere` there): the sphere of
  // the box's mean half-extent around C.
  const glm::dvec3 half = 0.5 * (v.box_max - v.box_min);
  const double mean_half = (half.x + half.y + half.z) / 3.0;
  v.radius = p.radius > 0.0 ? p.radius : mean_half;
  v.offset_distance = p.offset_distance > 0.0 ? p.offset_distance : v.radius;
  return v;
}

}  // namespace glint::probes
