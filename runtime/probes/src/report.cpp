// The probes report's files: JSON, CSV, side-by-side pictures, the stated
// targets and the markdown section of docs/probes.md.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "glint/base/atomic_file.hpp"
#include "glint/base/names.hpp"
#include "glint/probes/report.hpp"
#include "glint/image/rgba_file.hpp"

namespace glint::probes {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

json stats_json(const ErrorStats& s) {
  return {{"pixels", s.pixels}, {"rmse", s.rmse}, {"p99", s.p99}, {"max_abs", s.max_abs}, {"non_finite", s.non_finite}};
}

// Columns: truth, then every kind; row 2: the floor, then the heat maps
// (|error| against the truth, scaled so the worst kind's 99th percentile is
// white).
ImageRGBA side_by_side(const ViewResult& v) {
  const int w = v.truth.width, h = v.truth.height, gap = 2;
  const int cols = 1 + int(v.kinds.size());
  ImageRGBA out{cols * w + (cols - 1) * gap, 2 * h + gap, {}};
  out.pixels.assign(size_t(out.width) * size_t(out.height), glm::vec4(1.0f));
  double scale = 1e-6;
  for (const auto& k : v.kinds) scale = std::max(scale, k.error.p99);
  auto blit = [&](const ImageRGBA& img, int col, int row, float mul) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        glm::vec4 p = img.at(x, y) * mul;
        p.a = 1.0f;
        out.at(col * (w + gap) + x, row * (h + gap) + y) = p;
      }
  };
  blit(v.truth, 0, 0, 1.0f);
  blit(v.floor_image, 0, 1, 1.0f);
  for (size_t i = 0; i < v.kinds.size(); ++i) {
    blit(v.kinds[i].image, int(i) + 1, 0, 1.0f);
    blit(v.kinds[i].heat, int(i) + 1, 1, float(1.0 / scale));
  }
  return out;
}

std::string pct(double num, double den) { return den > 0 ? fmt::format("{:.0f} %", 100.0 * num / den) : "-"; }

}  // namespace

std::vector<TargetCheck> check_targets(const ProbeReport& r) {
  std::vector<TargetCheck> out;
  for (const auto& v : r.views) {
    const KindResult* none = v.find("none");
    const KindResult* box = v.find("box");
    const KindResult* depth = v.find("depth");
    if (!none || !box || !depth) continue;
    if (v.view.find("mirror") != std::string::npos) {
      // Judged where the mirror's rays reach the proxy (the room's walls):
      // elsewhere no proxy can be right, which the off-proxy columns show.
      out.push_back({fmt::format("{}: box within the texel bound of the exact-direction lookup (rays reaching the walls)",
                                 v.view),
                     box->floor_on_proxy.rmse <= v.texel_bound,
                     fmt::format("box vs exact lookup RMSE {:.3g}, texel bound {:.3g} over {} px",
                                 box->floor_on_proxy.rmse, v.texel_bound, v.on_proxy_pixels)});
      out.push_back({fmt::format("{}: none is not within that bound", v.view),
                     none->floor_on_proxy.rmse > v.texel_bound,
                     fmt::format("none vs exact lookup RMSE {:.3g}, texel bound {:.3g}", none->floor_on_proxy.rmse,
                                 v.texel_bound)});
    }
    if (v.view.find("tap") != std::string::npos)
      out.push_back({fmt::format("{}: depth at least 3x lower RMSE than box", v.view),
                     depth->error.rmse * 3.0 <= box->error.rmse,
                     fmt::format("depth {:.4g}, box {:.4g} ({:.2f}x); off the proxy depth {:.4g}, box {:.4g}, "
                                 "exact lookup {:.4g}",
                                 depth->error.rmse, box->error.rmse,
                                 box->error.rmse / std::max(depth->error.rmse, 1e-12), depth->off_proxy.rmse,
                                 box->off_proxy.rmse, v.floor_off_proxy.rmse)});
    out.push_back({fmt::format("{}: depth no worse than box", v.view), depth->error.rmse <= box->error.rmse * 1.001,
                   fmt::format("depth {:.4g}, box {:.4g}", depth->error.rmse, box->error.rmse)});
    if (v.blurred)
      for (const char* base : {"box", "depth"}) {
        const KindResult* plain = v.find(base);
        const KindResult* blur = v.find(std::string(base) + "+blur");
        if (!plain || !blur) continue;
        const double gain = plain->error.rmse - blur->error.rmse;
        out.push_back({fmt::format("{}: distance-aware blur with {} (measured, not required)", v.view, base),
                       gain > 0.0,
                       fmt::format("{} {:.4g} -> {}+blur {:.4g} ({} {})", base, plain->error.rmse, base,
                                   blur->error.rmse, gain > 0 ? "closer by" : "farther by",
                                   pct(std::abs(gain), plain->error.rmse))});
      }
    for (const auto& k : v.kinds)
      if (k.error.non_finite)
        out.push_back({fmt::format("{}: {} has no NaN/Inf", v.view, k.spec.label), false,
                       fmt::format("{} non-finite pixels", k.error.non_finite)});
  }
  return out;
}

bool write_probe_report(const fs::path& dir, const ProbeReport& r, const std::string& command, std::string& error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return error = fmt::format("{}: {}", dir.string(), ec.message()), false;
  json j;
  j["command"] = command;
  j["device"] = r.device;
  j["scene"] = r.scene;
  j["probe"] = {{"face_size", r.face_size}, {"levels", r.levels}, {"capture_seconds", r.capture_seconds},
                {"bake_seconds", r.bake_seconds}};
  std::string csv =
      "view,kind,pixels,rmse,p99,max_abs,rmse_on_proxy,rmse_off_proxy,rmse_vs_exact_lookup_on_proxy,frame_ms,"
      "fragment_instructions\n";
  for (const auto& v : r.views) {
    json jv;
    jv["view"] = v.view;
    jv["subjects"] = v.subjects;
    jv["blurred"] = v.blurred;
    jv["truth"] = {{"samples", v.samples}, {"rms_standard_error", v.truth_std_error}};
    jv["exact_lookup"] = stats_json(v.floor);
    jv["texel_bound"] = v.texel_bound;
    jv["pixels_on_proxy"] = v.on_proxy_pixels;
    jv["pixels_off_proxy"] = v.off_proxy_pixels;
    jv["exact_lookup_off_proxy"] = stats_json(v.floor_off_proxy);
    for (const auto& k : v.kinds) {
      jv["kinds"].push_back({{"kind", k.spec.label},
                             {"error", stats_json(k.error)},
                             {"against_exact_lookup", stats_json(k.against_floor)},
                             {"on_proxy", stats_json(k.on_proxy)},
                             {"off_proxy", stats_json(k.off_proxy)},
                             {"on_proxy_against_exact_lookup", stats_json(k.floor_on_proxy)},
                             {"frame_ms", k.frame_ms},
                             {"fragment_instructions", k.fragment_instructions}});
      csv += fmt::format("{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.4f},{}\n", v.view, k.spec.label,
                         k.error.pixels, k.error.rmse, k.error.p99, k.error.max_abs, k.on_proxy.rmse,
                         k.off_proxy.rmse, k.floor_on_proxy.rmse, k.frame_ms, k.fragment_instructions);
    }
    j["views"].push_back(jv);
    if (!image::write_image(under(dir, output_path({v.view + ".png"})), side_by_side(v), error)) return false;
  }
  for (const auto& t : check_targets(r))
    j["targets"].push_back({{"target", t.name}, {"passed", t.passed}, {"detail", t.detail}});
  if (!write_file_atomic(dir / "probes.json", j.dump(2) + "\n", error)) return false;
  if (!write_file_atomic(dir / "probes.csv", csv, error)) return false;
  return true;
}

std::string probes_markdown(const ProbeReport& r, const std::string& image_dir, const std::string& command) {
  std::string md;
  md += fmt::format("Measured on {} with probe faces of {}² and {} levels (capture {:.2f} s, bake {:.2f} s).\n\n",
                    r.device, r.face_size, r.levels, r.capture_seconds, r.bake_seconds);
  for (const auto& v : r.views) {
    md += fmt::format("### {}\n\n", v.view);
    md += fmt::format("![{}: truth, then each kind; below: the exact-direction lookup, then error heat maps]({}/{}.png)\n\n",
                      v.view, image_dir, v.view);
    md += fmt::format("Subjects: {}. Truth: {}. Exact-direction lookup: RMSE {:.4g}, p99 {:.4g}; texel bound {:.4g}.\n\n",
                      fmt::join(v.subjects, ", "),
                      v.samples ? fmt::format("{} lobe samples per pixel, RMS standard error {:.2g}", v.samples,
                                              v.truth_std_error)
                                : std::string("one mirror ray per pixel"),
                      v.floor.rmse, v.floor.p99, v.texel_bound);
    md += fmt::format("Rays reaching the proxy: {} px; reaching objects inside it: {} px (exact lookup there: RMSE {:.4g}).\n\n",
                      v.on_proxy_pixels, v.off_proxy_pixels, v.floor_off_proxy.rmse);
    md += "| kind | RMSE | p99 | RMSE on proxy | RMSE off proxy | vs exact lookup, on proxy | frame (ms) | fragment instructions |\n";
    md += "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const auto& k : v.kinds)
      md += fmt::format("| {} | {:.4g} | {:.4g} | {:.4g} | {:.4g} | {:.4g} | {:.2f} | {} |\n", k.spec.label,
                        k.error.rmse, k.error.p99, k.on_proxy.rmse, k.off_proxy.rmse, k.floor_on_proxy.rmse,
                        k.frame_ms, k.fragment_instructions);
    md += "\n";
  }
  md += "### Targets\n\n| target | result | numbers |\n| --- | --- | --- |\n";
  for (const auto& t : check_targets(r))
    md += fmt::format("| {} | {} | {} |\n", t.name, t.passed ? "met" : "**not met**", t.detail);
  md += fmt::format("\nReproduce:\n\n```sh\n{}\n```\n", command);
  return md;
}

}  // namespace glint::probes
