// Pixel verification: the GPU frame of a draw against the CPU reference
// evaluated from the same draw's AOVs. Tolerances are per precision
// (docs/verification.md).
#pragma once

#include <map>

#include <string>

#include "glint/base/features.hpp"
#include "glint/compiler/material.hpp"
#include "glint/runtime/renderer.hpp"

namespace glint::vk {

// A pixel fails when |gpu - ref| > abs + rel * |ref| in any channel.
struct Tolerance {
  double abs = 0.0;
  double rel = 0.0;
};
Tolerance tolerance_for(Precision p);

struct Comparison {
  size_t pixels = 0;       // covered in both the frame and the AOVs
  size_t over = 0;         // pixels over tolerance
  size_t non_finite = 0;   // NaN or Inf in the GPU output
  size_t coverage_mismatch = 0;  // drawn by the variant xor by the AOV pass
  size_t allowed_coverage_mismatch = 0;  // another API's rasteriser may differ at edges
  double max_abs = 0.0;
  double max_rel = 0.0;    // relative to max(|ref|, 1e-3)
  double rmse = 0.0;
  double psnr = 0.0;       // against the reference's peak value
  bool passed() const {
    return pixels > 0 && over == 0 && non_finite == 0 && coverage_mismatch <= allowed_coverage_mismatch;
  }
  std::string summary() const;
};

// Bilinear, repeat-addressed lookup as a Vulkan linear sampler does it.
glm::dvec3 sample_texture(const ImageRGBA& image, const glm::dvec2& uv);

// Compares `frame` (rendered from `draw` with `features`) against the
// reference; `heat` (optional) receives |gpu - ref| per pixel.
Comparison compare(const Frame& frame, const Draw& draw, const Features& features, Tolerance tol,
                   ImageRGBA* heat = nullptr);

// Uniform values a material feeds its variant: constants, and parameter
// defaults.
reference::MaterialValues material_values(const Material& m);
// The same with the parameters in `params` (name → value, a float's in .x)
// in place of their defaults: a scene draw's values.
reference::MaterialValues material_values(const Material& m, const std::map<std::string, glm::dvec3>& params);

}  // namespace glint::vk
