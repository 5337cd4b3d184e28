// Whole-process scene build benchmark: `glint build scenes/bathroom.scene.json`
// as fresh processes (posix_spawn + wait4), in three states, in one run:
//   cold       an empty cache and no OUT before every run (everything compiled,
//              captured, baked, rendered)
//   fresh OUT  a warm cache, OUT removed before every run (the stage cache
//              supplies captures and views; the image module still loads)
//   warm       nothing changed since the last build (up to date: the input key
//              matches, no Vulkan, no image module)
// and prints the medians and cold / warm, cold / fresh-OUT ratios.
//
//   bench_build [--runs N] [--cold-runs N] [--scene FILE] [-- EXTRA BUILD ARGS] GLINT
#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "process_run.hpp"

namespace fs = std::filesystem;

namespace {

double run_once(const std::vector<std::string>& argv) { return glint::bench::run_process(argv).seconds; }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::string ms(double s) { return s < 0.1 ? fmt::format("{:.1f} ms", s * 1e3) : fmt::format("{:.0f} ms", s * 1e3); }

}  // namespace

int main(int argc, char** argv) {
  int runs = 20, cold_runs = 3;
  std::string scene = std::string(GLINT_SOURCE_DIR) + "/scenes/bathroom.scene.json", glint;
  std::vector<std::string> extra;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--cold-runs" && i + 1 < argc) cold_runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--scene" && i + 1 < argc) scene = argv[++i];
    else if (a == "--") { for (++i; i < argc; ++i) extra.push_back(argv[i]); }
    else glint = fs::absolute(a).string();
  }
  if (glint.empty()) {
    fmt::print(stderr, "usage: bench_build [--runs N] [--cold-runs N] [--scene FILE] GLINT [-- BUILD ARGS]\n");
    return 2;
  }
  const fs::path dir = fs::temp_directory_path() / fmt::format("glint-bench-build-{}", getpid());
  const fs::path cache = dir / "cache", out = dir / "out";
  setenv("GLINT_CACHE_DIR", cache.c_str(), 1);
  std::vector<std::string> cmd = {glint, "build", scene, "-o", out.string(), "-q"};
  cmd.insert(cmd.end(), extra.begin(), extra.end());
  std::vector<double> cold, fresh, warm;
  for (int i = 0; i < cold_runs; ++i) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    cold.push_back(run_once(cmd));
  }
  for (int i = 0; i < std::max(1, runs / 4); ++i) {
    fs::remove_all(out);
    fresh.push_back(run_once(cmd));
  }
  for (int i = 0; i < runs; ++i) warm.push_back(run_once(cmd));
  fs::remove_all(dir);
  const double c = median(cold), f = median(fresh), w = median(warm);
  fmt::print("glint build {} (whole processes, medians)\n", fs::path(scene).filename().string());
  fmt::print("  cold (empty cache, no OUT)      {:>10}   ({} runs)\n", ms(c), cold.size());
  fmt::print("  fresh OUT, warm cache           {:>10}   ({} runs)  cold / this = {:.1f}x\n", ms(f), fresh.size(), c / f);
  fmt::print("  warm (up to date)               {:>10}   ({} runs)  cold / this = {:.1f}x\n", ms(w), warm.size(), c / w);
  return 0;
}
