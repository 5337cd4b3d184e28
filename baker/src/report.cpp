#include "glint/baker/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <optional>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "glint/base/atomic_file.hpp"
#include "glint/base/markup.hpp"

namespace glint::bake {
namespace {

// The larger of two, a NaN winning.
double worse(double a, double b) { return std::isnan(a) || a > b ? a : b; }

double worst_of(const std::array<double, kGlossBands>& bands) {
  double w = 0.0;
  for (double b : bands) w = worse(w, b);
  return w;
}

bool finite_run(const ReportRun& r) { return std::isfinite(r.seconds) && std::isfinite(headline_error(r)); }

// Runs of one map and face size: the unit the front, the panels and the
// tables are taken over, in order of first appearance.
struct Group {
  std::string map;
  int size = 0;
  std::vector<size_t> runs;
};

std::vector<Group> groups_of(const std::vector<ReportRun>& runs) {
  std::vector<Group> groups;
  for (size_t k = 0; k < runs.size(); ++k) {
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const Group& g) { return g.map == runs[k].map && g.size == runs[k].size; });
    if (it == groups.end()) it = groups.insert(groups.end(), Group{runs[k].map, runs[k].size, {}});
    it->runs.push_back(k);
  }
  return groups;
}

std::vector<bool> front_flags(const std::vector<ReportRun>& runs) {
  std::vector<bool> on(runs.size(), false);
  for (size_t k : pareto_front(runs)) on[k] = true;
  return on;
}

std::string g6(double x) { return fmt::format("{:.6g}", x); }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string xml_escape(const std::string& s) { return markup_escape(s); }

// The layout whose markers are filled (the default one).
const std::string kTexel = layout_name(LayoutKind::texel);

// ---- SVG -------------------------------------------------------------------

// Okabe–Ito: distinguishable with the common colour-vision deficiencies.
constexpr const char* kColours[] = {"#000000", "#0072B2", "#D55E00", "#009E73",
                                    "#CC79A7", "#E69F00", "#56B4E9", "#F0E442"};
constexpr int kShapes = 6;

// Known methods keep their look from report to report; others follow.
int style_of(const std::string& method, const std::vector<std::string>& methods) {
  if (auto m = parse_method(method)) return int(*m);
  int unknown = 0;
  for (const std::string& name : methods) {
    if (name == method) break;
    if (!parse_method(name)) ++unknown;
  }
  return 5 + unknown;
}

std::string polygon_points(double cx, double cy, double r, int corners, double phase) {
  std::string pts;
  for (int k = 0; k < corners; ++k) {
    const double a = phase + 2.0 * std::numbers::pi * k / corners;
    pts += fmt::format("{}{:.2f},{:.2f}", k ? " " : "", cx + r * std::sin(a), cy - r * std::cos(a));
  }
  return pts;
}

// One marker element; `inner` (a <title>) goes inside it.
// Filled for the texel layout, hollow (white, outlined in the colour) for others.
std::string marker(int style, double cx, double cy, double r, const std::string& cls, const std::string& inner,
                   bool filled = true) {
  const char* colour = kColours[size_t(style) % std::size(kColours)];
  const std::string attrs =
      filled ? fmt::format(R"(class="{}" fill="{}" fill-opacity="0.85" stroke="#222" stroke-width="0.8")", cls, colour)
             : fmt::format(R"(class="{}" fill="#fff" fill-opacity="0.85" stroke="{}" stroke-width="1.6")", cls, colour);
  const std::string body = inner.empty() ? "/>" : ">" + inner;
  auto close = [&](const char* tag) { return inner.empty() ? std::string() : fmt::format("</{}>", tag); };
  switch (style % kShapes) {
    case 0: return fmt::format(R"(<circle {} cx="{:.2f}" cy="{:.2f}" r="{:.2f}"{}{})", attrs, cx, cy, r, body, close("circle"));
    case 1: {
      const double h = r * 0.85;
      return fmt::format(R"(<rect {} x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}"{}{})", attrs, cx - h, cy - h,
                         2 * h, 2 * h, body, close("rect"));
    }
    default: {
      static constexpr int corners[] = {0, 0, 3, 4, 3, 5};
      static constexpr double phases[] = {0, 0, 0, 0, std::numbers::pi, 0};
      const int s = style % kShapes;
      const double scale = s == 3 ? 1.15 : 1.2;  // equal visual weight with the circle
      return fmt::format(R"(<polygon {} points="{}"{}{})", attrs,
                         polygon_points(cx, cy, r * scale, corners[s], phases[s]), body, close("polygon"));
    }
  }
}

std::string superscript(int k) {
  if (k == 0) return "1";
  if (k == 1) return "10";
  return fmt::format(R"(10<tspan dy="-5" font-size="9">{}{}</tspan>)", k < 0 ? "\u2212" : "", std::abs(k));
}

struct Decades {
  int lo = 0, hi = 1;
};

Decades decades(double lo, double hi) {
  Decades d{int(std::floor(std::log10(lo) + 1e-9)), int(std::ceil(std::log10(hi) - 1e-9))};
  if (d.hi <= d.lo) d.hi = d.lo + 1;
  return d;
}

constexpr double kPanelW = 520, kPanelH = 380;
constexpr double kLeft = 72, kRight = 24, kTop = 34, kBottom = 70;
constexpr double kHeader = 92;

// A panel's plot area and its log axes: ranges over what can go on a log
// axis (the 1 % guide always shows), each layout's floor, and what could not
// be placed.
struct PanelScale {
  double px = 0, py = 0, pw = 0, ph = 0;
  Decades xd, yd;
  bool zero_error = false, zero_time = false;
  size_t unplotted = 0;
  std::vector<std::pair<std::string, double>> floors;  // per layout, from its first run
  double X(double t) const { return t > 0 ? px + (std::log10(t) - xd.lo) / (xd.hi - xd.lo) * pw : px; }
  double Y(double e) const { return e > 0 ? py + ph - (std::log10(e) - yd.lo) / (yd.hi - yd.lo) * ph : py + ph; }
};

PanelScale panel_scale(const std::vector<ReportRun>& runs, const Group& g, double ox, double oy) {
  PanelScale sc;
  sc.px = ox + kLeft;
  sc.py = oy + kTop;
  sc.pw = kPanelW - kLeft - kRight;
  sc.ph = kPanelH - kTop - kBottom;
  double tmin = HUGE_VAL, tmax = -HUGE_VAL, emin = 0.01, emax = 0.01;
  // Every run of a layout shares its floor.
  for (size_t k : g.runs) {
    const double f = floor_error(runs[k]);
    if (std::none_of(sc.floors.begin(), sc.floors.end(), [&](const auto& p) { return p.first == runs[k].layout; }) &&
        std::isfinite(f) && f > 0) {
      sc.floors.emplace_back(runs[k].layout, f);
      emin = std::min(emin, f);
      emax = std::max(emax, f);
    }
  }
  for (size_t k : g.runs) {
    const ReportRun& r = runs[k];
    if (!finite_run(r) || headline_error(r) < 0) {
      ++sc.unplotted;
      continue;
    }
    if (r.seconds > 0) {
      tmin = std::min(tmin, r.seconds);
      tmax = std::max(tmax, r.seconds);
    } else {
      sc.zero_time = true;
    }
    if (headline_error(r) > 0) {
      emin = std::min(emin, headline_error(r));
      emax = std::max(emax, headline_error(r));
    } else {
      sc.zero_error = true;
    }
  }
  if (tmin > tmax) tmin = tmax = 1.0;
  sc.xd = decades(tmin, tmax);
  sc.yd = decades(emin, emax);
  // Clamped points get a decade of their own, so they never sit on a real one.
  if (sc.zero_time) --sc.xd.lo;
  if (sc.zero_error) --sc.yd.lo;
  return sc;
}

// Decade grid, labels (thinned when there are many decades) and minor ticks
// of one axis.
void draw_axis(std::string& out, const PanelScale& sc, Decades d, bool horizontal) {
  auto o = std::back_inserter(out);
  const double px = sc.px, py = sc.py, pw = sc.pw, ph = sc.ph;
  const int span = d.hi - d.lo, every = std::max(1, (span + 7) / 8);
  for (int k = d.lo; k <= d.hi; ++k) {
    const double v = std::pow(10.0, k);
    if (horizontal) {
      const double x = sc.X(v);
      fmt::format_to(o, R"(<line x1="{0:.2f}" y1="{1:.2f}" x2="{0:.2f}" y2="{2:.2f}" stroke="#ddd"/>)"
                        "\n",
                     x, py, py + ph);
      if ((k - d.lo) % every == 0)
        fmt::format_to(o, R"(<text x="{:.2f}" y="{:.2f}" text-anchor="middle">{}</text>)"
                          "\n",
                       x, py + ph + 18, superscript(k));
    } else {
      const double y = sc.Y(v);
      fmt::format_to(o, R"(<line x1="{0:.2f}" y1="{2:.2f}" x2="{1:.2f}" y2="{2:.2f}" stroke="#ddd"/>)"
                        "\n",
                     px, px + pw, y);
      if ((k - d.lo) % every == 0)
        fmt::format_to(o, R"(<text x="{:.2f}" y="{:.2f}" text-anchor="end">{}</text>)"
                          "\n",
                       px - 6, y + 4, superscript(k));
    }
    if (span > 6 || k == d.hi) continue;
    for (int m = 2; m <= 9; ++m) {
      if (horizontal) {
        const double x = sc.X(m * v);
        fmt::format_to(o, R"(<line x1="{0:.2f}" y1="{1:.2f}" x2="{0:.2f}" y2="{2:.2f}" stroke="#444"/>)"
                          "\n",
                       x, py + ph, py + ph - 4);
      } else {
        const double y = sc.Y(m * v);
        fmt::format_to(o, R"(<line x1="{0:.2f}" y1="{2:.2f}" x2="{1:.2f}" y2="{2:.2f}" stroke="#444"/>)"
                          "\n",
                       px, px + 4, y);
      }
    }
  }
}

// The frame, both axes and their titles.
void draw_frame(std::string& out, const PanelScale& sc, const Group& g, double ox, double oy) {
  auto o = std::back_inserter(out);
  fmt::format_to(o, R"(<text x="{:.2f}" y="{:.2f}" font-size="13" font-weight="bold">{}, {}² faces</text>)"
                    "\n",
                 sc.px, oy + 20, xml_escape(g.map), g.size);
  fmt::format_to(o, R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" fill="none" stroke="#444"/>)"
                    "\n",
                 sc.px, sc.py, sc.pw, sc.ph);
  draw_axis(out, sc, sc.xd, true);
  draw_axis(out, sc, sc.yd, false);
  fmt::format_to(o, R"(<text x="{:.2f}" y="{:.2f}" text-anchor="middle">run time (s)</text>)"
                    "\n",
                 sc.px + sc.pw / 2, sc.py + sc.ph + 36);
  fmt::format_to(o,
                 R"svg(<text x="{0:.2f}" y="{1:.2f}" text-anchor="middle" transform="rotate(-90 {0:.2f} {1:.2f})">)svg"
                 "worst band relative RMSE</text>\n",
                 ox + 18, sc.py + sc.ph / 2);
}

// The 1 % guide, and the floors: what each layout loses whatever the baker does.
void draw_guides(std::string& out, const PanelScale& sc) {
  auto o = std::back_inserter(out);
  const double px = sc.px, pw = sc.pw;
  const double y1 = sc.Y(0.01);
  fmt::format_to(o,
                 R"(<line class="guide" x1="{0:.2f}" y1="{2:.2f}" x2="{1:.2f}" y2="{2:.2f}" stroke="#888" )"
                 R"(stroke-dasharray="6 4"/>)"
                 "\n",
                 px, px + pw, y1);
  fmt::format_to(o, R"(<text x="{:.2f}" y="{:.2f}" text-anchor="end" fill="#666" font-size="11">1 % error</text>)"
                    "\n",
                 px + pw - 4, y1 - 4);
  for (size_t n = 0; n < sc.floors.size(); ++n) {
    const double y = sc.Y(sc.floors[n].second);
    fmt::format_to(o,
                   R"(<line class="floor" x1="{0:.2f}" y1="{2:.2f}" x2="{1:.2f}" y2="{2:.2f}" stroke="#b00" )"
                   R"(stroke-width="1.2" stroke-dasharray="{3}"/>)"
                   "\n",
                   px, px + pw, y, n == 0 ? "none" : "2 3");
    fmt::format_to(o, R"(<text x="{:.2f}" y="{:.2f}" fill="#b00" font-size="11">floor ({})</text>)"
                      "\n",
                   px + 4 + 90 * double(n), y - 4, xml_escape(sc.floors[n].first));
  }
}

// The front as the boundary of what it attains: flat to the next point's
// time, then down to its error.
void draw_front(std::string& out, const PanelScale& sc, const std::vector<ReportRun>& runs, const Group& g,
                const std::vector<size_t>& front) {
  std::vector<size_t> on;
  for (size_t k : front)
    if (std::find(g.runs.begin(), g.runs.end(), k) != g.runs.end()) on.push_back(k);
  if (on.empty()) return;
  std::string pts;
  for (size_t n = 0; n < on.size(); ++n) {
    const double x = sc.X(runs[on[n]].seconds), y = sc.Y(headline_error(runs[on[n]]));
    if (n > 0) pts += fmt::format(" {:.2f},{:.2f}", x, sc.Y(headline_error(runs[on[n - 1]])));
    pts += fmt::format("{}{:.2f},{:.2f}", n ? " " : "", x, y);
  }
  fmt::format_to(std::back_inserter(out),
                 R"(<polyline class="pareto-front" points="{}" fill="none" stroke="#000" stroke-width="1.5"/>)"
                 "\n",
                 pts);
}

void draw_markers(std::string& out, const PanelScale& sc, const std::vector<ReportRun>& runs, const Group& g,
                  const std::vector<bool>& on_front, const std::vector<std::string>& methods) {
  for (size_t k : g.runs) {
    const ReportRun& r = runs[k];
    if (!finite_run(r) || headline_error(r) < 0) continue;
    const double x = sc.X(r.seconds), y = sc.Y(headline_error(r));
    if (on_front[k])
      fmt::format_to(std::back_inserter(out),
                     R"(<circle class="front-ring" cx="{:.2f}" cy="{:.2f}" r="9" fill="none" stroke="#000" )"
                     R"(stroke-width="1.5"/>)"
                     "\n",
                     x, y);
    const std::string tip =
        fmt::format("<title>{} {}, {} layout: {:.3g} s, worst band {:.3g} % (floor {:.3g} %){}</title>",
                    xml_escape(r.method), xml_escape(r.quality), xml_escape(r.layout), r.seconds,
                    100 * headline_error(r), 100 * floor_error(r), on_front[k] ? " (Pareto front)" : "");
    out += marker(style_of(r.method, methods), x, y, 5, "marker", tip, r.layout == kTexel) + "\n";
  }
}

void draw_notes(std::string& out, const PanelScale& sc) {
  std::vector<std::string> notes;
  if (sc.zero_error) notes.push_back("on the bottom edge: error 0");
  if (sc.zero_time) notes.push_back("on the left edge: time 0");
  if (sc.unplotted) notes.push_back(fmt::format("{} run(s) without a finite error not drawn", sc.unplotted));
  for (size_t n = 0; n < notes.size(); ++n)
    fmt::format_to(std::back_inserter(out),
                   R"(<text class="note" x="{:.2f}" y="{:.2f}" font-size="10" fill="#444">{}</text>)"
                   "\n",
                   sc.px, sc.py + sc.ph + 52 + 12 * double(n), xml_escape(notes[n]));
}

// `front`: pareto_front(runs); `on_front`: the same as flags per run.
void draw_panel(std::string& out, const std::vector<ReportRun>& runs, const Group& g,
                const std::vector<size_t>& front, const std::vector<bool>& on_front,
                const std::vector<std::string>& methods, double ox, double oy) {
  const PanelScale sc = panel_scale(runs, g, ox, oy);
  out += "<g class=\"panel\">\n";
  draw_frame(out, sc, g, ox, oy);
  draw_guides(out, sc);
  draw_front(out, sc, runs, g, front);
  draw_markers(out, sc, runs, g, on_front, methods);
  draw_notes(out, sc);
  out += "</g>\n";
}

// ---- markdown --------------------------------------------------------------

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string percent(double x) {
  if (x == 0) return "0 %";
  if (std::isinf(x)) return "∞";
  if (std::isnan(x)) return "NaN";
  return fmt::format("{:.3g} %", 100 * x);
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

void add_unique(std::vector<std::string>& v, const std::string& s) {
  if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
}

}  // namespace

std::array<double, kGlossBands> band_worst(const BandErrors& uniform, const BandErrors& near_peak) {
  std::array<double, kGlossBands> out{};
  for (size_t b = 0; b < kGlossBands; ++b) out[b] = worse(uniform[b].rel_rmse, near_peak[b].rel_rmse);
  return out;
}

double headline_error(const ReportRun& r) {
  return worst_of(band_worst(r.end_to_end.uniform, r.end_to_end.near_peak));
}

double floor_error(const ReportRun& r) {
  return worst_of(band_worst(r.end_to_end.floor_uniform, r.end_to_end.floor_near_peak));
}

std::string quality_label(Method m, double quality, int samples) {
  switch (m) {
    case Method::cone:
    case Method::fit:
    case Method::fast: return fmt::format("q={:g}", quality > 0 ? quality : default_quality(m));
    case Method::importance:
    case Method::vulkan: return fmt::format("N={}", samples > 0 ? samples : default_samples());
    case Method::exact: break;
  }
  return "-";
}

std::vector<size_t> pareto_front(const std::vector<ReportRun>& runs) {
  std::vector<size_t> front;
  for (size_t i = 0; i < runs.size(); ++i) {
    const ReportRun& r = runs[i];
    if (!finite_run(r)) continue;
    bool dominated = false;
    for (size_t j = 0; j < runs.size() && !dominated; ++j) {
      const ReportRun& q = runs[j];
      if (j == i || q.map != r.map || q.size != r.size || !finite_run(q)) continue;
      const double qt = q.seconds, rt = r.seconds, qe = headline_error(q), re = headline_error(r);
      dominated = qt <= rt && qe <= re && (qt < rt || qe < re);
    }
    if (!dominated) front.push_back(i);
  }
  std::sort(front.begin(), front.end(), [&](size_t a, size_t b) {
    return runs[a].seconds != runs[b].seconds ? runs[a].seconds < runs[b].seconds : a < b;
  });
  return front;
}

std::string report_csv(const std::vector<ReportRun>& runs) {
  const std::vector<bool> front = front_flags(runs);
  std::string out =
      "map,size,layout,levels,method,quality,threads,seconds,set,item,rel_rmse,p99,count,floor_rel_rmse,floor_p99,"
      "pareto\n";
  auto o = std::back_inserter(out);
  for (size_t k = 0; k < runs.size(); ++k) {
    const ReportRun& r = runs[k];
    auto row = [&](const char* set, const std::string& item, double rel, double p99, size_t count,
                   const std::string& floor_rel, const std::string& floor_p99) {
      fmt::format_to(o, "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(r.map), r.size,
                     csv_field(r.layout), r.levels, csv_field(r.method), csv_field(r.quality), r.threads,
                     g6(r.seconds), set, csv_field(item), g6(rel), p99 < 0 ? "" : g6(p99), count, floor_rel,
                     floor_p99, front[k] ? 1 : 0);
    };
    row("headline", "worst band", headline_error(r), -1, 0, g6(floor_error(r)), "");
    auto bands = [&](const char* set, const BandErrors& got, const BandErrors& floor) {
      for (size_t b = 0; b < kGlossBands; ++b)
        row(set, fmt::format("[{:g},{:g})", kGlossBandEdges[b], kGlossBandEdges[b + 1]), got[b].rel_rmse,
            got[b].p99, got[b].lookups, g6(floor[b].rel_rmse), g6(floor[b].p99));
    };
    bands("uniform", r.end_to_end.uniform, r.end_to_end.floor_uniform);
    bands("near_peak", r.end_to_end.near_peak, r.end_to_end.floor_near_peak);
    for (size_t l = 0; l < r.per_level.size(); ++l)
      row("texel", std::to_string(l), r.per_level[l].rel_rmse, r.per_level[l].max_rel, r.per_level[l].texels, "", "");
  }
  return out;
}

std::string report_svg(const std::vector<ReportRun>& runs, const std::string& title) {
  const std::vector<Group> groups = groups_of(runs);
  const std::vector<size_t> front = pareto_front(runs);
  std::vector<bool> on_front(runs.size(), false);
  for (size_t k : front) on_front[k] = true;
  std::vector<std::string> methods;
  for (const ReportRun& r : runs) add_unique(methods, r.method);

  const size_t cols = std::clamp<size_t>(groups.size(), 1, 2), rows = std::max<size_t>(1, (groups.size() + 1) / 2);
  const double width = kPanelW * double(cols), height = kHeader + kPanelH * double(rows) + 8;
  std::string out;
  auto o = std::back_inserter(out);
  fmt::format_to(o,
                 "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                 R"(<svg xmlns="http://www.w3.org/2000/svg" width="{0:.0f}" height="{1:.0f}" )"
                 R"(viewBox="0 0 {0:.0f} {1:.0f}" font-family="sans-serif" font-size="12">)"
                 "\n",
                 width, height);
  fmt::format_to(o, "<title>{}</title>\n", xml_escape(title));
  // Opaque, so the plot reads on dark page themes too.
  fmt::format_to(o, R"(<rect x="0" y="0" width="{:.0f}" height="{:.0f}" fill="#fff"/>)"
                    "\n",
                 width, height);
  fmt::format_to(o, R"(<text x="16" y="24" font-size="15" font-weight="bold">{}</text>)"
                    "\n",
                 xml_escape(title));

  // Legend: one entry per method, then the front and the guide.
  double lx = 16;
  const double ly = 52;
  out += "<g class=\"legend\">\n";
  for (const std::string& m : methods) {
    out += marker(style_of(m, methods), lx + 6, ly - 4, 5, "legend-marker", "") + "\n";
    fmt::format_to(o, R"(<text x="{:.2f}" y="{:.2f}">{}</text>)"
                      "\n",
                   lx + 16, ly, xml_escape(m));
    lx += 16 + 7.5 * double(m.size()) + 22;
  }
  fmt::format_to(o,
                 R"(<polyline points="{0:.2f},{1:.2f} {2:.2f},{1:.2f} {2:.2f},{3:.2f}" fill="none" stroke="#000" )"
                 R"(stroke-width="1.5"/>)"
                 "\n"
                 R"(<circle cx="{2:.2f}" cy="{3:.2f}" r="4" fill="none" stroke="#000" stroke-width="1.5"/>)"
                 "\n"
                 R"(<text x="{4:.2f}" y="{5:.2f}">Pareto front</text>)"
                 "\n",
                 lx, ly - 9, lx + 14, ly, lx + 22, ly);
  lx += 22 + 7.5 * 12 + 22;
  fmt::format_to(o,
                 R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" stroke="#888" stroke-dasharray="6 4"/>)"
                 "\n"
                 R"(<text x="{:.2f}" y="{:.2f}">1 % error</text>)"
                 "\n",
                 lx, ly - 4, lx + 20, ly - 4, lx + 26, ly);
  // Second line: the layouts' fills and the floors.
  const double ly2 = ly + 20;
  out += marker(0, 22, ly2 - 4, 5, "legend-marker", "", true) + "\n";
  fmt::format_to(o, R"(<text x="32" y="{:.2f}">texel layout</text>)"
                    "\n",
                 ly2);
  out += marker(0, 142, ly2 - 4, 5, "legend-marker", "", false) + "\n";
  fmt::format_to(o, R"(<text x="152" y="{:.2f}">linear layout</text>)"
                    "\n",
                 ly2);
  fmt::format_to(o,
                 R"(<line x1="262" y1="{0:.2f}" x2="282" y2="{0:.2f}" stroke="#b00" stroke-width="1.2"/>)"
                 "\n"
                 R"(<text x="288" y="{1:.2f}">floor of a layout: its exact chain, judged the same way</text>)"
                 "\n",
                 ly2 - 4, ly2);
  out += "</g>\n";

  if (groups.empty())
    fmt::format_to(o, R"(<text x="16" y="{:.0f}">no runs</text>)"
                      "\n",
                   kHeader + 30);
  for (size_t n = 0; n < groups.size(); ++n)
    draw_panel(out, runs, groups[n], front, on_front, methods, kPanelW * double(n % cols), kHeader + kPanelH * double(n / cols));
  out += "</svg>\n";
  return out;
}

std::string report_markdown(const std::vector<ReportRun>& runs, const std::string& svg_relative_path,
                            const std::string& reproduce_command) {
  const std::vector<bool> front = front_flags(runs);
  const std::string baseline = quality_label(Method::cone, 0, 0);
  std::string out;
  auto o = std::back_inserter(out);
  out += "## Error against run time\n\n";
  fmt::format_to(o, "![Error against run time of every bake method]({})\n\n", svg_relative_path);
  out +=
      "Each run is judged end to end (\"End-to-end error\" above): the chain's trilinear lookups at the level its "
      "layout gives a gloss, against the exact convolution of the source map, per gloss band and over two "
      "direction sets (uniform, and near the map's brightest texels). A band's figure is the worse set's rel RMSE "
      "`sqrt(Σ|got − ref|²)/sqrt(Σ|ref|²)`; the headline (the plot's y axis) is the worst band. The floor is the "
      "same figure for the exact chain of the run's layout: what the layout loses whatever the baker does. Times "
      "are the filter alone. ✓ marks the Pareto front (no other run of the same map and size, either layout, is "
      "both faster and more accurate).\n";
  std::vector<std::string> band_heads;
  for (size_t b = 0; b < kGlossBands; ++b)
    band_heads.push_back(fmt::format("[{:g}, {:g})", kGlossBandEdges[b], kGlossBandEdges[b + 1]));
  std::string band_cols, band_align;
  for (const std::string& h : band_heads) band_cols += " " + h + " |", band_align += " ---: |";

  // The worst map per method, layout and quality, for each size.
  std::vector<int> sizes;
  for (const ReportRun& r : runs)
    if (std::find(sizes.begin(), sizes.end(), r.size) == sizes.end()) sizes.push_back(r.size);
  for (const int size : sizes) {
    struct Row {
      std::string method, layout, quality;
      std::vector<size_t> runs;
    };
    std::vector<Row> rows;
    std::vector<std::string> maps;
    for (size_t k = 0; k < runs.size(); ++k) {
      const ReportRun& r = runs[k];
      if (r.size != size) continue;
      add_unique(maps, r.map);
      auto it = std::find_if(rows.begin(), rows.end(), [&](const Row& w) {
        return w.method == r.method && w.layout == r.layout && w.quality == r.quality;
      });
      if (it == rows.end()) it = rows.insert(rows.end(), Row{r.method, r.layout, r.quality, {}});
      it->runs.push_back(k);
    }
    fmt::format_to(o, "\n### Worst map, {}² faces\n\nOver {}. Each cell is the worst map's figure and names it.\n\n",
                   size, md_cell(joined(maps)));
    fmt::format_to(o, "| method | layout | quality | slowest s | worst band |{} floor |\n| --- | --- | --- | ---: | ---: |{} ---: |\n",
                   band_cols, band_align);
    // The worst value over a row's runs, and its map; a NaN wins.
    auto worst_cell = [&](const Row& w, auto&& value) {
      std::optional<double> v;
      std::string map;
      for (size_t k : w.runs) {
        const double x = value(runs[k]);
        if (!v || (!std::isnan(*v) && (std::isnan(x) || x > *v))) v = x, map = runs[k].map;
      }
      return v ? fmt::format("{} {}", percent(*v), md_cell(map)) : std::string("–");
    };
    for (const Row& w : rows) {
      double slowest = 0;
      for (size_t k : w.runs) slowest = std::max(slowest, runs[k].seconds);
      fmt::format_to(o, "| {} | {} | {} | {:.3g} | {} |", md_cell(w.method), md_cell(w.layout), md_cell(w.quality),
                     slowest, worst_cell(w, [](const ReportRun& r) { return headline_error(r); }));
      for (size_t b = 0; b < kGlossBands; ++b)
        fmt::format_to(o, " {} |", worst_cell(w, [b](const ReportRun& r) {
                         return band_worst(r.end_to_end.uniform, r.end_to_end.near_peak)[b];
                       }));
      fmt::format_to(o, " {} |\n", worst_cell(w, [](const ReportRun& r) { return floor_error(r); }));
    }
  }

  // Every run, per map and size.
  for (const Group& g : groups_of(runs)) {
    std::vector<std::string> levels, threads, lookups;
    for (size_t k : g.runs) {
      add_unique(levels, fmt::format("{} {}", runs[k].layout, runs[k].levels));
      add_unique(threads, std::to_string(runs[k].threads));
      size_t n = 0;
      for (const BandError& b : runs[k].end_to_end.uniform) n += b.lookups;
      add_unique(lookups, std::to_string(n));
    }
    fmt::format_to(o, "\n### {}, {}² faces (levels: {})\n\n", md_cell(g.map), g.size, joined(levels));
    fmt::format_to(o,
                   "| method | layout | quality | seconds | speed-up vs cone {} | worst band | floor |{} Pareto |\n"
                   "| --- | --- | --- | ---: | ---: | ---: | ---: |{} :---: |\n",
                   baseline, band_cols, band_align);
    for (size_t k : g.runs) {
      const ReportRun& r = runs[k];
      const ReportRun* base = nullptr;
      for (size_t q : g.runs)
        if (runs[q].method == method_name(Method::cone) && runs[q].quality == baseline && runs[q].layout == r.layout) {
          base = &runs[q];
          break;
        }
      std::string speedup = "–";
      if (base && r.seconds > 0 && base->seconds > 0) speedup = fmt::format("{:.3g}×", base->seconds / r.seconds);
      fmt::format_to(o, "| {} | {} | {} | {:.3g} | {} | {} | {} |", md_cell(r.method), md_cell(r.layout),
                     md_cell(r.quality), r.seconds, speedup, percent(headline_error(r)), percent(floor_error(r)));
      const auto got = band_worst(r.end_to_end.uniform, r.end_to_end.near_peak);
      const auto floor = band_worst(r.end_to_end.floor_uniform, r.end_to_end.floor_near_peak);
      for (size_t b = 0; b < kGlossBands; ++b) fmt::format_to(o, " {} / {} |", percent(got[b]), percent(floor[b]));
      fmt::format_to(o, " {} |\n", front[k] ? "✓" : "");
    }
    fmt::format_to(o,
                   "\nBands: run / floor. Lookups per set: {}. Threads: {}. The per-level texel error against the "
                   "floor's chain is in the CSV (set `texel`).\n",
                   joined(lookups), joined(threads));
  }
  if (runs.empty()) out += "\nNo runs.\n";
  fmt::format_to(o, "\n### Reproduce\n\n```sh\n{}\n```\n", reproduce_command);
  return out;
}

bool update_marked_section(const std::filesystem::path& doc, const std::string& section, std::string& error) {
  return update_marked_section(doc, section, report_begin_marker, report_end_marker, error);
}

bool update_marked_section(const std::filesystem::path& doc, const std::string& section, const std::string& begin,
                           const std::string& end, std::string& error) {
  std::ifstream in(doc, std::ios::binary);
  if (!in) {
    error = doc.string() + ": cannot read";
    return false;
  }
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  const size_t b = text.find(begin), e = text.find(end);
  if (b == std::string::npos || e == std::string::npos) {
    error = doc.string() + ": missing the marker " + (b == std::string::npos ? begin : end);
    return false;
  }
  if (text.find(begin, b + 1) != std::string::npos || text.find(end, e + 1) != std::string::npos) {
    error = doc.string() + ": the markers " + begin + " / " + end + " appear more than once";
    return false;
  }
  if (e < b) {
    error = doc.string() + ": " + end + " comes before " + begin;
    return false;
  }
  std::string updated = text.substr(0, b + begin.size()) + "\n" + section;
  if (!section.empty() && section.back() != '\n') updated += '\n';
  updated += text.substr(e);
  if (!write_file_atomic(doc, updated, error)) return false;
  return true;
}

bool write_report(const std::filesystem::path& dir, const std::vector<ReportRun>& runs,
                  const std::string& reproduce_command, std::string& error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    error = dir.string() + ": " + ec.message();
    return false;
  }
  return write_file_atomic(dir / "bake-report.csv", report_csv(runs), error) &&
         write_file_atomic(dir / "bake-report.svg", report_svg(runs, "glint bake: error against run time"), error) &&
         write_file_atomic(dir / "bake-report.md", report_markdown(runs, "bake-report.svg", reproduce_command), error);
}

}  // namespace glint::bake
