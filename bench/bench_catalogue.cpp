// Catalogue scale (docs/performance.md, "Catalogue"): a generated library of
// N materials — variations of twelve shapes (lit or not, textured or not,
// reflective with each correction), so a few dozen unique variants between
// them — through whole `glint compile` processes in one run:
//   list   `--list --max-lights 16`: load, analyse and plan only
//   cold   a full compile into a fresh cache and OUT
//   warm   the same compile again, nothing changed (a no-op)
// Each is printed per material and, with a second glint, as a ratio of the
// two measured in the same run.
//
//   bench_catalogue [--materials N] [--runs R] GLINT [BASELINE_GLINT]
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "process_run.hpp"

namespace fs = std::filesystem;

namespace {

// Twelve shapes: the terms and reflection each material of a shape has.
constexpr const char* kShapes[] = {
    "diffuse { color: #c08040; intensity: {a}; }",
    "diffuse { color: #c08040; intensity: {a}; } specular { color: #ffffff; intensity: 0.5; power: 32; }",
    "diffuse { color: #c08040; intensity: {a}; } specular { color: #ffffff; intensity: 0.5; power: 32; model: blinn; }",
    "emissive { color: rgb({a}, 0.5, 0.2); }",
    "ambient { color: #202020; intensity: {a}; } diffuse { color: texture(\"albedo\"); intensity: 1; }",
    "reflect { reflectance: 1; gloss: 1; correction: box; }",
    "diffuse { color: #808080; intensity: {a}; } reflect { reflectance: 0.3; gloss: 0.8; correction: box; }",
    "diffuse { color: #808080; intensity: {a}; } reflect { reflectance: 0.3; gloss: 0.8; correction: sphere; }",
    "diffuse { color: #808080; intensity: {a}; } reflect { reflectance: 0.5; gloss: 1; correction: none; }",
    "diffuse { color: #808080; intensity: {a}; } reflect { reflectance: 0.2; gloss: 0.6; correction: depth; }",
    "specular { color: #ffffff; intensity: {a}; power: 64; } reflect { reflectance: 0.4; gloss: 0.9; correction: offset; }",
    "ambient { color: #101010; intensity: {a}; } emissive { color: #ff8000; }",
};

// N materials in files of 100, each a shape with its own constants.
std::vector<std::string> write_catalogue(const fs::path& dir, int n) {
  fs::create_directories(dir);
  std::vector<std::string> files;
  for (int f = 0; f * 100 < n; ++f) {
    const fs::path file = dir / fmt::format("part_{:03}.glint", f);
    std::ofstream out(file);
    for (int i = f * 100; i < std::min(n, f * 100 + 100); ++i) {
      std::string body = kShapes[size_t(i) % std::size(kShapes)];
      const std::string a = fmt::format("{:.3f}", 0.2 + 0.7 * double(i % 97) / 97.0);
      for (size_t at; (at = body.find("{a}")) != std::string::npos;) body.replace(at, 3, a);
      out << fmt::format("material product_{:05} {{ {} }}\n", i, body);
    }
    files.push_back(file.string());
  }
  return files;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Figures {
  double list = 0, cold = 0, warm = 0;
};

Figures measure(const std::string& glint, const std::vector<std::string>& files, const fs::path& work, int runs) {
  auto args = [&](std::vector<std::string> tail) {
    std::vector<std::string> a{glint, "compile"};
    a.insert(a.end(), files.begin(), files.end());
    a.insert(a.end(), tail.begin(), tail.end());
    return a;
  };
  using glint::bench::run_process;
  Figures f;
  std::vector<double> list, cold, warm;
  for (int r = 0; r < runs; ++r) {
    list.push_back(run_process(args({"--list", "--max-lights", "16", "-q"})).seconds);
    fs::remove_all(work);
    const std::vector<std::string> build = args({"-o", (work / "pkg").string(), "--cache", (work / "cache").string(),
                                                 "--max-lights", "16", "--targets", "spv", "-q"});
    cold.push_back(run_process(build).seconds);
    warm.push_back(run_process(build).seconds);
  }
  return {median(list), median(cold), median(warm)};
}

}  // namespace

int main(int argc, char** argv) {
  int materials = 10000, runs = 3;
  std::vector<std::string> glints;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--materials" && i + 1 < argc) materials = std::max(1, std::atoi(argv[++i]));
    else if (a == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else glints.push_back(fs::absolute(a).string());
  }
  if (glints.empty() || glints.size() > 2) {
    fmt::print(stderr, "usage: bench_catalogue [--materials N] [--runs R] GLINT [BASELINE_GLINT]\n");
    return 2;
  }
  const fs::path dir = fs::temp_directory_path() / fmt::format("glint-catalogue-{}", ::getpid());
  const std::vector<std::string> files = write_catalogue(dir / "materials", materials);
  fmt::print("{} materials in {} files, median of {} runs, --max-lights 16\n", materials, files.size(), runs);
  fmt::print("{:<10} {:>12} {:>12} {:>12}   per material: list, cold, warm\n", "glint", "list", "cold", "warm");
  std::vector<Figures> all;
  for (size_t g = 0; g < glints.size(); ++g) {
    const Figures f = measure(glints[g], files, dir / fmt::format("work{}", g), runs);
    all.push_back(f);
    const double n = double(materials);
    fmt::print("{:<10} {:>10.2f} s {:>10.2f} s {:>10.2f} s   {:.3f} ms, {:.3f} ms, {:.3f} ms\n",
               g == 0 ? "this" : "baseline", f.list, f.cold, f.warm, 1e3 * f.list / n, 1e3 * f.cold / n,
               1e3 * f.warm / n);
  }
  if (all.size() == 2)
    fmt::print("baseline / this: list {:.1f}x, cold {:.1f}x, warm {:.1f}x\n", all[1].list / all[0].list,
               all[1].cold / all[0].cold, all[1].warm / all[0].warm);
  std::error_code ec;
  fs::remove_all(dir, ec);
  return 0;
}
