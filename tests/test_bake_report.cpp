// Error metrics and the bake report: the numbers on hand-made levels, the
// reference subset, the headline and the Pareto front, the CSV / SVG /
// markdown outputs, a small sweep judged end to end, and the synthetic maps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "glint/baker/metrics.hpp"
#include "glint/baker/report.hpp"
#include "glint/baker/synthetic.hpp"
#include "support/test_support.hpp"

using namespace glint;
using namespace glint::bake;
using cube::constant_level;

namespace {

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

// A run whose worst band is `rel` (band 2 of the near-peak set; the others
// are fractions of it) and whose floor's worst band is rel / 4.
ReportRun run(const std::string& map, int size, const std::string& method, const std::string& quality,
              double seconds, double rel, int levels = 3, const std::string& layout = "texel") {
  ReportRun r;
  r.map = map;
  r.size = size;
  r.method = method;
  r.quality = quality;
  r.layout = layout;
  r.levels = levels;
  r.threads = 2;
  r.seconds = seconds;
  for (size_t b = 0; b < kGlossBands; ++b) {
    const double f = b == 2 ? 1.0 : 0.5;
    r.end_to_end.uniform[b] = BandError{10, f * rel / 2, rel};
    r.end_to_end.near_peak[b] = BandError{10, f * rel, 2 * rel};
    r.end_to_end.floor_uniform[b] = BandError{10, f * rel / 8, rel / 4};
    r.end_to_end.floor_near_peak[b] = BandError{10, f * rel / 4, rel / 2};
  }
  for (int l = 0; l < levels; ++l) r.per_level.push_back(ErrorStats{l == 0 ? 0.0 : rel, 2 * rel, 96});
  r.overall = ErrorStats{rel, 2 * rel, size_t(96 * levels)};
  return r;
}

// Tag balance, one root element, and no stray '&' or '<': enough to show a
// hand-written SVG is well-formed XML.
std::string xml_problem(const std::string& s) {
  std::vector<std::string> stack;
  int roots = 0;
  for (size_t p = 0; p < s.size();) {
    if (s[p] == '&') {
      const size_t semi = s.find(';', p);
      const std::string ent = semi == std::string::npos ? "" : s.substr(p, semi - p + 1);
      if (ent != "&amp;" && ent != "&lt;" && ent != "&gt;" && ent != "&quot;" && ent != "&apos;")
        return "bad entity at " + std::to_string(p);
      p = semi + 1;
      continue;
    }
    if (s[p] != '<') {
      if (s[p] == '>') return "stray '>' at " + std::to_string(p);
      ++p;
      continue;
    }
    if (s.compare(p, 2, "<?") == 0) {
      p = s.find("?>", p);
      if (p == std::string::npos) return "unterminated <?";
      p += 2;
      continue;
    }
    if (s.compare(p, 4, "<!--") == 0) {
      p = s.find("-->", p);
      if (p == std::string::npos) return "unterminated comment";
      p += 3;
      continue;
    }
    const size_t close = s.find('>', p);
    if (close == std::string::npos) return "unterminated tag";
    const std::string tag = s.substr(p + 1, close - p - 1);
    if (tag.find('<') != std::string::npos) return "'<' inside a tag at " + std::to_string(p);
    if (count(tag, "\"") % 2) return "unbalanced quotes in <" + tag + ">";
    if (!tag.empty() && tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1)) return "</" + tag.substr(1) + "> closes nothing open";
      stack.pop_back();
    } else {
      const std::string name = tag.substr(0, tag.find_first_of(" \n/"));
      if (stack.empty() && ++roots > 1) return "more than one root";
      if (tag.back() != '/') stack.push_back(name);
    }
    p = close + 1;
  }
  if (!stack.empty()) return "<" + stack.back() + "> never closed";
  return roots == 1 ? "" : "no root element";
}

}  // namespace

// ---- metrics ---------------------------------------------------------------

TEST(Metrics, ConstantOffsetGivesItsRelativeSize) {
  // |ref| = 6 and |got − ref| = 1.5 everywhere: rel RMSE 0.25 exactly.
  const ErrorStats s = compare_level(constant_level(4, {2, 4, 5.5f}), constant_level(4, {2, 4, 4}));
  EXPECT_DOUBLE_EQ(s.rel_rmse, 0.25);
  EXPECT_EQ(s.texels, 6u * 16u);
  // The floor is 1e-3 of rms|ref| = 6.
  EXPECT_DOUBLE_EQ(s.max_rel, 1.5 / (6.0 + 6e-3));
}

TEST(Metrics, AlphaIsIgnored) {
  cube::Level got = constant_level(2, {1, 1, 1});
  for (auto& f : got.faces)
    for (auto& t : f) t.w = 7.0f;
  EXPECT_EQ(compare_level(got, constant_level(2, {1, 1, 1})).rel_rmse, 0.0);
}

TEST(Metrics, MaxRelFloorKeepsBlackTexelsFinite) {
  // One bright face, five black ones; a small error on a black texel.
  cube::Level ref = constant_level(4, {0, 0, 0});
  for (auto& t : ref.faces[0]) t = glm::vec4(100, 0, 0, 1);
  cube::Level got = ref;
  got.at(3, 1, 1) = glm::vec4(0.5f, 0, 0, 1);
  const ErrorStats s = compare_level(got, ref);
  const double rms = std::sqrt(100.0 * 100.0 * 16 / 96);
  ASSERT_TRUE(std::isfinite(s.max_rel));
  EXPECT_NEAR(s.max_rel, 0.5 / (1e-3 * rms), 1e-9);
  // The same error on a bright texel is relative to its own brightness.
  cube::Level got2 = ref;
  got2.at(0, 1, 1) = glm::vec4(100.5f, 0, 0, 1);
  EXPECT_NEAR(compare_level(got2, ref).max_rel, 0.5 / (100 + 1e-3 * rms), 1e-9);
}

TEST(Metrics, BlackReferenceIsZeroOrInfinite) {
  const cube::Level black = constant_level(2, {0, 0, 0});
  EXPECT_EQ(compare_level(black, black).rel_rmse, 0.0);
  EXPECT_EQ(compare_level(black, black).max_rel, 0.0);
  EXPECT_TRUE(std::isinf(compare_level(constant_level(2, {1, 0, 0}), black).rel_rmse));
}

TEST(Metrics, NanInResultIsNotHidden) {
  cube::Level got = constant_level(2, {1, 1, 1});
  got.at(2, 0, 1).x = std::numeric_limits<float>::quiet_NaN();
  const ErrorStats s = compare_level(got, constant_level(2, {1, 1, 1}));
  EXPECT_TRUE(std::isnan(s.rel_rmse));
  EXPECT_TRUE(std::isnan(s.max_rel));
}

TEST(Metrics, SizeMismatchThrows) {
  EXPECT_THROW(compare_level(constant_level(4, {1, 1, 1}), constant_level(2, {1, 1, 1})), std::invalid_argument);
}

TEST(Metrics, CompareTexelsUsesOnlyItsLevel) {
  cube::Chain c = cube::make_chain(4, 2);
  for (auto& lv : c.levels)
    for (auto& f : lv.faces) std::fill(f.begin(), f.end(), glm::vec4(3, 0, 4, 1));
  const std::vector<TexelRef> where = {{0, 0, 0, 0}, {0, 5, 3, 3}, {1, 2, 1, 0}, {1, 4, 0, 1}};
  // Level 0 references match; level 1 ones are off by 1 in 5.
  const std::vector<glm::dvec3> ref = {{3, 0, 4}, {3, 0, 4}, {3, 0, 5}, {3, 0, 3}};
  const ErrorStats s0 = compare_texels(c, where, ref, 0);
  EXPECT_EQ(s0.texels, 2u);
  EXPECT_EQ(s0.rel_rmse, 0.0);
  const ErrorStats s1 = compare_texels(c, where, ref, 1);
  EXPECT_EQ(s1.texels, 2u);
  EXPECT_NEAR(s1.rel_rmse, std::sqrt(2.0 / (34.0 + 18.0)), 1e-12);
}

TEST(Metrics, CompareTexelsRejectsBadInput) {
  const cube::Chain c = cube::make_chain(4, 2);
  EXPECT_THROW(compare_texels(c, {{0, 0, 0, 0}}, {}, 0), std::invalid_argument);
  EXPECT_THROW(compare_texels(c, {{1, 0, 2, 0}}, {{1, 1, 1}}, 1), std::invalid_argument);  // level 1 is 2²
  EXPECT_THROW(compare_texels(c, {}, {}, 2), std::invalid_argument);
}

TEST(Metrics, CombineWeighsLevelsEquallyAndSkipsUncompared) {
  const ErrorStats all = combine({{0.1, 0.5, 6000}, {0.3, 0.2, 6}, {9.0, 9.0, 0}});
  EXPECT_NEAR(all.rel_rmse, std::sqrt((0.01 + 0.09) / 2), 1e-15);
  EXPECT_EQ(all.max_rel, 0.5);
  EXPECT_EQ(all.texels, 6006u);
}

// ---- reference subset ------------------------------------------------------

TEST(ReferenceSubset, DeterministicAndSeeded) {
  const auto a = reference_subset(32, 4, 200, 7), b = reference_subset(32, 4, 200, 7);
  const auto c = reference_subset(32, 4, 200, 8);
  auto same = [](const std::vector<TexelRef>& x, const std::vector<TexelRef>& y) {
    return std::equal(x.begin(), x.end(), y.begin(), y.end(), [](const TexelRef& p, const TexelRef& q) {
      return p.level == q.level && p.face == q.face && p.i == q.i && p.j == q.j;
    });
  };
  EXPECT_TRUE(same(a, b));
  EXPECT_FALSE(same(a, c));
}

TEST(ReferenceSubset, InBoundsSortedUniqueAndCapped) {
  const int size = 16, levels = 5, per_level = 300;
  const auto t = reference_subset(size, levels, per_level, 1);
  std::vector<size_t> per(levels, 0);
  std::set<std::tuple<int, int, int, int>> seen;
  for (size_t k = 0; k < t.size(); ++k) {
    const int s = cube::level_size(size, t[k].level);
    ASSERT_TRUE(t[k].level >= 0 && t[k].level < levels);
    ASSERT_TRUE(t[k].face >= 0 && t[k].face < 6 && t[k].i >= 0 && t[k].i < s && t[k].j >= 0 && t[k].j < s);
    const auto key = std::make_tuple(t[k].level, t[k].face, t[k].j, t[k].i);
    if (k > 0) {
      EXPECT_LT(*seen.rbegin(), key) << "not sorted or repeated at " << k;
    }
    seen.insert(key);
    ++per[size_t(t[k].level)];
  }
  // 6·16² = 1536 and 6·8² = 384 exceed the cap; 6·4², 6·2², 6·1² do not.
  EXPECT_EQ(per, (std::vector<size_t>{300, 300, 96, 24, 6}));
}

TEST(ReferenceSubset, IncludesCornersAndEdgeMidpoints) {
  const auto t = reference_subset(16, 3, 100, 3);
  std::set<std::tuple<int, int, int, int>> in;
  for (const TexelRef& r : t) in.insert({r.level, r.face, r.i, r.j});
  for (int level = 0; level < 3; ++level) {
    const int s = cube::level_size(16, level), m = s / 2, e = s - 1;
    for (int f = 0; f < 6; ++f)
      for (auto [i, j] : {std::pair{0, 0}, {e, 0}, {0, e}, {e, e}, {m, 0}, {m - 1, 0}, {m, e}, {0, m}, {e, m - 1}})
        EXPECT_TRUE(in.count({level, f, i, j})) << "level " << level << " face " << f << " (" << i << ", " << j << ")";
  }
}

TEST(ReferenceSubset, CapBelowTheSeamTexelsKeepsCornersFirst) {
  const auto t = reference_subset(8, 1, 10, 0);
  ASSERT_EQ(t.size(), 10u);
  for (const TexelRef& r : t) EXPECT_TRUE((r.i == 0 || r.i == 7) && (r.j == 0 || r.j == 7));
}

TEST(ReferenceSubset, NearlyFullAndFull) {
  EXPECT_EQ(reference_subset(8, 1, 380, 5).size(), 380u);  // the leave-out path
  EXPECT_EQ(reference_subset(8, 1, 10000, 5).size(), 384u);
  EXPECT_TRUE(reference_subset(8, 2, 0, 5).empty());
}

// ---- Pareto front ----------------------------------------------------------

TEST(Pareto, DominatedRunsAreExcludedAndFrontSortedByTime) {
  const std::vector<ReportRun> runs = {run("m", 64, "cone", "q=4", 1.0, 0.1),   // front
                                       run("m", 64, "fast", "q=1", 2.0, 0.05),  // front
                                       run("m", 64, "fast", "q=2", 3.0, 0.2),   // dominated by both
                                       run("m", 64, "importance", "N=64", 0.5, 0.5)};
  EXPECT_EQ(pareto_front(runs), (std::vector<size_t>{3, 0, 1}));
}

TEST(Pareto, TiesStayAndEqualOnOneAxisIsDominated) {
  const std::vector<ReportRun> runs = {run("m", 64, "cone", "q=4", 1.0, 0.1),
                                       run("m", 64, "cone", "q=4", 1.0, 0.1),   // equal: both stay
                                       run("m", 64, "fast", "q=1", 1.0, 0.2),   // as fast, worse
                                       run("m", 64, "fast", "q=2", 2.0, 0.1)};  // as good, slower
  EXPECT_EQ(pareto_front(runs), (std::vector<size_t>{0, 1}));
}

TEST(Pareto, TakenPerMapAndSize) {
  const std::vector<ReportRun> runs = {run("a", 64, "cone", "q=4", 1.0, 0.01), run("b", 64, "cone", "q=4", 9.0, 0.9),
                                       run("a", 128, "cone", "q=4", 5.0, 0.5), run("a", 64, "fast", "q=1", 2.0, 0.5)};
  EXPECT_EQ(pareto_front(runs), (std::vector<size_t>{0, 2, 1}));
}

TEST(Pareto, NonFiniteRunsAreNeitherOnNorDominating) {
  const std::vector<ReportRun> runs = {run("m", 64, "cone", "q=4", 1.0, std::nan("")),
                                       run("m", 64, "fast", "q=1", 0.1, -std::log(0.0)), run("m", 64, "fast", "q=2", 2.0, 0.3)};
  EXPECT_EQ(pareto_front(runs), (std::vector<size_t>{2}));
}

// ---- outputs ---------------------------------------------------------------

std::vector<ReportRun> sample_runs() {
  return {run("studio", 64, "exact", "-", 40.0, 0.0),
          run("studio", 64, "cone", "q=4", 8.0, 2e-4),
          run("studio", 64, "fast", "q=1", 0.5, 3e-3),
          run("studio", 64, "fast", "q=2", 0.9, 1e-2),
          run("studio", 64, "cone", "q=4", 6.0, 4e-3, 4, "linear"),
          run("studio", 64, "fast", "q=1", 0.4, 5e-2, 4, "linear"),
          run("park, noon", 64, "cone", "q=4", 20.0, 1e-3),
          run("park, noon", 64, "fast", "q=1", 2.0, 2e-2),
          run("park, noon", 64, "cone", "q=4", 7.0, 2e-3, 4, "linear"),
          run("park, noon", 64, "fast", "q=1", 0.3, 1e-2, 4, "linear"),
          run("park, noon", 256, "importance", "N=256", 2.0, 2e-2, 4)};
}

TEST(Headline, WorstBandOverBothSetsAndNanWins) {
  ReportRun r = run("m", 8, "fast", "q=1", 1.0, 0.2);
  EXPECT_DOUBLE_EQ(headline_error(r), 0.2);
  EXPECT_DOUBLE_EQ(floor_error(r), 0.05);
  const auto bands = band_worst(r.end_to_end.uniform, r.end_to_end.near_peak);
  EXPECT_DOUBLE_EQ(bands[0], 0.1);
  EXPECT_DOUBLE_EQ(bands[2], 0.2);
  // The uniform set worse in one band: that band's figure is the uniform one.
  r.end_to_end.uniform[4].rel_rmse = 0.7;
  EXPECT_DOUBLE_EQ(band_worst(r.end_to_end.uniform, r.end_to_end.near_peak)[4], 0.7);
  EXPECT_DOUBLE_EQ(headline_error(r), 0.7);
  r.end_to_end.near_peak[1].rel_rmse = std::nan("");
  EXPECT_TRUE(std::isnan(headline_error(r)));
}

TEST(Pareto, TakenOverBothLayoutsOfAMap) {
  // The linear run is faster and better than the texel one: it dominates it.
  const std::vector<ReportRun> runs = {run("m", 64, "fast", "q=1", 2.0, 0.2),
                                       run("m", 64, "fast", "q=1", 1.0, 0.1, 4, "linear")};
  EXPECT_EQ(pareto_front(runs), (std::vector<size_t>{1}));
}

TEST(ReportCsv, HeaderRowsAndQuoting) {
  const std::string csv = report_csv(sample_runs());
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "map,size,layout,levels,method,quality,threads,seconds,set,item,rel_rmse,p99,count,floor_rel_rmse,"
            "floor_p99,pareto");
  // Per run: a headline row, 2 sets × 5 bands, and one row per level.
  size_t rows = 1;
  for (const ReportRun& r : sample_runs()) rows += 1 + 2 * kGlossBands + size_t(r.levels);
  EXPECT_EQ(count(csv, "\n"), rows);
  EXPECT_EQ(count(csv, ",headline,worst band,"), sample_runs().size());
  EXPECT_NE(csv.find("\"park, noon\",256,texel,4,importance,N=256,2,2,headline,worst band,0.02,,0,0.005,,1\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("studio,64,texel,3,fast,q=2,2,0.9,near_peak,\"[0.5,0.75)\",0.01,0.02,10,0.0025,0.005,0\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("studio,64,linear,4,fast,q=1,2,0.4,texel,3,0.05,0.1,96,,,"), std::string::npos) << csv;
  EXPECT_EQ(csv, report_csv(sample_runs()));
}

TEST(ReportSvg, WellFormedWithAMarkerPerRunTheFrontAndTheFloors) {
  const std::string svg = report_svg(sample_runs(), "Error & time <test>");
  EXPECT_EQ(xml_problem(svg), "") << svg;
  EXPECT_EQ(count(svg, "class=\"marker\""), sample_runs().size());
  EXPECT_EQ(count(svg, "class=\"panel\""), 3u);
  EXPECT_EQ(count(svg, "class=\"pareto-front\""), 3u);
  // studio 64²'s front over both layouts: fast q=1 linear (0.4 s), fast q=1
  // texel, cone q=4 texel, exact. fast q=2 is slower and worse than q=1 and
  // cone q=4 linear than cone q=4 texel. 4 points make a 7-vertex staircase.
  const size_t p = svg.find("class=\"pareto-front\" points=\"");
  ASSERT_NE(p, std::string::npos);
  const size_t b = p + std::string("class=\"pareto-front\" points=\"").size();
  EXPECT_EQ(count(svg.substr(b, svg.find('"', b) - b), ","), 7u);
  // park 64²: fast q=1 linear 0.3 s 1 %, fast q=1 texel 2 s 2 % (dominated),
  // cone linear 7 s 0.2 %, cone texel 20 s 0.1 %: 3 on the front; park 256²: 1.
  EXPECT_EQ(count(svg, "class=\"front-ring\""), 4u + 3u + 1u);
  // One floor per layout per panel (the 256² panel has only the texel layout).
  EXPECT_EQ(count(svg, "class=\"floor\""), 5u);
  EXPECT_EQ(count(svg, ">floor (texel)</text>"), 3u);
  EXPECT_EQ(count(svg, ">floor (linear)</text>"), 2u);
  // Linear-layout markers are hollow.
  EXPECT_EQ(count(svg, "class=\"marker\" fill=\"#fff\""), 4u);
  EXPECT_NE(svg.find("1 % error"), std::string::npos);
  EXPECT_NE(svg.find("Error &amp; time &lt;test&gt;"), std::string::npos);
}

TEST(ReportSvg, FloorLineSitsAtTheFloorsError) {
  // One panel, one run: error 10 %, floor 2.5 %; the y axis spans the
  // decades 10^-2..10^-1 (the 1 % guide and both values), so the floor lies
  // log10(0.1/0.025) = 0.6 of the height below the top.
  const std::string svg = report_svg({run("m", 8, "fast", "q=1", 1.0, 0.1)}, "t");
  const size_t p = svg.find("class=\"floor\"");
  ASSERT_NE(p, std::string::npos);
  const size_t y1 = svg.find("y1=\"", p) + 4;
  const double y = std::stod(svg.substr(y1, svg.find('"', y1) - y1));
  const size_t r = svg.find("<rect x=", svg.find("class=\"panel\""));
  const size_t ty = svg.find("y=\"", r) + 3, th = svg.find("height=\"", r) + 8;
  const double top = std::stod(svg.substr(ty, svg.find('"', ty) - ty));
  const double height = std::stod(svg.substr(th, svg.find('"', th) - th));
  const double expected = top + height * (-1.0 - std::log10(0.025));
  EXPECT_NEAR(y, expected, 0.02) << svg.substr(p, 200);
}

TEST(ReportSvg, ZeroErrorRunIsClampedAndNoted) {
  const std::string with_zero = report_svg(sample_runs(), "t");
  EXPECT_NE(with_zero.find("bottom edge"), std::string::npos);
  std::vector<ReportRun> no_zero = sample_runs();
  no_zero.erase(no_zero.begin());
  EXPECT_EQ(report_svg(no_zero, "t").find("bottom edge"), std::string::npos);
}

TEST(ReportSvg, EmptyIsStillValid) { EXPECT_EQ(xml_problem(report_svg({}, "none")), ""); }

TEST(ReportMarkdown, WorstMapSummaryPerRunTablesAndReproduceBlock) {
  const std::string md = report_markdown(sample_runs(), "img/bake-report.svg", "glint bake --report out maps/*.exr");
  EXPECT_NE(md.find("![Error against run time of every bake method](img/bake-report.svg)"), std::string::npos);
  EXPECT_NE(md.find("### Worst map, 64² faces"), std::string::npos) << md;
  EXPECT_NE(md.find("### Worst map, 256² faces"), std::string::npos) << md;
  // fast q=1 texel: studio 0.3 %, park 2 %: park is the worst in the headline,
  // every band and the floor; the slowest of the two is park's 2 s.
  EXPECT_NE(md.find("| fast | texel | q=1 | 2 | 2 % park, noon | 1 % park, noon | 1 % park, noon | 2 % park, noon | "
                    "1 % park, noon | 1 % park, noon | 0.5 % park, noon |\n"),
            std::string::npos)
      << md;
  // fast q=1 linear: studio 5 % beats park's 1 %.
  EXPECT_NE(md.find("| fast | linear | q=1 | 0.4 | 5 % studio |"), std::string::npos) << md;
  EXPECT_NE(md.find("### studio, 64² faces (levels: texel 3, linear 4)"), std::string::npos) << md;
  EXPECT_NE(md.find("### park, noon, 256² faces (levels: texel 4)"), std::string::npos) << md;
  // Speed-up is against cone q=4 of the same map and layout: 8 s / 0.5 s, 6 s / 0.4 s.
  EXPECT_NE(md.find("| fast | texel | q=1 | 0.5 | 16× | 0.3 % | 0.075 % | 0.15 % / 0.0375 % |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| fast | linear | q=1 | 0.4 | 15× | 5 % | 1.25 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| exact | texel | - | 40 | 0.2× | 0 % | 0 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| importance | texel | N=256 | 2 | – |"), std::string::npos) << md;
  EXPECT_EQ(count(md, "\n| cone | texel | q=4 | 8 |"), 1u);
  EXPECT_NE(md.find("### Reproduce\n\n```sh\nglint bake --report out maps/*.exr\n```\n"), std::string::npos);
}

TEST(QualityLabel, ResolvesDefaults) {
  EXPECT_EQ(quality_label(Method::cone, 0, 0), "q=4");
  EXPECT_EQ(quality_label(Method::fast, 2.5, 0), "q=2.5");
  EXPECT_EQ(quality_label(Method::importance, 0, 0), "N=" + std::to_string(default_samples()));
  EXPECT_EQ(quality_label(Method::vulkan, 0, 64), "N=64");
  EXPECT_EQ(quality_label(Method::exact, 3, 3), "-");
}

// ---- files -----------------------------------------------------------------

TEST(MarkedSection, ReplacesOnlyBetweenMarkers) {
  test::TempDir dir;
  const auto doc = dir.write("baking.md",
                             "# Baking\n\nintro\n<!-- bake-report:begin -->\nold table\n<!-- bake-report:end -->\ntail\n");
  std::string error;
  ASSERT_TRUE(update_marked_section(doc, "## New\n\nrows", error)) << error;
  EXPECT_EQ(test::read_text(doc),
            "# Baking\n\nintro\n<!-- bake-report:begin -->\n## New\n\nrows\n<!-- bake-report:end -->\ntail\n");
  // Idempotent: a second update gives the same file.
  ASSERT_TRUE(update_marked_section(doc, "## New\n\nrows\n", error)) << error;
  EXPECT_EQ(count(test::read_text(doc), "rows"), 1u);
}

TEST(MarkedSection, MissingOrMisorderedMarkersAreErrors) {
  test::TempDir dir;
  const std::string body = "# Baking\n<!-- bake-report:begin -->\nno end\n";
  const auto doc = dir.write("a.md", body);
  std::string error;
  EXPECT_FALSE(update_marked_section(doc, "x", error));
  EXPECT_NE(error.find("bake-report:end"), std::string::npos) << error;
  EXPECT_EQ(test::read_text(doc), body);
  const auto swapped = dir.write("b.md", "<!-- bake-report:end -->\n<!-- bake-report:begin -->\n");
  error.clear();
  EXPECT_FALSE(update_marked_section(swapped, "x", error));
  EXPECT_FALSE(error.empty());
  error.clear();
  EXPECT_FALSE(update_marked_section(dir.path() / "missing.md", "x", error));
  EXPECT_FALSE(error.empty());
}

TEST(WriteReport, WritesTheThreeFiles) {
  test::TempDir dir;
  std::string error;
  ASSERT_TRUE(write_report(dir.path() / "out", sample_runs(), "glint bake --report out", error)) << error;
  EXPECT_EQ(test::read_text(dir.path() / "out/bake-report.csv"), report_csv(sample_runs()));
  EXPECT_EQ(xml_problem(test::read_text(dir.path() / "out/bake-report.svg")), "");
  EXPECT_NE(test::read_text(dir.path() / "out/bake-report.md").find("](bake-report.svg)"), std::string::npos);
}

// ---- the sweep, end to end -------------------------------------------------

TEST(Sweep, EveryLayoutAndSettingJudgedWithTheFloorComputedOnce) {
  SweepOptions so;
  so.maps = {test::source_dir() / ".cache/assets/decoded/venice.exr"};
  so.sizes = {8};
  so.lookups = 300;
  so.exact_max_size = 8;
  so.threads = 2;
  so.settings = {{Method::exact, 0, 0}, {Method::cone, 4, 0}, {Method::fast, 1, 0}, {Method::importance, 0, 64}};
  std::vector<ReportRun> runs;
  std::string error;
  ASSERT_TRUE(run_sweep(so, runs, error)) << error;
  ASSERT_EQ(runs.size(), 2 * so.settings.size());
  const int texel_levels = texel_layout(8, GlossMapping{}).levels(), linear_levels = cube::max_levels(8);
  double worst_ratio = 0, best_ratio = HUGE_VAL;
  for (size_t k = 0; k < runs.size(); ++k) {
    const ReportRun& r = runs[k];
    const ReportRun& first = runs[k < so.settings.size() ? 0 : so.settings.size()];
    EXPECT_EQ(r.map, "venice.exr");
    EXPECT_EQ(r.layout, k < so.settings.size() ? "texel" : "linear");
    EXPECT_EQ(r.method, method_name(so.settings[k % so.settings.size()].method));
    EXPECT_EQ(r.levels, r.layout == "texel" ? texel_levels : linear_levels);
    // One floor per layout, the same for every run of it.
    for (size_t b = 0; b < kGlossBands; ++b) {
      EXPECT_EQ(r.end_to_end.floor_uniform[b].rel_rmse, first.end_to_end.floor_uniform[b].rel_rmse);
      EXPECT_EQ(r.end_to_end.floor_near_peak[b].rel_rmse, first.end_to_end.floor_near_peak[b].rel_rmse);
      EXPECT_GT(r.end_to_end.uniform[b].lookups, 0u) << b;
    }
    size_t lookups = 0;
    for (const BandError& b : r.end_to_end.uniform) lookups += b.lookups;
    EXPECT_EQ(lookups, so.lookups);
    // The diagnostic: per level against the floor's chain, whose level 0 is
    // the same footprint average, so level 0 matches exactly.
    ASSERT_EQ(r.per_level.size(), size_t(r.levels));
    EXPECT_EQ(r.per_level[0].rel_rmse, 0.0);
    EXPECT_GT(r.overall.texels, 0u);
    EXPECT_TRUE(std::isfinite(headline_error(r)) && headline_error(r) > 0) << r.method;
    EXPECT_GT(floor_error(r), 0.0);
    // No baker beats the format by much: every run is near or above the floor.
    const double ratio = headline_error(r) / floor_error(r);
    worst_ratio = std::max(worst_ratio, ratio);
    best_ratio = std::min(best_ratio, ratio);
    EXPECT_GT(ratio, 0.8) << r.method << " " << r.layout;
    // exact (footprint-integrated from level 0) lands near the floor (the
    // source convolved at texel centres).
    if (r.method == "exact") {
      EXPECT_LT(ratio, 1.5) << r.layout;
    }
    std::printf("%-10s %-6s %.3g s  headline %.4f  floor %.4f  ratio %.3f\n", r.method.c_str(), r.layout.c_str(),
                r.seconds, headline_error(r), floor_error(r), ratio);
  }
  std::printf("headline / floor over runs: %.3f .. %.3f\n", best_ratio, worst_ratio);
  // The outputs take it whole.
  EXPECT_EQ(xml_problem(report_svg(runs, "t")), "");
  EXPECT_NE(report_markdown(runs, "r.svg", "cmd").find("### Worst map, 8² faces"), std::string::npos);
}

TEST(Sweep, SettingsCoverEveryMethodOfTheTable) {
  std::set<Method> with_vulkan, without;
  for (const SweepSetting& s : sweep_settings(true)) with_vulkan.insert(s.method);
  for (const SweepSetting& s : sweep_settings(false)) without.insert(s.method);
  for (Method m : kMethods) {
    EXPECT_TRUE(with_vulkan.count(m)) << method_name(m);
    EXPECT_EQ(without.count(m), m == Method::vulkan ? 0u : 1u) << method_name(m);
  }
}

// ---- synthetic maps --------------------------------------------------------

TEST(Synthetic, SunEnergyAndDirection) {
  const double radius = 0.5 * kSunDiameterDegrees * M_PI / 180.0;
  const double disc = 2.0 * M_PI * (1.0 - std::cos(radius));
  double worst_energy = 0, worst_angle = 0;
  for (const std::string& name : synthetic_names()) {
    LatLong m;
    std::string error;
    ASSERT_TRUE(load_latlong(name, NegativeRule::clamp, m, error)) << error;
    ASSERT_EQ(m.width, kSyntheticWidth);
    ASSERT_EQ(m.height, kSyntheticWidth / 2);
    const glm::dvec3 sun = *synthetic_sun_direction(name);
    double energy = 0, brightest = -1;
    size_t at = 0, lit = 0;
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x) {
        const size_t i = size_t(y) * size_t(m.width) + size_t(x);
        const glm::dvec3 d = cube::latlong_direction((x + 0.5) / m.width, (y + 0.5) / m.height);
        const double omega = (2.0 * M_PI / m.width) * (std::cos(M_PI * y / m.height) - std::cos(M_PI * (y + 1) / m.height));
        const double excess = double(m.pixels[i].x) - synthetic_sky(d).x;
        energy += excess * omega;
        lit += excess > 1.0;
        if (m.pixels[i].x > brightest) brightest = m.pixels[i].x, at = i;
      }
    const double rel = std::abs(energy / (kSunRadiance * disc) - 1.0);
    const glm::dvec3 d = cube::latlong_direction((double(at % size_t(m.width)) + 0.5) / m.width,
                                                 (double(at / size_t(m.width)) + 0.5) / m.height);
    const double angle = std::acos(std::min(1.0, glm::dot(d, sun))) * 180.0 / M_PI;
    worst_energy = std::max(worst_energy, rel);
    worst_angle = std::max(worst_angle, angle);
    EXPECT_LT(rel, 0.01) << name;
    EXPECT_LT(angle, 0.15) << name;  // within the texel holding the centre
    EXPECT_GE(lit, 4u) << name << ": the disc should span several texels";
    EXPECT_LE(brightest, kSunRadiance + 1.0) << name;
  }
  std::printf("worst disc energy error %.3g, worst brightest-texel angle %.3g°\n", worst_energy, worst_angle);
  // The stated directions.
  EXPECT_EQ(*synthetic_sun_direction("synthetic:sun-centre"), glm::dvec3(0, 0, -1));
  EXPECT_NEAR(glm::dot(*synthetic_sun_direction("synthetic:sun-corner"), glm::dvec3(1, 1, 1) / std::sqrt(3.0)), 1.0,
              1e-12);
  EXPECT_NEAR(glm::dot(*synthetic_sun_direction("synthetic:sun-edge"), glm::dvec3(1, 1, 0) / std::sqrt(2.0)), 1.0,
              1e-12);
}

TEST(Synthetic, UnknownNameIsAnErrorNamingTheKnownOnes) {
  LatLong m;
  std::string error;
  EXPECT_FALSE(load_latlong("synthetic:moon", NegativeRule::clamp, m, error));
  EXPECT_NE(error.find("synthetic:sun-corner"), std::string::npos) << error;
  EXPECT_FALSE(synthetic_sun_direction("synthetic:moon"));
  EXPECT_FALSE(is_synthetic("studio.exr"));
}
