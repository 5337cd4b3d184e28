// Stage 5: every view rendered over the persistent renderer with the probe
// chains as their files hold them, or taken from the stage cache.
#include <fmt/format.h>

#include "glint/base/hash.hpp"
#include "glint/image/rgba_file.hpp"
#include "glint/runtime/renderer.hpp"
#include "out_paths.hpp"
#include "stages.hpp"

namespace glint::scene_build::stages {
namespace {

// The stage key of a view: the scene's inputs, the view and its size, the
// SPIR-V of every draw and the bytes of every chain a draw samples.
std::string view_key(const LoadedScene& scene, const ViewPlan& vp, const std::vector<probes::SceneDraw>& draws,
                     const CompiledScene& compiled, const std::map<std::string, const ProbeOutput*>& probes) {
  Hasher h;
  h.add("glint-build-view-v2").add(scene.key.content).add(vp.name).add(fmt::format("{}x{}", vp.width, vp.height));
  for (const auto& d : draws) {
    h.add(spirv_of(compiled.variants.at(d.features)));
    if (d.reflective() && d.probe) h.add(content_hash(probes.at(d.probe->name)->env_bytes));
  }
  return h.hex();
}

bool render(Run& run, const ViewPlan& vp, const std::vector<probes::SceneDraw>& draws, const CompiledScene& compiled,
            const std::map<std::string, const ProbeOutput*>& probes, ViewOutput& vo) {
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
    }
    items.push_back(it);
  }
  const scene::View& v = *vp.view;
  const vk::Camera cam{v.eye, v.target, v.up, v.fov_degrees};
  probes::FrameView fv;
  fv.width = vp.width;
  fv.height = vp.height;
  fv.view_proj = cam.view_proj(fv.width, fv.height);
  fv.eye = v.eye;
  const probes::SceneFrame frame = run.gpu().render(items, fv);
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
    const std::string stage_key = view_key(scene, vp, draws, compiled, probes);
    ViewOutput vo{&vp, {}, {}};
    Blobs blobs;
    if (run.load_stage(stage_key, blobs) && blobs.count("view.exr") && blobs.count("view.png")) {
      vo.exr = blobs["view.exr"];
      vo.png = blobs["view.png"];
    } else {
      // A failure inside the render (a device allocation) names the view.
      try {
        if (!render(run, vp, draws, compiled, probes, vo)) return std::nullopt;
      } catch (const std::exception& e) {
        return run.fail(fmt::format("{}: view '{}': {}", run.rq.scene.string(), vp.name, e.what()));
      }
      run.store_stage(stage_key, {{"view.exr", vo.exr}, {"view.png", vo.png}});
      ++run.out.work.views_rendered;
    }
    out.views.push_back(std::move(vo));
    run.progress("views", vi + 1, plan.views.size());
  }
  out.seconds = since(t0);
  return out;
}

}  // namespace glint::scene_build::stages
