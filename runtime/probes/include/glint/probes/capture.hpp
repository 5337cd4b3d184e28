// The capture pass of a reflection probe: the scene rendered on Vulkan into
// the six faces of a cube from the probe's centre C, with every draw's local
// colour (reflective surfaces show their own colour; with bounces ≥ 1 they
// show the previous capture), the inverse distance 1/|X − C| per texel for
// `depth` corrections, and the gloss chain baked from level 0 by the baker.
#pragma once

#include <array>
#include <functional>
#include <string>

#include "glint/baker/filter.hpp"
#include "glint/cubemap/cube.hpp"
#include "glint/probes/frame.hpp"

namespace glint::probes {

struct CaptureOptions {
  int face_size = 0;   // 0: the probe's
  int levels = 0;      // 0: filter.layout's level count when set, else the linear chain down to 1×1
  int bounces = 0;     // 0: reflective surfaces show their local colour
  // What a texel no surface covers shows: the scene's environment (level
  // 0, bilinear); null: black.
  const cube::Chain* background = nullptr;
  bake::FilterOptions filter;
  std::function<void(const std::string& stage, size_t done, size_t total)> progress;
};

struct Capture {
  cube::Chain environment;       // level 0 captured, levels ≥ 1 baked
  cube::Chain inverse_distance;  // one level, channel r = 1/|X − C|, 0 = nothing hit
  std::array<size_t, 6> covered{};  // per face: texels some surface covers
  double capture_seconds = 0.0;  // GPU face renders
  double bake_seconds = 0.0;
};

// What capturing and baking a probe of `face_size`² faces takes at its
// peak, for the memory budget (budget.hpp): 192 bytes a level-0 texel and
// 64 MiB besides (the six face renders, the chains as captured and baked,
// their encodings). Measured: 172–179 bytes a texel at 256²–1024²
// (glint build, peak RSS), rounded up.
uint64_t capture_bytes(int face_size);

// The level count a capture of `face_size`² faces bakes under `options`.
int chain_levels(const CaptureOptions& options, int face_size);

// The variants a capture of this scene draws with (to build beforehand).
std::vector<Features> capture_variants(const ResolvedScene& rs, int bounces);

// Renders and bakes one probe. Throws std::runtime_error on Vulkan or baker
// failures.
Capture capture_probe(FrameRenderer& renderer, const ResolvedScene& rs, const VariantSet& variants,
                      const scene::Probe& probe, const CaptureOptions& options);

// KTX2 key/value data recorded with a captured chain (probe, C, proxy, gloss
// mapping, the environment it saw: `environment`, its content hash or ""),
// so a consumer needs no side channel.
std::map<std::string, std::string> capture_key_values(const scene::Probe& probe, const CaptureOptions& options,
                                                      bool inverse_distance, const std::string& environment = "");

}  // namespace glint::probes
