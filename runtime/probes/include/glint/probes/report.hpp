// `glint probes --report`: every view of a scene rendered with every
// correction kind on Vulkan, against ray-traced truth: error over the
// subjects' pixels, frame time and fragment-shader size, i.e. the method's
// error against its run time. The run (report_run.cpp) and the files it
// writes (report.cpp) are separate.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "glint/probes/capture.hpp"
#include "glint/probes/truth.hpp"

namespace glint::probes {

// One correction setting a view's subjects are drawn with.
struct KindSpec {
  std::string label;  // "none", "offset", "sphere", "box", "depth", "box+blur", "depth+blur"
  CorrectionKind kind = CorrectionKind::none;
  int depth_steps = 0;
  bool distance_blur = false;
};
// The five kinds, plus the distance-aware blur of box and depth for views
// with blurred subjects.
std::vector<KindSpec> report_kinds(bool blurred, int depth_steps);

// Error of `image` against `truth` over the masked pixels (max channel per
// pixel for the percentile; RMSE over all channels).
struct ErrorStats {
  size_t pixels = 0;
  double rmse = 0.0;
  double p99 = 0.0;
  double max_abs = 0.0;
  size_t non_finite = 0;
};
ErrorStats error_stats(const ImageRGBA& image, const ImageRGBA& truth, const std::vector<uint8_t>& mask);

struct KindResult {
  KindSpec spec;
  ErrorStats error;           // against the truth
  ErrorStats against_floor;   // against the exact-direction lookup
  // The same split by where the traced mirror ray lands: on the proxy's
  // surface (the room's walls) or on an object inside it (where a proxy is
  // wrong by construction).
  ErrorStats on_proxy, off_proxy;      // against the truth
  ErrorStats floor_on_proxy;           // against the exact-direction lookup
  double frame_ms = 0.0;      // median GPU frame time on this device
  size_t fragment_instructions = 0;
  ImageRGBA image, heat;
};

struct ViewResult {
  std::string view;
  std::vector<std::string> subjects;
  bool blurred = false;
  int samples = 0;             // Monte Carlo samples per blurred pixel (0: mirror truth)
  double truth_std_error = 0;  // RMS of the per-pixel standard errors
  ErrorStats floor;            // the exact-direction lookup against the truth
  double texel_bound = 0.0;    // RMS radiance change of one texel at the exact directions, on-proxy pixels
  size_t on_proxy_pixels = 0, off_proxy_pixels = 0;
  ErrorStats floor_off_proxy;  // the exact-direction lookup against the truth where the proxy is wrong
  std::vector<KindResult> kinds;
  ImageRGBA truth, floor_image;
  const KindResult* find(const std::string& label) const;
};

struct ReportOptions {
  std::vector<std::string> views;  // empty: every view
  TruthOptions truth;
  int timing_repeats = 5;
  double view_scale = 1.0;  // multiplies every view's size (tests run small)
  int depth_steps = 4;
  std::optional<std::filesystem::path> cache;
  int threads = 0;
  CaptureOptions capture;
  std::function<void(const std::string& stage, size_t done, size_t total)> progress;
};

struct ProbeReport {
  std::string device;
  std::string scene;
  int face_size = 0, levels = 0;
  double capture_seconds = 0.0, bake_seconds = 0.0;
  std::vector<ViewResult> views;
};

// Captures the probes the views use, renders and measures every view.
bool run_probe_report(const vk::Context& ctx, const ResolvedScene& rs, const ReportOptions& o, ProbeReport& out,
                      std::string& error);

// The targets as stated checks, each with its verdict and numbers.
struct TargetCheck {
  std::string name;
  bool passed = false;
  std::string detail;
};
std::vector<TargetCheck> check_targets(const ProbeReport& r);

// DIR/probes.json, DIR/probes.csv, DIR/VIEW.png (truth | kinds…, heat maps
// below) and the markdown section docs/probes.md embeds.
bool write_probe_report(const std::filesystem::path& dir, const ProbeReport& r, const std::string& command,
                        std::string& error);
std::string probes_markdown(const ProbeReport& r, const std::string& image_dir, const std::string& command);

}  // namespace glint::probes
