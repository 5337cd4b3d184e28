// The probes report's measurements: capture, truth, one render per
// correction kind, error and timing.
#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "glint/probes/report.hpp"
#include "glint/probes/environment.hpp"
#include "glint/runtime/renderer.hpp"

namespace glint::probes {
namespace {

std::vector<uint8_t> subject_mask(const SceneFrame& f, const std::vector<bool>& subject) {
  std::vector<uint8_t> m(f.draw.size(), 0);
  for (size_t i = 0; i < m.size(); ++i) m[i] = f.draw[i] >= 0 && subject[size_t(f.draw[i])];
  return m;
}

// A traced hit lies on the proxy when it is within a millimetre of the
// box's surface (the probe of the pixel's draw).
bool on_box_surface(const glm::dvec3& x, const reference::ProbeValues& p) {
  constexpr double kEps = 1e-3;
  bool inside = true, on_face = false;
  for (int a = 0; a < 3; ++a) {
    inside = inside && x[a] >= p.box_min[a] - kEps && x[a] <= p.box_max[a] + kEps;
    on_face = on_face || std::abs(x[a] - p.box_min[a]) <= kEps || std::abs(x[a] - p.box_max[a]) <= kEps;
  }
  return inside && on_face;
}

// Splits a mask by whether the pixel's mirror ray lands on its proxy.
std::pair<std::vector<uint8_t>, std::vector<uint8_t>> split_by_proxy(const std::vector<uint8_t>& mask,
                                                                     const std::vector<DrawItem>& items,
                                                                     const SceneFrame& f, const TruthImage& truth) {
  std::vector<uint8_t> on(mask.size(), 0), off(mask.size(), 0);
  for (size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    const glm::vec4 h = truth.hit.pixels[i];
    const bool on_proxy = h.w != 1.0f || on_box_surface(glm::dvec3(h), items[size_t(f.draw[i])].probe);
    (on_proxy ? on : off)[i] = 1;
  }
  return {on, off};
}

// RMS over the masked pixels of the largest change one texel's step makes
// in the captured level-0 radiance at the exact hit direction, weighted by
// the pixel's reflectance: a correction whose direction is within a texel
// of the exact one differs from the exact lookup by about this much.
double texel_variation(const std::vector<DrawItem>& items, const SceneFrame& f, const TruthImage& truth,
                       const std::vector<uint8_t>& mask) {
  double sum = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i] || truth.hit.pixels[i].w != 1.0f) continue;
    const DrawItem& it = items[size_t(f.draw[i])];
    if (!it.environment) continue;
    const cube::Level& l0 = it.environment->levels[0];
    const glm::dvec3 dir = glm::dvec3(truth.hit.pixels[i]) - it.probe.center;
    const cube::FaceCoord fc = cube::face_coord(dir);
    const double step = 1.0 / l0.size;
    const glm::dvec3 c = glm::dvec3(cube::sample_bilinear(l0, dir));
    double worst = 0.0;
    for (auto [ds, dt] : {std::pair{step, 0.0}, {-step, 0.0}, {0.0, step}, {0.0, -step}}) {
      const glm::dvec3 v = glm::dvec3(cube::sample_bilinear(l0, cube::direction(fc.face, fc.s + ds, fc.t + dt)));
      const glm::dvec3 d = glm::abs(v - c);
      worst = std::max({worst, d.x, d.y, d.z});
    }
    const double k = std::clamp(it.draw->values.reflectance, 0.0, 1.0);
    sum += (k * worst) * (k * worst);
    ++n;
  }
  return n ? std::sqrt(sum / double(n)) : 0.0;
}

ImageRGBA heat_map(const ImageRGBA& a, const ImageRGBA& b, const std::vector<uint8_t>& mask) {
  ImageRGBA h{a.width, a.height, std::vector<glm::vec4>(a.pixels.size(), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f))};
  for (size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    const glm::vec4 d = glm::abs(a.pixels[i] - b.pixels[i]);
    const float e = std::max({d.x, d.y, d.z});
    h.pixels[i] = glm::vec4(e, e, e, 1.0f);
  }
  return h;
}

}  // namespace

std::vector<KindSpec> report_kinds(bool blurred, int depth_steps) {
  std::vector<KindSpec> k;
  for (CorrectionKind c : kAllCorrections)
    k.push_back({correction_name(c), c, c == CorrectionKind::depth ? depth_steps : 0, false});
  if (blurred) {
    k.push_back({"box+blur", CorrectionKind::box, 0, true});
    k.push_back({"depth+blur", CorrectionKind::depth, depth_steps, true});
  }
  return k;
}

ErrorStats error_stats(const ImageRGBA& image, const ImageRGBA& truth, const std::vector<uint8_t>& mask) {
  ErrorStats s;
  std::vector<double> per_pixel;
  double sum = 0.0;
  for (size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    double worst = 0.0;
    bool finite = true;
    for (int c = 0; c < 3; ++c) {
      const double v = image.pixels[i][c];
      if (!std::isfinite(v)) finite = false;
      const double e = std::abs(v - double(truth.pixels[i][c]));
      sum += e * e;
      worst = std::max(worst, e);
    }
    if (!finite) {
      ++s.non_finite;
      continue;
    }
    per_pixel.push_back(worst);
    s.max_abs = std::max(s.max_abs, worst);
  }
  s.pixels = per_pixel.size() + s.non_finite;
  if (per_pixel.empty()) return s;
  s.rmse = std::sqrt(sum / double(3 * per_pixel.size()));
  const size_t k = std::min(per_pixel.size() - 1, size_t(std::ceil(0.99 * double(per_pixel.size()))) - 1);
  std::nth_element(per_pixel.begin(), per_pixel.begin() + long(k), per_pixel.end());
  s.p99 = per_pixel[k];
  return s;
}

const KindResult* ViewResult::find(const std::string& label) const {
  for (const auto& k : kinds)
    if (k.spec.label == label) return &k;
  return nullptr;
}

namespace {

// One view of the run: its draws and which of them the report measures.
struct ViewPlan {
  const scene::View* view;
  std::vector<SceneDraw> draws;
  std::vector<bool> subject;
  bool blurred = false;
};

// What the run draws: each view's plan, every variant any frame uses and the
// probes the views reflect.
struct RunPlan {
  std::vector<ViewPlan> views;
  std::vector<Features> features;
  std::set<const scene::Probe*> probes;
};

bool plan_run(const ResolvedScene& rs, const ReportOptions& o, RunPlan& plan, std::string& error) {
  std::vector<const scene::View*> views;
  for (const auto& name : o.views) {
    const scene::View* v = rs.scene.find_view(name);
    if (!v) return error = fmt::format("{}: no view named '{}'", rs.scene.file.string(), name), false;
    views.push_back(v);
  }
  if (o.views.empty())
    for (const auto& v : rs.scene.views) views.push_back(&v);
  if (views.empty()) return error = fmt::format("{}: the scene has no views", rs.scene.file.string()), false;
  plan.features = capture_variants(rs, o.capture.bounces);
  for (const scene::View* v : views) {
    ViewPlan p{v, view_draws(rs, *v), {}, false};
    const std::set<std::string> names(v->subjects.begin(), v->subjects.end());
    for (const auto& d : p.draws) {
      const bool s = d.is_view_object || names.count(d.instance->name) || (names.empty() && d.reflective());
      p.subject.push_back(s && d.reflective());
      if (s && d.features.reflection == ReflectionMode::blurred) p.blurred = true;
      if (d.reflective() && d.probe) plan.probes.insert(d.probe);
      plan.features.push_back(d.features);
      if (s && d.reflective())
        for (const auto& k : report_kinds(true, o.depth_steps))
          plan.features.push_back(with_correction(d.features, k.kind, k.depth_steps, k.distance_blur));
    }
    if (std::none_of(p.subject.begin(), p.subject.end(), [](bool b) { return b; }))
      return error = fmt::format("{}: view '{}' has no reflective subject to measure", rs.scene.file.string(), v->name),
             false;
    plan.views.push_back(std::move(p));
  }
  return true;
}

// A view's draw list, its subjects drawn with `kind` (their own features
// when unset).
std::vector<DrawItem> items_for(const ViewPlan& p, const VariantSet& variants,
                                const std::map<const scene::Probe*, Capture>& captures,
                                const std::optional<KindSpec>& kind) {
  std::vector<DrawItem> items;
  for (size_t i = 0; i < p.draws.size(); ++i) {
    const SceneDraw& d = p.draws[i];
    DrawItem it;
    it.draw = &d;
    Features f = d.features;
    if (kind && p.subject[i]) f = with_correction(f, kind->kind, kind->depth_steps, kind->distance_blur);
    it.variant = &variants.at(f);
    if (d.reflective() && d.probe) {
      const Capture& c = captures.at(d.probe);
      it.environment = &c.environment;
      it.probe = probe_values(*d.probe);
      it.probe.inverse_distance = &c.inverse_distance;
    }
    items.push_back(it);
  }
  return items;
}

// The masks and references a view's kinds are measured with.
struct ViewReference {
  std::vector<uint8_t> mask, on_mask, off_mask;
};

// One correction kind of a view, drawn and measured against the truth and
// the floor (its frame time the median of the repeats).
KindResult measure_kind(FrameRenderer& renderer, const ViewPlan& p, const std::vector<DrawItem>& items,
                        const FrameView& fv, const ReportOptions& o, const ViewResult& vr, const ViewReference& ref,
                        const KindSpec& k) {
  KindResult kr;
  kr.spec = k;
  std::vector<double> times;
  for (int r = 0; r < std::max(1, o.timing_repeats); ++r) {
    SceneFrame f = renderer.render(items, fv);
    times.push_back(f.seconds);
    if (r == 0) kr.image = std::move(f.color);
  }
  std::sort(times.begin(), times.end());
  kr.frame_ms = 1e3 * times[times.size() / 2];
  kr.error = error_stats(kr.image, vr.truth, ref.mask);
  kr.against_floor = error_stats(kr.image, vr.floor_image, ref.mask);
  kr.on_proxy = error_stats(kr.image, vr.truth, ref.on_mask);
  kr.off_proxy = error_stats(kr.image, vr.truth, ref.off_mask);
  kr.floor_on_proxy = error_stats(kr.image, vr.floor_image, ref.on_mask);
  kr.heat = heat_map(kr.image, vr.truth, ref.mask);
  for (size_t i = 0; i < p.draws.size(); ++i)
    if (p.subject[i]) {
      kr.fragment_instructions = items[i].variant->fragment_instructions;
      break;
    }
  return kr;
}

// A view: its truth, the floor (the exact-direction lookup), and every kind.
ViewResult measure_view(FrameRenderer& renderer, const SceneTracer& tracer, const ViewPlan& p,
                        const VariantSet& variants, const std::map<const scene::Probe*, Capture>& captures,
                        const ReportOptions& o) {
  const scene::View& v = *p.view;
  const vk::Camera cam{v.eye, v.target, v.up, v.fov_degrees};
  FrameView fv;
  fv.width = std::max(1, int(std::lround(v.width * o.view_scale)));
  fv.height = std::max(1, int(std::lround(v.height * o.view_scale)));
  fv.view_proj = cam.view_proj(fv.width, fv.height);
  fv.eye = v.eye;
  ViewResult vr;
  vr.view = v.name;
  vr.blurred = p.blurred;
  for (size_t i = 0; i < p.draws.size(); ++i)
    if (p.subject[i]) vr.subjects.push_back(p.draws[i].instance->name);
  const std::vector<DrawItem> own = items_for(p, variants, captures, std::nullopt);
  FrameView aov_view = fv;
  aov_view.aovs = true;
  const SceneFrame aovs = renderer.render(own, aov_view);
  ViewReference ref;
  ref.mask = subject_mask(aovs, p.subject);
  if (o.progress) o.progress("truth " + v.name, 0, 1);
  const TruthImage truth = render_truth(tracer, own, aovs, fv, o.truth);
  vr.truth = truth.color;
  vr.samples = p.blurred ? o.truth.samples : 0;
  double sum = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < ref.mask.size(); ++i)
    if (ref.mask[i]) {
      const glm::vec4 e = truth.std_error.pixels[i];
      sum += double(e.x * e.x + e.y * e.y + e.z * e.z) / 3.0;
      ++n;
    }
  vr.truth_std_error = n ? std::sqrt(sum / double(n)) : 0.0;
  vr.floor_image = render_floor(own, aovs, truth, fv);
  vr.floor = error_stats(vr.floor_image, vr.truth, ref.mask);
  std::tie(ref.on_mask, ref.off_mask) = split_by_proxy(ref.mask, own, aovs, truth);
  vr.on_proxy_pixels = size_t(std::count(ref.on_mask.begin(), ref.on_mask.end(), uint8_t(1)));
  vr.off_proxy_pixels = size_t(std::count(ref.off_mask.begin(), ref.off_mask.end(), uint8_t(1)));
  vr.floor_off_proxy = error_stats(vr.floor_image, vr.truth, ref.off_mask);
  vr.texel_bound = texel_variation(own, aovs, truth, ref.on_mask);
  for (const KindSpec& k : report_kinds(p.blurred, o.depth_steps))
    vr.kinds.push_back(measure_kind(renderer, p, items_for(p, variants, captures, k), fv, o, vr, ref, k));
  return vr;
}

}  // namespace

bool run_probe_report(const vk::Context& ctx, const ResolvedScene& rs, const ReportOptions& o, ProbeReport& out,
                      std::string& error) {
  auto progress = [&](const std::string& stage, size_t done, size_t total) {
    if (o.progress) o.progress(stage, done, total);
  };
  out.device = ctx.device_name();
  out.scene = rs.scene.file.string();
  RunPlan plan;
  if (!plan_run(rs, o, plan, error)) return false;
  // Every variant the run draws with, compiled once up front.
  VariantSet variants;
  progress("compile", 0, 1);
  if (!variants.build(plan.features, o.cache, o.threads, error)) return false;
  progress("compile", 1, 1);
  // Rays that escape the geometry see the environment, in the captures and
  // in the truth alike.
  std::optional<BakedEnvironment> environment;
  if (!background_of(rs.scene, environment, error)) return false;
  const cube::Chain* background = environment ? &environment->chain : nullptr;
  FrameRenderer renderer(ctx);
  std::map<const scene::Probe*, Capture> captures;
  for (const scene::Probe* p : plan.probes) {
    CaptureOptions co = o.capture;
    co.progress = o.progress;
    co.background = background;
    Capture c = capture_probe(renderer, rs, variants, *p, co);
    out.capture_seconds += c.capture_seconds;
    out.bake_seconds += c.bake_seconds;
    out.face_size = c.environment.size();
    out.levels = c.environment.level_count();
    captures.emplace(p, std::move(c));
  }
  SceneTracer tracer(rs, background);
  for (size_t i = 0; i < plan.views.size(); ++i) {
    progress("views", i, plan.views.size());
    out.views.push_back(measure_view(renderer, tracer, plan.views[i], variants, captures, o));
  }
  progress("views", plan.views.size(), plan.views.size());
  return true;
}

}  // namespace glint::probes
