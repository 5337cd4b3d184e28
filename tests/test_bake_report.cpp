// Error metrics and the bake report: the numbers on hand-made levels, the
// reference subset, the Pareto front, and the CSV / SVG / markdown outputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "glint/baker/metrics.hpp"
#include "glint/baker/report.hpp"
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

ReportRun run(const std::string& map, int size, const std::string& method, const std::string& quality,
              double seconds, double rel, int levels = 3) {
  ReportRun r;
  r.map = map;
  r.size = size;
  r.method = method;
  r.quality = quality;
  r.levels = levels;
  r.threads = 2;
  r.seconds = seconds;
  r.reference = "exact";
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
  return {run("studio", 64, "exact", "-", 40.0, 0.0), run("studio", 64, "cone", "q=4", 8.0, 2e-4),
          run("studio", 64, "fast", "q=1", 0.5, 3e-3), run("studio", 64, "fast", "q=2", 0.9, 1e-2),
          run("park, noon", 256, "cone", "q=4", 20.0, 1e-3, 4), run("park, noon", 256, "importance", "N=256", 2.0, 2e-2, 4)};
}

TEST(ReportCsv, HeaderRowsAndQuoting) {
  const std::string csv = report_csv(sample_runs());
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "map,size,method,quality,threads,seconds,level,rel_rmse,max_rel,texels,reference,pareto");
  // 1 header + 4 runs × (3 levels + overall) + 2 runs × (4 levels + overall).
  EXPECT_EQ(count(csv, "\n"), 1u + 4 * 4 + 2 * 5);
  EXPECT_EQ(count(csv, ",overall,"), 6u);
  EXPECT_NE(csv.find("\"park, noon\",256,importance,N=256,2,2,overall,0.02,0.04,384,exact,1\n"), std::string::npos)
      << csv;
  EXPECT_NE(csv.find("studio,64,fast,q=2,2,0.9,overall,0.01,0.02,288,exact,0\n"), std::string::npos) << csv;
  EXPECT_EQ(csv, report_csv(sample_runs()));
}

TEST(ReportSvg, WellFormedWithAMarkerPerRunAndTheFront) {
  const std::string svg = report_svg(sample_runs(), "Error & time <test>");
  EXPECT_EQ(xml_problem(svg), "") << svg;
  EXPECT_EQ(count(svg, "class=\"marker\""), sample_runs().size());
  EXPECT_EQ(count(svg, "class=\"panel\""), 2u);
  EXPECT_EQ(count(svg, "class=\"pareto-front\""), 2u);
  // studio's front (fast q=2 is slower and worse than q=1): fast q=1, cone,
  // exact; 3 points make a 5-vertex staircase.
  const size_t p = svg.find("class=\"pareto-front\" points=\"");
  ASSERT_NE(p, std::string::npos);
  const size_t b = p + std::string("class=\"pareto-front\" points=\"").size();
  EXPECT_EQ(count(svg.substr(b, svg.find('"', b) - b), ","), 5u);
  EXPECT_EQ(count(svg, "class=\"front-ring\""), 5u);  // 3 in studio, 2 in park
  EXPECT_NE(svg.find("1 % error"), std::string::npos);
  EXPECT_NE(svg.find("Error &amp; time &lt;test&gt;"), std::string::npos);
}

TEST(ReportSvg, ZeroErrorRunIsClampedAndNoted) {
  const std::string with_zero = report_svg(sample_runs(), "t");
  EXPECT_NE(with_zero.find("bottom edge"), std::string::npos);
  std::vector<ReportRun> no_zero = sample_runs();
  no_zero.erase(no_zero.begin());
  EXPECT_EQ(report_svg(no_zero, "t").find("bottom edge"), std::string::npos);
}

TEST(ReportSvg, EmptyIsStillValid) { EXPECT_EQ(xml_problem(report_svg({}, "none")), ""); }

TEST(ReportMarkdown, TablesSpeedUpsAndReproduceBlock) {
  const std::string md = report_markdown(sample_runs(), "img/bake-report.svg", "glint bake --report out maps/*.exr");
  EXPECT_NE(md.find("![Error against run time of every bake method](img/bake-report.svg)"), std::string::npos);
  EXPECT_NE(md.find("### studio, 64² faces, 3 levels"), std::string::npos);
  EXPECT_NE(md.find("### park, noon, 256² faces, 4 levels"), std::string::npos);
  // Speed-up is against cone q=4 of the same map: 8 s / 0.5 s and 20 s / 2 s.
  EXPECT_NE(md.find("| fast | q=1 | 0.5 | 16× | 0.3 % | 0.3 % | 0.6 % | ✓ |"), std::string::npos) << md;
  EXPECT_NE(md.find("| fast | q=2 | 0.9 | 8.89× | 1 % | 1 % | 2 % |  |"), std::string::npos) << md;
  EXPECT_NE(md.find("| importance | N=256 | 2 | 10× | 2 % | 2 % | 4 % | ✓ |"), std::string::npos) << md;
  EXPECT_NE(md.find("| exact | - | 40 | 0.2× | 0 % | 0 % | 0 % | ✓ |"), std::string::npos) << md;
  EXPECT_EQ(count(md, "\n| cone | q=4 |"), 2u);
  EXPECT_NE(md.find("### Reproduce\n\n```sh\nglint bake --report out maps/*.exr\n```\n"), std::string::npos);
}

TEST(ReportMarkdown, NoConeBaselineGivesDashes) {
  const std::string md = report_markdown({run("m", 32, "fast", "q=1", 1.0, 0.1)}, "r.svg", "cmd");
  EXPECT_NE(md.find("| fast | q=1 | 1 | – |"), std::string::npos) << md;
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
