// `glint bake`: an environment map (lat-long, cross or six faces) → cube
// level 0 → gloss-blurred mip chain → KTX2, with optional EXR/PNG views; and
// `glint bake --report DIR`, the error-against-run-time sweep.
#include <algorithm>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "cli_common.hpp"
#include "glint/base/budget.hpp"
#include "commands.hpp"
#include "console.hpp"
#include "layout_option.hpp"
#include "glint/baker/baker.hpp"
#include "glint/baker/cube_io.hpp"
#include "glint/baker/end_to_end.hpp"
#include "glint/baker/report.hpp"
#include "glint/baker_vulkan/filter_vulkan.hpp"
#include "glint/base/atomic_file.hpp"
#include "glint/base/thread_pool.hpp"
#include "glint/cubemap/ktx2.hpp"

namespace fs = std::filesystem;

namespace glint::cli {
namespace {

struct BakeArgs {
  std::string input, output;
  int size = 256;
  bool size_given = false;  // --report defaults to kReportSize instead
  int levels = 0;  // 0: the full chain
  std::string method = "fast";
  double quality = 0;
  int samples = 0;
  std::string lobe = "phong";
  int threads = 0;
  GlossMapping gloss;
  uint64_t memory_budget = 0;
  std::string negative = "clamp";
  std::string format = "auto";
  std::string exr_dir, cross_dir, preview_dir;
  double exposure = 0;
  std::string device;
  std::string report_dir, update_doc;
  std::vector<std::string> report_maps;
  int report_small = 0;
  std::string layout = "texel";
  double texels = bake::kLayoutTexels;
  size_t end_to_end = 0;  // lookups per direction set; 0: not judged
  bool quiet = false;
};

// exact integrates every output texel over every source texel: the
// reference, affordable only for small faces.
constexpr int kExactMaxSize = 64;
// --report's face size and lookups per direction set unless given: what
// stays affordable for every method on both layouts and several maps.
constexpr int kReportSize = 128;
constexpr size_t kReportLookups = 2000;

int fail(const std::string& m) { return fmt::print(stderr, "glint: error: {}\n", m), kExitUserError; }

// The chain judged end to end against the source map, beside the floor of
// its layout (baker/end_to_end.hpp), per gloss band and direction set.
int print_end_to_end(const BakeArgs& a, const cube::Chain& chain, const bake::FilterOptions& o) {
  bake::LatLong source;
  std::string error;
  if (!bake::load_latlong(a.input, bake::NegativeRule::clamp, source, error))
    return fail(fmt::format("--end-to-end needs a lat-long source map: {}", error));
  bake::FilterOptions fo = o;
  fo.progress = nullptr;
  const bake::EndToEnd e = bake::judge_end_to_end(chain, source, bake::make_lookups(source, a.end_to_end, 1), fo);
  fmt::print("end to end against the convolved source ({} lookups per set; rel RMSE, p99; floor = exact chain of "
             "this layout):\n",
             a.end_to_end);
  fmt::print("{:<13} {:>9} {:>9} {:>9} {:>9}   {:>9} {:>9} {:>9} {:>9}\n", "gloss", "uniform", "p99", "floor",
             "p99", "peaks", "p99", "floor", "p99");
  for (size_t b = 0; b < bake::kGlossBands; ++b)
    fmt::print("[{:.2f}, {:.2f}) {:>9.4f} {:>9.4f} {:>9.4f} {:>9.4f}   {:>9.4f} {:>9.4f} {:>9.4f} {:>9.4f}\n",
               bake::kGlossBandEdges[b], bake::kGlossBandEdges[b + 1], e.uniform[b].rel_rmse, e.uniform[b].p99,
               e.floor_uniform[b].rel_rmse, e.floor_uniform[b].p99, e.near_peak[b].rel_rmse, e.near_peak[b].p99,
               e.floor_near_peak[b].rel_rmse, e.floor_near_peak[b].p99);
  return kExitOk;
}

int run_report(const BakeArgs& a) {
  bake::SweepOptions so;
  for (const auto& m : a.report_maps) so.maps.emplace_back(m);
  if (so.maps.empty() && !a.input.empty()) so.maps.emplace_back(a.input);
  if (so.maps.empty()) return fail("--report needs a map: give INPUT or --report-map");
  so.sizes = {a.size_given ? a.size : kReportSize};
  if (a.report_small > 0) so.sizes.insert(so.sizes.begin(), a.report_small);
  so.exact_max_size = std::clamp(a.report_small, so.exact_max_size, kExactMaxSize);
  so.lookups = a.end_to_end ? a.end_to_end : kReportLookups;
  so.threads = a.threads > 0 ? a.threads : default_thread_count();  // the report states it
  so.vulkan = bake::filter_vulkan;
  Progress progress("report", a.quiet);
  so.progress = [&](const std::string& what, size_t done, size_t total) { progress.update(done, total, what); };
  std::vector<bake::ReportRun> runs;
  std::string error;
  if (!bake::run_sweep(so, runs, error)) return fail(error);
  progress.finish();
  std::string command = "glint bake --report " + a.report_dir;
  for (const auto& m : so.maps) command += " --report-map " + m.string();
  command += fmt::format(" --size {}", so.sizes.back());
  if (a.report_small > 0) command += fmt::format(" --report-small {}", a.report_small);
  command += fmt::format(" --end-to-end {}", so.lookups);
  if (a.threads) command += fmt::format(" --threads {}", a.threads);
  if (!bake::write_report(a.report_dir, runs, command, error)) return fail(error);
  if (!a.update_doc.empty()) {
    const fs::path doc(a.update_doc);
    // The doc embeds its own copy of the plot, next to it.
    const fs::path svg = doc.parent_path() / "img" / "bake-report.svg";
    std::error_code ec;
    fs::create_directories(svg.parent_path(), ec);
    if (!write_file_atomic(svg, bake::report_svg(runs, "glint bake: error against run time"), error)) return fail(error);
    const std::string section =
        bake::report_markdown(runs, fs::relative(svg, doc.parent_path()).generic_string(), command);
    if (!bake::update_marked_section(doc, section, error)) return fail(error);
  }
  if (!a.quiet) fmt::print("glint: report of {} runs in {}\n", runs.size(), a.report_dir);
  return kExitOk;
}

int run_bake(const BakeArgs& a) {
  if (a.size < 1 || a.size > 16384) return fail(fmt::format("--size {} is outside 1..16384", a.size));
  if (!a.report_dir.empty()) return run_report(a);
  if (a.input.empty()) return fail("an input map is required");
  if (a.output.empty()) return fail("-o OUT.ktx2 is required");
  const int max_levels = cube::max_levels(a.size);
  if (a.levels < 0 || a.levels > max_levels)
    return fail(fmt::format("--levels {} is outside 1..{} (log2({}) + 1)", a.levels, max_levels, a.size));
  if (!(a.texels >= 0.25 && a.texels <= 64)) return fail(fmt::format("--texels {} is outside 0.25..64", a.texels));
  const bake::LobeKind lobe = a.lobe == "blinn" ? bake::LobeKind::blinn : bake::LobeKind::phong;
  const bake::Layout layout = choose_layout(a.layout, a.size, a.levels, a.gloss, lobe, a.texels);
  const int levels = layout.levels();
  const bake::Method method = *bake::parse_method(a.method);
  if (method == bake::Method::exact && a.size > kExactMaxSize)
    return fail(fmt::format("--method exact is the brute-force reference, for faces up to {}²; use --method fast "
                            "(the default), cone or importance",
                            kExactMaxSize));
  if (a.samples < 0 || a.samples > 65536) return fail(fmt::format("--samples {} is outside 1..65536", a.samples));
  if (a.quality < 0 || a.quality > 16) return fail(fmt::format("--quality {} is outside 0..16", a.quality));
  if (fs::path(a.output).extension() != ".ktx2") return fail(fmt::format("-o {}: expected a .ktx2 file", a.output));
  if (const std::string over = over_budget(fmt::format("baking {}² faces", a.size), bake::bake_bytes(a.size),
                                           a.memory_budget);
      !over.empty())
    return fail(over);

  cube::Level level0;
  size_t negatives = 0;
  std::string error;
  const auto rule = a.negative == "error" ? bake::NegativeRule::error : bake::NegativeRule::clamp;
  // Sharp lobes read the source's own detail when it is finer than level 0,
  // and fit's sharp targets convolve a lat-long source itself.
  std::shared_ptr<const cube::Level> detail;
  bake::LatLong source;
  if (!bake::load_environment(a.input, rule, a.size, level0, negatives, error, a.threads, &detail,
                              bake::finest_useful_texel(layout, lobe), method == bake::Method::fit ? &source : nullptr))
    return fail(error);
  if (negatives && !a.quiet)
    fmt::print(stderr, "glint: warning: {}: {} texels with negative values clamped to 0 (--negative=error refuses them)\n",
               a.input, negatives);

  Progress progress("baking", a.quiet);
  bake::FilterOptions o;
  o.method = method;
  o.quality = a.quality;
  o.samples = a.samples;
  o.lobe = lobe;
  o.layout = layout;
  o.detail = detail;
  o.gloss = a.gloss;
  o.threads = a.threads;
  o.device = a.device;
  o.vulkan = bake::filter_vulkan;
  o.progress = [&](size_t done, size_t total) { progress.update(done, total, "texels"); };
  // fit: a lat-long input is the source its sharp targets convolve (level 0
  // has moved every light to a texel centre); crosses and faces use level 0.
  if (source.width > 0)
    o.source_convolution = bake::source_convolution_of(source);
  bake::FilterResult filtered = bake::filter_chain(level0, levels, o);
  progress.finish();
  if (!filtered.error.empty()) return fail(filtered.error);
  const cube::Chain& chain = filtered.chain;

  cube::Ktx2Options k;
  k.format = choose_cube_format(a.format, chain, a.output, a.quiet);
  k.key_values = bake::chain_key_values(o, layout);
  k.key_values["KTXwriter"] = "glint";
  // Every output as one set (OutputSet): a failure part-way (a full disk)
  // leaves none of them.
  OutputSet outputs;
  if (!outputs.add(a.output, cube::encode_ktx2(chain, k), error)) return fail(error);
  if (!a.exr_dir.empty() && !bake::add_face_exrs(a.exr_dir, chain, outputs, error)) return fail(error);
  if (!a.cross_dir.empty() && !bake::add_cross_exrs(a.cross_dir, chain, bake::CrossLayout::horizontal, outputs, error))
    return fail(error);
  if (!a.preview_dir.empty() && !bake::add_previews(a.preview_dir, chain, a.exposure, outputs, error)) return fail(error);
  if (!outputs.commit(error)) return fail(error);
  if (!a.quiet)
    fmt::print("glint: {} -> {} ({}², {} levels, {} layout, {}, {})\n", a.input, a.output, a.size, levels, a.layout,
               a.method,
               cube::format_name(k.format));
  if (a.end_to_end) return print_end_to_end(a, chain, o);
  return kExitOk;
}

}  // namespace

Runner add_bake_command(CLI::App& app) {
  auto a = std::make_shared<BakeArgs>();
  CLI::App* c = app.add_subcommand(
      "bake", "Bake an environment map (lat-long, cross, or six faces via {face}) into a gloss-blurred cube mip chain");
  c->add_option("input", a->input, "Lat-long EXR/HDR, a 4:3 or 3:4 cross, or a pattern with {face} (px nx py ny pz nz)");
  c->add_option("-o,--output", a->output, "Output .ktx2");
  CLI::Option* size = c->add_option("--size", a->size, "Face size of level 0 (default 256; --report: 128)");
  c->add_option("--levels", a->levels,
                "Mip levels (linear: default log2(size) + 1; texel: at most this many, default down to gloss 0)");
  c->add_option("--layout", a->layout, kLayoutHelp)
      ->check(CLI::IsMember({"texel", "linear"}));
  c->add_option("--texels", a->texels, "texel layout: texels per lobe width at a face centre (default 1)");
  c->add_option("--method", a->method, "fast (default), cone, importance, vulkan, fit (texels fitted to the lookups), or exact (the reference, ≤ 64²)")
      ->check(CLI::IsMember(kBakeMethods));
  c->add_option("--quality", a->quality,
                "cone: cut the lobe at 10^-Q (default 4); fast: pyramid texels ≤ lobe width / Q (default 0.5); fit: lod steps per level fitted (default 4)");
  c->add_option("--samples", a->samples, "importance, vulkan: lobe samples per texel (default 256)");
  c->add_option("--lobe", a->lobe, "phong (default) or blinn (cos(θ/2)^n, ≈ phong n/4)")
      ->check(CLI::IsMember({"phong", "blinn"}));
  add_jobs_option(c, a->threads);
  add_budget_option(c, a->memory_budget);
  c->add_option("--gloss-scale", a->gloss.scale, "n = 2^(scale * gloss + bias)");
  c->add_option("--gloss-bias", a->gloss.bias, "n = 2^(scale * gloss + bias)");
  c->add_option("--negative", a->negative, "clamp (default: set to 0 and count) or error")
      ->check(CLI::IsMember({"clamp", "error"}));
  c->add_option("--format", a->format, kCubeFormatHelp)->check(CLI::IsMember({"auto", "rgba16f", "rgba32f"}));
  c->add_option("--exr", a->exr_dir, "Also write DIR/level{l}_{face}.exr");
  c->add_option("--cross", a->cross_dir, "Also write DIR/level{l}_cross.exr (horizontal cross)");
  c->add_option("--preview", a->preview_dir, "Also write sRGB PNG previews DIR/level{l}.png and DIR/chain.png");
  c->add_option("--exposure", a->exposure, "Preview exposure in stops (default 0)");
  c->add_option("--device", a->device, "vulkan: device index or name substring");
  c->add_option("--report", a->report_dir, "Run every method at several qualities; write CSV, SVG and markdown to DIR");
  c->add_option("--report-map", a->report_maps,
                "Lat-long maps for --report (default: INPUT); synthetic:sun-centre, sun-edge, sun-corner are built in");
  c->add_option("--report-small", a->report_small,
                "--report: also this smaller face size, where exact runs too (up to 64; default: none)");
  c->add_option("--update-doc", a->update_doc, "--report: also replace the marked section of this markdown file");
  c->add_option("--end-to-end", a->end_to_end,
                "Judge the chain as a shader sees it: N lookups per direction set against the convolved source, "
                "beside the floor of the layout (--report: lookups per set, default 2000)")
      ->check(CLI::Range(size_t(1), size_t(1) << 20));
  c->add_flag("-q,--quiet", a->quiet, "No progress or summary");
  return [a, size] {
    a->size_given = size->count() > 0;
    return run_bake(*a);
  };
}

}  // namespace glint::cli
