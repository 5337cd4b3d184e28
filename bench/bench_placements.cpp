// Placements: `glint build` of the composed bathroom's room with N products
// placed in it (taps, basins and cabinets in turn, on a grid over the floor),
// for N = 1, 10, 100, as fresh processes (posix_spawn + wait4), cold (empty
// cache, no OUT) and warm (up to date). Prints the medians, peak RSS and the
// ratios to N = 1 measured in the same run, and the draws and files the
// build read (each product file once, however often it is placed).
//
//   bench_placements [--runs N] [--counts 1,10,100] GLINT [-- EXTRA BUILD ARGS]
#include <algorithm>
#include <cmath>
#include <map>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "process_run.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kScenes = fs::path(GLINT_SOURCE_DIR) / "scenes";

std::string material(const std::string& rel) { return (kScenes / rel).lexically_normal().string(); }

// The room with `n` products on a grid over its floor, one probe, one view.
json scene_with(int n) {
  json files = {{"room", (kScenes / "composed/room.glb").string()},
                {"basin", {{"file", (kScenes / "composed/basin.glb").string()}}},
                {"tap", {{"file", (kScenes / "composed/tap.gltf").string()}, {"units", "mm"}}},
                {"cabinet",
                 {{"file", (kScenes / "composed/cabinet.glb").string()},
                  {"units", "cm"},
                  {"materials",
                   {{"lacquer", material("../materials/furniture.glint:lacquer")},
                    {"oak", material("../materials/furniture.glint:oiled_wood")},
                    {"handle", material("../materials/metals.glint:chrome")}}}}}};
  json placements = json::array({{{"name", "room"}, {"file", "room"}}});
  const char* kinds[] = {"tap", "basin", "cabinet"};
  const int side = int(std::ceil(std::sqrt(double(n))));
  for (int i = 0; i < n; ++i) {
    const double x = -1.2 + 2.4 * (i % side + 0.5) / side, z = -1.8 + 3.2 * (i / side + 0.5) / side;
    const std::string kind = kinds[i % 3];
    json p = {{"name", fmt::format("{}_{}", kind, i)}, {"file", kind}, {"translation", {x, 0.0, z}},
              {"scale", kind == "tap" ? 1.0 : 0.2}};
    placements.push_back(p);
  }
  json materials;
  for (const auto& [k, v] : std::map<std::string, std::string>{
           {"tile", "ceramics.glint:glazed_tile"}, {"plaster", "walls.glint:painted_plaster"},
           {"mirror", "metals.glint:mirror"}, {"chrome", "metals.glint:chrome"},
           {"steel", "metals.glint:brushed_steel"}, {"enamel", "ceramics.glint:enamel"},
           {"ceramic", "ceramics.glint:matte_ceramic"}, {"lamp", "lighting.glint:lamp"}})
    materials[k] = material("../materials/" + v);
  return {{"glint_scene", 1},
          {"asset_root", kScenes.string()},
          {"files", files},
          {"placements", placements},
          {"materials", materials},
          {"textures",
           {{"tile_albedo", {{"file", (kScenes / "tile_albedo.png").string()}, {"color_space", "srgb"}}},
            {"steel_brush", {{"file", (kScenes / "steel_brush.png").string()}, {"color_space", "srgb"}}}}},
          {"lights", json::array({{{"name", "top"}, {"position", {0, 2.2, 0}}, {"diffuse", {0.6, 0.6, 0.6}}}})},
          {"probes", json::array({{{"name", "room"}, {"center", {0, 1.3, 0}},
                                   {"box", {{"min", {-1.5, 0, -2}}, {"max", {1.5, 2.6, 2}}}}}})},
          {"views", json::array({{{"name", "room"}, {"eye", {0, 2.3, 1.9}}, {"target", {0, 0.3, -0.5}},
                                  {"fov", 70}, {"size", {240, 160}}}})},
          {"policy", {{"max_lights", 1}, {"precision", "full"}}}};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

struct Row {
  int n = 0;
  double cold = 0, warm = 0;
  long cold_rss = 0, warm_rss = 0;
  size_t draws = 0, geometry_files = 0;
};

}  // namespace

int main(int argc, char** argv) {
  int runs = 3;
  std::vector<int> counts = {1, 10, 100};
  std::string glint;
  std::vector<std::string> extra;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--counts" && i + 1 < argc) {
      counts.clear();
      std::stringstream ss(argv[++i]);
      for (std::string c; std::getline(ss, c, ',');) counts.push_back(std::max(1, std::atoi(c.c_str())));
    } else if (a == "--") { for (++i; i < argc; ++i) extra.push_back(argv[i]); }
    else glint = fs::absolute(a).string();
  }
  if (glint.empty()) {
    fmt::print(stderr, "usage: bench_placements [--runs N] [--counts 1,10,100] GLINT [-- BUILD ARGS]\n");
    return 2;
  }
  const fs::path dir = fs::temp_directory_path() / fmt::format("glint-bench-placements-{}", getpid());
  std::vector<Row> rows;
  for (int n : counts) {
    Row row;
    row.n = n;
    const fs::path scene = dir / fmt::format("n{}.scene.json", n), cache = dir / "cache", out = dir / "out";
    std::vector<std::string> cmd = {glint, "build", scene.string(), "-o", out.string(), "-q"};
    cmd.insert(cmd.end(), extra.begin(), extra.end());
    std::vector<double> cold, warm;
    for (int r = 0; r < runs; ++r) {
      fs::remove_all(dir);
      fs::create_directories(dir);
      std::ofstream(scene) << scene_with(n).dump(1);
      setenv("GLINT_CACHE_DIR", cache.c_str(), 1);
      const auto c = glint::bench::run_process(cmd);
      cold.push_back(c.seconds);
      row.cold_rss = std::max(row.cold_rss, c.max_rss_kb);
      const auto w = glint::bench::run_process(cmd);
      warm.push_back(w.seconds);
      row.warm_rss = std::max(row.warm_rss, w.max_rss_kb);
    }
    std::ifstream rf(out / "report.json");
    const json report = json::parse(rf);
    row.draws = report["draws"].size();
    for (const auto& f : report["inputs"]["files"])
      row.geometry_files += f.get<std::string>().find("composed/") != std::string::npos;
    row.cold = median(cold);
    row.warm = median(warm);
    rows.push_back(row);
  }
  fs::remove_all(dir);
  fmt::print("glint build: the composed room with N products (whole processes, medians of {} runs)\n", runs);
  fmt::print("{:>5} {:>6} {:>6} {:>10} {:>8} {:>11} {:>10} {:>8} {:>11}\n", "N", "draws", "files", "cold", "x N=1",
             "cold RSS", "warm", "x N=1", "warm RSS");
  const Row& base = rows.front();
  for (const Row& r : rows)
    fmt::print("{:>5} {:>6} {:>6} {:>8.0f}ms {:>7.2f}x {:>8.1f}MiB {:>8.1f}ms {:>7.2f}x {:>8.1f}MiB\n", r.n, r.draws,
               r.geometry_files, r.cold * 1e3, r.cold / base.cold, r.cold_rss / 1024.0, r.warm * 1e3,
               r.warm / base.warm, r.warm_rss / 1024.0);
  return 0;
}
