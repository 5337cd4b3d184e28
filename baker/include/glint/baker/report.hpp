// The bake report (`glint bake --report DIR`): every method at several
// qualities on real maps, timed and measured against the exact reference.
// This module only formats results that the caller has measured: a CSV of
// every run and level, a hand-written SVG of error against run time with
// the Pareto front marked, and the markdown section docs/baking.md carries
// between its bake-report markers. Nothing here prints or times anything.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "glint/baker/filter.hpp"
#include "glint/baker/metrics.hpp"

namespace glint::bake {

struct ReportRun {
  std::string map, method;  // method: method_name() of the run
  std::string quality;      // a label from quality_label, e.g. "q=4", "N=256"
  int size = 0, levels = 0, threads = 0;
  double seconds = 0;                 // filter run time
  std::vector<ErrorStats> per_level;  // index = level; level 0 included
  ErrorStats overall;                 // combine(per_level)
  std::string reference;              // "exact" or "exact subset (N texels)"
};

// The label a run's quality goes by, with 0 resolved to the method's
// default: "q=<quality>" for cone and fast, "N=<samples>" for importance and
// vulkan, "-" for exact. The markdown's speed-up column divides by the run
// of `cone` labelled quality_label(Method::cone, 0, 0).
std::string quality_label(Method m, double quality, int samples);

// Indices of the runs no other run of the same map and size dominates in
// (seconds, overall.rel_rmse): q dominates r when it is no slower and no
// worse, and better in one of the two. Equal runs do not dominate each
// other, so both stay. Runs with a non-finite time or error are never on
// the front and dominate nothing. Sorted by seconds (then index).
std::vector<size_t> pareto_front(const std::vector<ReportRun>& runs);

// Header map,size,method,quality,threads,seconds,level,rel_rmse,max_rel,
// texels,reference,pareto; per run one row per level (level = its index)
// and one with level "overall". pareto is 1 or 0 (the run's, on each of its
// rows). Numbers in %.6g; fields with a comma or quote are quoted (RFC 4180).
std::string report_csv(const std::vector<ReportRun>& runs);

// A self-contained SVG: one log-log panel per map and size (x: run time in
// seconds, y: overall relative RMSE), decade ticks with labels, one marker
// (class "marker") per plotted run, with shape and colour per method and a
// shared legend, the Pareto front as a staircase polyline (class
// "pareto-front") with its points ringed, and a dashed 1 % guide. A run with
// error 0 (the reference against itself) is drawn on the bottom edge, a run
// with time <= 0 on the left edge, and the panel says so; runs with a
// non-finite error are left out and counted in the panel's note.
std::string report_svg(const std::vector<ReportRun>& runs, const std::string& title);

// The markdown section: a heading, the image link, how error is measured, a
// table per map and size (method, quality, seconds, speed-up against cone at
// its default quality when that run is there, overall / worst-level /
// maximum relative error in %, Pareto ✓) and a "Reproduce" code block.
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

// The sweep behind `glint bake --report`: every method at several qualities
// on each map, at `small_size` (reference: a full exact chain) and at `size`
// (reference: exact on reference_subset texels), timed on `threads`.
struct SweepOptions {
  std::vector<std::filesystem::path> maps;
  int small_size = 32;
  int size = 256;
  int subset_per_level = 32;
  int threads = 0;
  bool vulkan = true;  // include the Vulkan compute runs
  std::function<void(const std::string& what, size_t done, size_t total)> progress;
};

// One method and setting of the sweep.
struct SweepSetting {
  Method method;
  double quality = 0;
  int samples = 0;
};
std::vector<SweepSetting> sweep_settings(bool vulkan);

bool run_sweep(const SweepOptions& options, std::vector<ReportRun>& runs, std::string& error);

}  // namespace glint::bake
