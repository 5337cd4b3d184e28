// Stage 5: every view rendered over the persistent renderer with the probe
// chains as their files hold them (the environment behind it), or taken
// from the stage cache; the pixels each subject covers counted, and a view
// whose subjects cover nothing, or that draws nothing, refused.
#include <fmt/format.h>

#include "glint/base/hash.hpp"
#include "glint/image/rgba_file.hpp"
#include "glint/probes/environment.hpp"
#include "glint/runtime/renderer.hpp"
#include "out_paths.hpp"
#include "stages.hpp"

namespace glint::scene_build::stages {
namespace {

// The stage key of a view: the scene's inputs, the view and its size, the
// SPIR-V of every draw and the bytes of every chain a draw samples.
std::string view_key(const LoadedScene& scene, const ViewPlan& vp, const std::vector<probes::SceneDraw>& draws,
                     const CompiledScene& compiled, const BakedProbes& baked,
                     const std::map<std::string, const ProbeOutput*>& probes) {
  Hasher h;
  h.add("glint-build-view-v3").add(scene.key.content).add(vp.name).add(fmt::format("{}x{}", vp.width, vp.height));
  h.add(baked.environment ? content_hash(baked.environment->env_bytes) : "");
  for (const auto& d : draws) {
    h.add(spirv_of(compiled.variants.at(d.features)));
    if (d.reflective() && d.probe) h.add(content_hash(probes.at(d.probe->name)->env_bytes));
  }
  return h.hex();
}

// The camera of a view, its clip planes the view's or from the bounds of
// what it draws (docs/scene.md, "Views").
vk::Camera view_camera(const scene::View& v, const std::vector<probes::SceneDraw>& draws) {
  vk::Camera cam{v.eye, v.target, v.up, v.fov_degrees};
  const probes::ClipPlanes clip = probes::clip_planes(probes::bounds_of(draws), v.eye);
  cam.far = v.far > 0 ? v.far : std::max(clip.far, v.near * 2);
  cam.near = v.near > 0 ? v.near : std::min(clip.near, cam.far * 1e-4);
  return cam;
}

// Pixels per subject (an instance, a placement's instances, an object);
// every draw when the view names none.
std::map<std::string, uint64_t> coverage(const scene::View& v, const std::vector<probes::SceneDraw>& draws,
                                         const std::vector<int>& per_pixel) {
  std::vector<uint64_t> per_draw(draws.size(), 0);
  for (int k : per_pixel)
    if (k >= 0) ++per_draw[size_t(k)];
  std::map<std::string, uint64_t> out;
  for (const auto& s : v.subjects) out[s] = 0;
  for (size_t k = 0; k < draws.size(); ++k) {
    const scene::Instance& in = *draws[k].instance;
    if (v.subjects.empty()) out[in.name] += per_draw[k];
    for (const std::string& key : {in.name, in.placement})
      if (!key.empty() && out.count(key) && !v.subjects.empty()) out[key] += per_draw[k];
  }
  return out;
}

// A view must show something: each subject at least a pixel, and some draw.
bool shows_its_subjects(Run& run, const scene::View& v, const std::map<std::string, uint64_t>& pixels) {
  uint64_t total = 0;
  for (const auto& [name, n] : pixels) total += n;
  if (total == 0 && v.subjects.empty())
    return run.fail(fmt::format("{}: view '{}': draws nothing: no surface covers a pixel (look at the scene's bounds, "
                                "or set the view's near and far)",
                                run.rq.scene.string(), v.name)),
           false;
  bool ok = true;
  for (const auto& s : v.subjects)
    if (pixels.at(s) == 0) {
      run.fail(fmt::format("{}: view '{}': its subject '{}' covers no pixel (behind the camera, outside the frame, "
                           "hidden, or beyond the clip planes)",
                           run.rq.scene.string(), v.name, s));
      ok = false;
    }
  return ok;
}

bool render(Run& run, const ViewPlan& vp, const std::vector<probes::SceneDraw>& draws, const CompiledScene& compiled,
            const BakedProbes& baked, const std::map<std::string, const ProbeOutput*>& probes, ViewOutput& vo) {
  std::vector<probes::DrawItem> items;
  for (const auto& d : draws) {
    probes::DrawItem it;
    it.draw = &d;
    it.variant = &compiled.variants.at(d.features);
    if (d.reflective() && d.probe) {
      const ProbeOutput& p = *probes.at(d.probe->name);
      it.environment = &p.environment;
      it.probe = probes::probe_values(*d.probe);
      it.probe.inverse_distance = &p.inverse_distance;
    } else if (d.reflects_environment) {
      it.environment = &baked.environment->environment;
    }
    items.push_back(it);
  }
  const scene::View& v = *vp.view;
  const vk::Camera cam = view_camera(v, draws);
  probes::FrameView fv;
  fv.width = vp.width;
  fv.height = vp.height;
  fv.view_proj = cam.view_proj(fv.width, fv.height);
  fv.eye = v.eye;
  fv.aovs = true;  // which draw covers each pixel
  probes::SceneFrame frame = run.gpu().render(items, fv);
  vo.pixels = coverage(v, draws, frame.draw);
  if (!shows_its_subjects(run, v, vo.pixels)) return false;
  if (baked.environment) probes::fill_background(frame.color, frame.draw, cam, baked.environment->environment);
  std::string error;
  if (!image::encode_image(view_file(vp.name, ".exr"), frame.color, vo.exr, error) ||
      !image::encode_image(view_file(vp.name, ".png"), frame.color, vo.png, error))
    return run.fail(error), false;
  return true;
}

}  // namespace

std::optional<RenderedViews> render_views(Run& run, const LoadedScene& scene, const BuildPlan& plan,
                                          const CompiledScene& compiled, const BakedProbes& baked) {
  const auto t0 = Clock::now();
  std::map<std::string, const ProbeOutput*> probes;
  for (const auto& p : baked.probes) probes[p.plan->name] = &p;
  RenderedViews out;
  for (size_t vi = 0; vi < plan.views.size(); ++vi) {
    const ViewPlan& vp = plan.views[vi];
    const std::vector<probes::SceneDraw> draws = probes::view_draws(scene.rs, *vp.view);
    const std::string stage_key = view_key(scene, vp, draws, compiled, baked, probes);
    ViewOutput vo{&vp, {}, {}, {}};
    Blobs blobs;
    if (run.load_stage(stage_key, blobs) && blobs.count("view.exr") && blobs.count("view.png") &&
        blobs.count("pixels.json")) {
      vo.exr = blobs["view.exr"];
      vo.png = blobs["view.png"];
      vo.pixels = nlohmann::json::parse(blobs["pixels.json"]).get<std::map<std::string, uint64_t>>();
    } else {
      // A failure inside the render (a device allocation) names the view.
      try {
        if (!render(run, vp, draws, compiled, baked, probes, vo)) return std::nullopt;
      } catch (const std::exception& e) {
        return run.fail(fmt::format("{}: view '{}': {}", run.rq.scene.string(), vp.name, e.what()));
      }
      run.store_stage(stage_key,
                      {{"view.exr", vo.exr}, {"view.png", vo.png}, {"pixels.json", nlohmann::json(vo.pixels).dump()}});
      ++run.out.work.views_rendered;
    }
    out.views.push_back(std::move(vo));
    run.progress("views", vi + 1, plan.views.size());
  }
  out.seconds = since(t0);
  return out;
}

}  // namespace glint::scene_build::stages
