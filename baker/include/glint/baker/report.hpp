// The bake report (`glint bake --report DIR`): every method at several
// qualities, on both layouts, on several maps, timed and judged end to end
// (end_to_end.hpp) per gloss band beside the floor of its layout. This
// module only formats results that the caller has measured: a CSV of every
// run (bands, sets and, as a diagnostic, the per-level texel error), a
// hand-written SVG of error against run time with the Pareto front and the
// floors marked, and the markdown section docs/baking.md carries between its
// bake-report markers. Nothing here prints or times anything.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "glint/baker/end_to_end.hpp"
#include "glint/baker/filter.hpp"
#include "glint/baker/metrics.hpp"

namespace glint::bake {

struct ReportRun {
  std::string map, method;  // method: method_name() of the run
  std::string quality;      // a label from quality_label, e.g. "q=4", "N=256"
  std::string layout;       // layout_name() of the chain's layout
  int size = 0, levels = 0, threads = 0;
  double seconds = 0;       // filter run time
  EndToEnd end_to_end;      // the chain and its layout's floor, per band and set
  // Diagnostic: per level (index = level, 0 included) against the floor's
  // chain (the exact convolution of the source at each texel's centre).
  std::vector<ErrorStats> per_level;
  ErrorStats overall;       // combine(per_level)
};

// Per band, the worse of the two direction sets' rel RMSE (bands without
// lookups are 0); a NaN wins, so a broken run shows.
std::array<double, kGlossBands> band_worst(const BandErrors& uniform, const BandErrors& near_peak);
// The headline of a run: the worst band's rel RMSE, max over bands and both
// sets; and the same for its layout's floor.
double headline_error(const ReportRun& r);
double floor_error(const ReportRun& r);

// The label a run's quality goes by, with 0 resolved to the method's
// default: "q=<quality>" for cone and fast, "N=<samples>" for importance and
// vulkan, "-" for exact and methods without a quality. The markdown's
// speed-up column divides by the run of `cone` labelled
// quality_label(Method::cone, 0, 0) on the same map, size and layout.
std::string quality_label(Method m, double quality, int samples);

// Indices of the runs no other run of the same map and size (either layout)
// dominates in (seconds, headline_error): q dominates r when it is no slower
// and no worse, and better in one of the two. Equal runs do not dominate
// each other, so both stay. Runs with a non-finite time or error are never
// on the front and dominate nothing. Sorted by seconds (then index).
std::vector<size_t> pareto_front(const std::vector<ReportRun>& runs);

// Header map,size,layout,levels,method,quality,threads,seconds,set,item,
// rel_rmse,p99,count,floor_rel_rmse,floor_p99,pareto. Per run: one row with
// set "headline" (item "worst band", rel_rmse headline_error, floor_rel_rmse
// floor_error); per direction set ("uniform", "near_peak") and band one row
// with item the band ("[0.25,0.5)"), count its lookups; per level one row
// with set "texel" (item the level, p99 the level's max rel, count its
// texels, floor fields empty: the diagnostic). pareto is 1 or 0 (the run's,
// on each of its rows). Numbers in %.6g; fields with a comma or quote are
// quoted (RFC 4180).
std::string report_csv(const std::vector<ReportRun>& runs);

// A self-contained SVG: one log-log panel per map and size (x: run time in
// seconds, y: headline_error), decade ticks with labels, one marker (class
// "marker") per plotted run, with shape and colour per method, filled for
// the texel layout and hollow for others, a shared legend, the Pareto front
// as a staircase polyline (class "pareto-front") with its points ringed, each
// layout's floor as a horizontal line (class "floor") labelled
// "floor (LAYOUT)", and a dashed 1 % guide. A run with error 0 is drawn on
// the bottom edge, a run with time <= 0 on the left edge, and the panel says
// so; runs with a non-finite error are left out and counted in the panel's
// note.
std::string report_svg(const std::vector<ReportRun>& runs, const std::string& title);

// The markdown section: a heading, the image link, how error is measured, a
// summary table per size with one row per method, layout and quality giving
// the worst map's headline and per-band figures (naming the map) and the
// worst floor, then a table per map and size (method, layout, quality,
// seconds, speed-up against cone at its default quality on the same layout,
// headline, floor, per-band figures, Pareto ✓) and a "Reproduce" code block.
std::string report_markdown(const std::vector<ReportRun>& runs, const std::string& svg_relative_path,
                            const std::string& reproduce_command);

inline constexpr const char* report_begin_marker = "<!-- bake-report:begin -->";
inline constexpr const char* report_end_marker = "<!-- bake-report:end -->";

// Replaces what lies between the begin and end markers of the markdown file
// `doc` with `section` (markers kept, everything outside untouched), written
// with write_file_atomic. False with `error` set when the file cannot be
// read or written, or the markers are missing, repeated or out of order.
bool update_marked_section(const std::filesystem::path& doc, const std::string& section, std::string& error);
// The same between any pair of markers (other reports keep their own).
bool update_marked_section(const std::filesystem::path& doc, const std::string& section, const std::string& begin,
                           const std::string& end, std::string& error);

// Writes dir/bake-report.csv, dir/bake-report.svg and dir/bake-report.md
// (the markdown links the SVG beside it), each atomically, creating `dir`.
bool write_report(const std::filesystem::path& dir, const std::vector<ReportRun>& runs,
                  const std::string& reproduce_command, std::string& error);

}  // namespace glint::bake

namespace glint::bake {

// One method and setting of the sweep.
struct SweepSetting {
  Method method;
  double quality = 0;
  int samples = 0;
};
// Every method of kMethods at the qualities the report plots (vulkan only
// when asked; a method without a list here runs once at its defaults).
std::vector<SweepSetting> sweep_settings(bool vulkan);

// The sweep behind `glint bake --report`: on each lat-long map (a path or a
// synthetic name) and face size, both layouts (texel, linear) and every
// setting, each filter timed on `threads` and judged end to end with
// `lookups` per direction set. The truth is computed once per map and the
// floor once per map, size and layout. exact runs only at sizes up to
// exact_max_size; a vulkan run that cannot start (no device) is left out.
struct SweepOptions {
  std::vector<std::filesystem::path> maps;
  std::vector<int> sizes = {128};
  size_t lookups = 2000;
  int exact_max_size = 32;
  int threads = 0;
  // The vulkan method's implementation (FilterOptions::vulkan); unset: the
  // sweep leaves the method out.
  FilterFunction vulkan;
  std::vector<SweepSetting> settings;  // empty: sweep_settings(vulkan is set)
  std::function<void(const std::string& what, size_t done, size_t total)> progress;
};

bool run_sweep(const SweepOptions& options, std::vector<ReportRun>& runs, std::string& error);

}  // namespace glint::bake
