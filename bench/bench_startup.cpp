// Whole-process start-up benchmark, hyperfine-style: each command is run as a
// fresh process N times (posix_spawn + wait4), wall time and peak RSS per run,
// and the new and the baseline binary alternate in short blocks so that
// machine noise hits both alike. Prints median, quartiles and range per command and
// binary, and the ratio of the baseline's median to the new one's.
//
//   bench_startup [--runs N] [--cold-runs N] [--block K] NEW_GLINT BASELINE_GLINT
//
// Runs go in blocks of K (default 10) per binary, the binaries alternating,
// each block after one untimed run.
//
// Commands (from the source tree, on materials/*.glint):
//   version      glint --version
//   warm compile glint compile materials/*.glint -o OUT --cache CACHE, with
//                CACHE and OUT filled by an untimed run first (a no-op build)
//   cold compile the same with CACHE emptied before every run (untimed)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "process_run.hpp"


namespace fs = std::filesystem;

namespace {

struct Sample {
  double seconds;
  long max_rss_kb;
};

Sample run_once(const std::vector<std::string>& argv) {
  const glint::bench::ProcessRun r = glint::bench::run_process(argv);
  return {r.seconds, r.max_rss_kb};
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * double(v.size() - 1);
  const size_t i = size_t(at);
  const double f = at - double(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

struct Stats {
  double median, q1, q3, min, max;
  long rss_kb;
};

Stats stats_of(const std::vector<Sample>& s) {
  std::vector<double> t, r;
  for (const Sample& x : s) t.push_back(x.seconds), r.push_back(double(x.max_rss_kb));
  return {quantile(t, 0.5), quantile(t, 0.25), quantile(t, 0.75), *std::min_element(t.begin(), t.end()),
          *std::max_element(t.begin(), t.end()), long(quantile(r, 0.5))};
}

std::string ms(double s) { return s < 0.1 ? fmt::format("{:.1f}", s * 1e3) : fmt::format("{:.0f}", s * 1e3); }

}  // namespace

int main(int argc, char** argv) {
  int runs = 20, cold_runs = 5, block = 10;
  std::vector<std::string> bins;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--cold-runs" && i + 1 < argc) cold_runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--block" && i + 1 < argc) block = std::max(1, std::atoi(argv[++i]));
    else bins.push_back(fs::absolute(a).string());
  }
  if (bins.size() != 2) {
    fmt::print(stderr, "usage: bench_startup [--runs N] [--cold-runs N] [--block K] NEW_GLINT BASELINE_GLINT\n");
    return 2;
  }
  std::vector<std::string> materials;
  for (const auto& e : fs::directory_iterator(fs::path(GLINT_SOURCE_DIR) / "materials"))
    if (e.path().extension() == ".glint") materials.push_back(e.path().string());
  std::sort(materials.begin(), materials.end());

  const fs::path work = fs::temp_directory_path() / fmt::format("glint-bench-startup-{}", getpid());
  fs::create_directories(work);
  auto compile = [&](size_t b, const std::string& tag) {
    std::vector<std::string> v{bins[b], "compile"};
    v.insert(v.end(), materials.begin(), materials.end());
    const fs::path dir = work / fmt::format("{}-{}", tag, b);
    v.insert(v.end(), {"-o", (dir / "pkg").string(), "--cache", (dir / "cache").string()});
    return v;
  };

  struct Case {
    std::string name;
    int runs;
    bool cold;
  };
  const std::vector<Case> cases{{"--version", runs, false},
                                {"warm no-op compile", runs, false},
                                {"cold compile (empty cache)", cold_runs, true}};
  fmt::print("| command | binary | median ms | q1–q3 ms | min–max ms | peak RSS MB | runs | baseline / new |\n");
  fmt::print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const Case& c : cases) {
    std::vector<std::string> cmd[2];
    for (size_t b = 0; b < 2; ++b) {
      if (c.name == "--version") cmd[b] = {bins[b], "--version"};
      else cmd[b] = compile(b, c.cold ? "cold" : "warm");
      if (!c.cold) run_once(cmd[b]), run_once(cmd[b]);  // warm-up; fills cache and package
    }
    // Blocks of `block` runs per binary, alternating, so drift hits both
    // alike; each block starts with an untimed run, as hyperfine's warm-up,
    // because the run right after the other binary is disturbed by it (the
    // baseline's 130 MB start-up evicts what the next process would find in
    // the CPU caches).
    std::vector<Sample> samples[2];
    for (int i = 0; i < c.runs; i += block)
      for (size_t b = 0; b < 2; ++b)
        for (int k = i - 1; k < std::min(c.runs, i + block); ++k) {
          if (c.cold) fs::remove_all(work / fmt::format("cold-{}", b) / "cache");
          const Sample x = run_once(cmd[b]);
          if (k >= i) samples[b].push_back(x);
        }
    const Stats s[2] = {stats_of(samples[0]), stats_of(samples[1])};
    for (size_t b = 0; b < 2; ++b)
      fmt::print("| {} | {} | {} | {}–{} | {}–{} | {:.0f} | {} | {} |\n", c.name, b == 0 ? "new" : "baseline",
                 ms(s[b].median), ms(s[b].q1), ms(s[b].q3), ms(s[b].min), ms(s[b].max), double(s[b].rss_kb) / 1024.0,
                 c.runs, b == 0 ? fmt::format("**{:.1f}×**", s[1].median / s[0].median) : "1.0×");
    std::fflush(stdout);
  }
  fs::remove_all(work);
  return 0;
}
