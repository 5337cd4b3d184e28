// Ray-traced truth for a view's reflections: for every covered pixel the
// reflected ray from P (position and normal from the AOV pass) is traced
// through the scene's triangles, and the hit is shaded with the same local
// model the capture uses, with the eye at P. Blurred reflections integrate
// that radiance over the gloss lobe by Monte Carlo, with a stated error.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "glint/probes/frame.hpp"
#include "glint/truth/raytracer.hpp"

namespace glint::probes {

class SceneTracer {
 public:
  // The scene's own draws (never a view's objects, which no probe sees);
  // `environment` (the scene's, baked; null for none) is what a ray that
  // leaves the scene sees.
  explicit SceneTracer(const ResolvedScene& rs, const cube::Chain* environment = nullptr);
  // Radiance arriving at `origin` from `direction`: the local colour of the
  // first surface hit, seen from `origin`; the environment (0 without one)
  // when the ray leaves the scene.
  glm::dvec3 radiance(const glm::dvec3& origin, const glm::dvec3& direction) const;
  glm::dvec3 background(const glm::dvec3& direction) const;
  std::optional<truth::Hit> trace(const glm::dvec3& origin, const glm::dvec3& direction) const;
  glm::dvec3 shade(const glm::dvec3& origin, const truth::Hit& hit) const;

 private:
  std::vector<const SceneDraw*> draws_;
  const cube::Chain* environment_ = nullptr;
  std::unique_ptr<truth::RayTracer> tracer_;
};

struct TruthOptions {
  int samples = 256;    // lobe samples per blurred pixel
  uint64_t seed = 1;
  int threads = 0;      // 0: core count; results do not depend on it
};

struct TruthImage {
  ImageRGBA color;      // the truth of every covered pixel
  ImageRGBA hit;        // xyz: where the mirror ray hits, w = 1 (0: it left the scene)
  ImageRGBA std_error;  // Monte Carlo standard error per pixel (0 for mirrors)
};

// `frame` must carry AOVs, rendered from `view` with `draws`.
TruthImage render_truth(const SceneTracer& tracer, const std::vector<DrawItem>& draws, const SceneFrame& frame,
                        const FrameView& view, const TruthOptions& options);

// The lookup the method cannot beat with this capture: the captured chain
// read in the exact direction of the traced hit X − C (what a perfect
// correction would look up), mixed like the shader mixes. Per pixel.
ImageRGBA render_floor(const std::vector<DrawItem>& draws, const SceneFrame& frame, const TruthImage& truth,
                       const FrameView& view);


}  // namespace glint::probes
