// glint bake against cmft (docs/performance.md, "Against cmft"): per map,
// three whole processes run alternately in one run, their median wall time
// and peak RSS, and each output judged end to end (baker/end_to_end.hpp)
// against the source map:
//   glint texel   `glint bake MAP -o X.ktx2 --size S --threads T -q` (defaults)
//   glint linear  the same with `--layout linear --levels L`
//   cmft          a Phong radiance filter of our lobe: glossScale 10,
//                 glossBias 1, lighting model phong, mipCount L, face size S,
//                 excludeBase true, edge fixup none, T+1 CPU threads (T
//                 workers: cmft's main thread only waits), no OpenCL,
//                 --silent (as glint's -q).
// cmft reads no EXR: the bench gives it a lossless RGBA32F KTX1 copy of the
// map (negatives clamped as glint clamps them), written before the timed runs.
// cmft level ℓ holds gloss 1 − ℓ/(L − 1) with n = 2^(10·g + 1): glint's
// linear layout, so its output is judged with that layout. Its lat-long
// mapping is glint's mirrored in z, so our direction (x, y, z) is looked up
// in its cube at (x, y, −z); the bench prints the evidence (level 0 of each
// against the other, mirrored and not).
//
//   build/bench/bench_cmft --cmft /path/to/cmftRelease [--glint build/tools/glint/glint]
//       [--size 256] [--levels log2(size)+1] [--threads 2] [--repeat 5] [--lookups 1500]
//       [--work DIR] MAP.exr ...
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glint/baker/end_to_end.hpp"
#include "glint/baker/source.hpp"
#include "glint/cubemap/ktx2.hpp"
#include "ktx1.hpp"
#include "process_run.hpp"

using namespace glint;
using namespace glint::bake;
namespace fs = std::filesystem;

namespace {

struct Args {
  std::string cmft, glint = GLINT_EXECUTABLE;
  int size = 256, levels = 0, threads = 2, repeat = 5;
  size_t lookups = 1500;
  fs::path work = fs::temp_directory_path() / "glint_bench_cmft";
  std::vector<std::string> maps;
};

enum Tool { glint_texel, glint_linear, cmft, kTools };
const char* const kToolNames[kTools] = {"glint texel", "glint linear", "cmft"};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<std::string> command(const Args& a, Tool t, const fs::path& map, const fs::path& ktx1_map,
                                 const fs::path& out) {
  const std::string s = std::to_string(a.size), l = std::to_string(a.levels), th = std::to_string(a.threads);
  switch (t) {
    case glint_texel:
      return {a.glint, "bake", map.string(), "-o", out.string(), "--size", s, "--threads", th, "-q"};
    case glint_linear:
      return {a.glint, "bake", map.string(), "-o", out.string(), "--size", s, "--threads", th, "-q",
              "--layout", "linear", "--levels", l};
    default:  // cmft appends ".ktx" to --output0
      return {a.cmft, "--input", ktx1_map.string(), "--filter", "radiance", "--srcFaceSize", s, "--dstFaceSize", s,
              "--excludeBase", "true", "--mipCount", l, "--glossScale", "10", "--glossBias", "1",
              "--lightingModel", "phong", "--edgeFixup", "none", "--numCpuProcessingThreads",
              std::to_string(a.threads + 1), "--useOpenCL", "false", "--generateMipChain", "false",
              "--inputGammaNumerator", "1.0", "--inputGammaDenominator", "1.0", "--outputGammaNumerator", "1.0",
              "--outputGammaDenominator", "1.0", "--outputNum", "1", "--output0",
              (out.parent_path() / out.stem()).string(), "--output0params", "ktx,rgba32f,cubemap", "--silent"};
  }
}

// RMS of |a(dir) − b(±dir)| over the texel centres of a's level `level`,
// relative to RMS |a|: how close b is to a there with and without b mirrored
// in z (b sampled bilinearly in the same level).
double level_difference(const cube::Chain& a, const cube::Chain& b, int level, bool mirror_z) {
  const cube::Level& la = a.levels[size_t(level)];
  const cube::Level& lb = b.levels[size_t(level)];
  double d2 = 0, r2 = 0;
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < la.size; ++j)
      for (int i = 0; i < la.size; ++i) {
        glm::dvec3 dir = cube::texel_direction(f, la.size, i, j);
        const glm::dvec3 ref = glm::dvec3(glm::vec3(la.at(f, i, j)));
        if (mirror_z) dir.z = -dir.z;
        const glm::dvec3 got = glm::dvec3(cube::sample_bilinear(lb, dir));
        d2 += glm::dot(got - ref, got - ref);
        r2 += glm::dot(ref, ref);
      }
  return std::sqrt(d2 / std::max(r2, 1e-300));
}

std::vector<Lookup> mirrored_z(std::vector<Lookup> lookups) {
  for (Lookup& k : lookups) k.direction.z = -k.direction.z;
  return lookups;
}

// A glint KTX2 and the layout its glint.level_exponents records.
bool read_glint(const fs::path& path, cube::Chain& chain, Layout& layout, std::string& error) {
  std::map<std::string, std::string> kv;
  if (!cube::read_ktx2(path, chain, kv, error)) return false;
  const auto it = kv.find("glint.level_exponents");
  if (it == kv.end() || !parse_exponents(it->second, layout.exponents)) {
    error = fmt::format("{}: no glint.level_exponents", path.string());
    return false;
  }
  layout.kind = kv["glint.layout"] == "linear" ? LayoutKind::linear : LayoutKind::texel;
  layout.lod = chain.gloss_lod();
  return true;
}

// Each tool's chain and its layout's floor, per set and band.
using Judged = EndToEnd;

// Per set and gloss band, each tool's rel RMSE and its layout's floor.
void print_errors(const Judged* j) {
  fmt::print("    {:<12} {:>17} {:>17} {:>17}\n", "band", kToolNames[0], kToolNames[1], kToolNames[2]);
  for (const bool u : {true, false}) {
    fmt::print("    {}:\n", u ? "uniform" : "near-peak");
    for (size_t b = 0; b < kGlossBands; ++b) {
      fmt::print("    [{:.2f},{:.2f})  ", kGlossBandEdges[b], kGlossBandEdges[b + 1]);
      for (int t = 0; t < kTools; ++t)
        fmt::print(" {:7.4f} ({:7.4f})", (u ? j[t].uniform : j[t].near_peak)[b].rel_rmse,
                   (u ? j[t].floor_uniform : j[t].floor_near_peak)[b].rel_rmse);
      fmt::print("\n");
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    auto next = [&] { return std::string(i + 1 < argc ? argv[++i] : ""); };
    if (!std::strcmp(argv[i], "--cmft")) a.cmft = next();
    else if (!std::strcmp(argv[i], "--glint")) a.glint = next();
    else if (!std::strcmp(argv[i], "--size")) a.size = std::atoi(next().c_str());
    else if (!std::strcmp(argv[i], "--levels")) a.levels = std::atoi(next().c_str());
    else if (!std::strcmp(argv[i], "--threads")) a.threads = std::atoi(next().c_str());
    else if (!std::strcmp(argv[i], "--repeat")) a.repeat = std::atoi(next().c_str());
    else if (!std::strcmp(argv[i], "--lookups")) a.lookups = size_t(std::atol(next().c_str()));
    else if (!std::strcmp(argv[i], "--work")) a.work = next();
    else a.maps.emplace_back(argv[i]);
  }
  if (a.cmft.empty() || a.maps.empty() || a.size < 2 || a.repeat < 1) {
    fmt::print(stderr, "usage: bench_cmft --cmft CMFT [--glint GLINT] [--size 256] [--levels L] [--threads 2] "
                       "[--repeat 5] [--lookups 1500] [--work DIR] MAP.exr ...\n");
    return 2;
  }
  if (a.levels <= 0) a.levels = cube::max_levels(a.size);
  fs::create_directories(a.work);
  const Layout linear = linear_layout(a.levels, GlossMapping{});
  fmt::print("{}², {} levels, {} threads, {} repeats (the three run alternately, the first rotating each repeat, after one untimed run of each), "
             "{} lookups per direction set\n",
             a.size, a.levels, a.threads, a.repeat, a.lookups);
  for (Tool t : {glint_texel, glint_linear, cmft}) {
    std::string c;
    for (const auto& w : command(a, t, "MAP.exr", "MAP.ktx", t == cmft ? "OUT.ktx" : "OUT.ktx2"))
      c += (c.empty() ? "" : " ") + w;
    fmt::print("  {:<12} {}\n", kToolNames[t], c);
  }

  // Every KTX1 copy is written by a child process, and every map is decoded
  // here only after the timed runs: a spawned child's peak RSS (wait4) counts
  // the memory it starts on, this process's, so this process stays small
  // until then. Its own peak so far is printed as the floor of the RSS column.
  const auto path_of = [&](const std::string& map, const char* suffix) {
    return a.work / (fs::path(map).stem().string() + suffix);
  };
  for (const std::string& map : a.maps) {
    const pid_t pid = fork();
    if (pid == 0) {
      LatLong src;
      std::string error;
      const bool ok = load_latlong(map, NegativeRule::clamp, src, error) &&
                      bench::write_ktx1_rgba32f(path_of(map, "_latlong.ktx"), src, error);
      if (!ok) fmt::print(stderr, "{}\n", error);
      std::fflush(stderr);
      _exit(ok ? 0 : 1);
    }
    int status = 0;
    if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return 1;
  }
  rusage self{};
  getrusage(RUSAGE_SELF, &self);
  fmt::print("this process's peak RSS before the timed runs (the floor of the RSS figures): {:.1f} MiB\n",
             double(self.ru_maxrss) / 1024.0);

  struct Summary {
    std::string map;
    double seconds[kTools], rss_mib[kTools];
  };
  std::vector<Summary> summaries;
  const auto outputs_of = [&](const std::string& map) {
    return std::array<fs::path, kTools>{path_of(map, "_texel.ktx2"), path_of(map, "_linear.ktx2"),
                                        path_of(map, "_cmft.ktx")};
  };
  for (const std::string& map : a.maps) {
    const auto outs = outputs_of(map);
    std::vector<double> secs[kTools], rss[kTools];
    // One untimed run of each first: the map's first process otherwise
    // pays for a cold page cache (its input, glint's image module), which
    // made the first map of a run 20 % slower than the same map later.
    for (int k = 0; k < kTools; ++k)
      bench::run_process(command(a, Tool(k), map, path_of(map, "_latlong.ktx"), outs[Tool(k)]));
    for (int r = 0; r < a.repeat; ++r)
      for (int k = 0; k < kTools; ++k) {
        const Tool t = Tool((r + k) % kTools);
        const bench::ProcessRun run = bench::run_process(command(a, t, map, path_of(map, "_latlong.ktx"), outs[t]));
        secs[t].push_back(run.seconds);
        rss[t].push_back(double(run.max_rss_kb) / 1024.0);
      }
    Summary s{map, {}, {}};
    fmt::print("\n{}: median of {} (min) wall s, median peak RSS MiB\n", map, a.repeat);
    for (int t = 0; t < kTools; ++t) {
      s.seconds[t] = median(secs[t]);
      s.rss_mib[t] = median(rss[t]);
      fmt::print("  {:<12} {:8.3f} ({:.3f}) s  {:8.1f} MiB\n", kToolNames[t], s.seconds[t],
                 *std::min_element(secs[t].begin(), secs[t].end()), s.rss_mib[t]);
    }
    for (int t : {glint_texel, glint_linear})
      fmt::print("  cmft / {:<12} time {:5.2f}x  RSS {:5.2f}x\n", kToolNames[t], s.seconds[cmft] / s.seconds[t],
                 s.rss_mib[cmft] / s.rss_mib[t]);
    summaries.push_back(s);
  }

  std::vector<std::array<Judged, kTools>> judged;
  for (const std::string& map : a.maps) {
    LatLong src;
    std::string error;
    if (!load_latlong(map, NegativeRule::clamp, src, error)) {
      fmt::print(stderr, "{}\n", error);
      return 1;
    }
    const auto outs = outputs_of(map);
    fmt::print("\n{} ({}x{}), the outputs of the last runs:\n", map, src.width, src.height);
    cube::Chain chains[kTools];
    Layout layouts[kTools] = {{}, linear, linear};
    for (int t : {glint_texel, glint_linear})
      if (!read_glint(outs[t], chains[t], layouts[t], error)) {
        fmt::print(stderr, "{}\n", error);
        return 1;
      }
    if (!bench::read_ktx1_cube(outs[cmft], chains[cmft], error)) {
      fmt::print(stderr, "{}\n", error);
      return 1;
    }
    if (chains[glint_linear].level_count() != a.levels || chains[cmft].level_count() != a.levels) {
      fmt::print(stderr, "{}: expected {} levels, glint linear has {}, cmft {}\n", map, a.levels,
                 chains[glint_linear].level_count(), chains[cmft].level_count());
      return 1;
    }
    // Level 0 is half a texel off (cmft converts at texel corners); a middle
    // level's lobes are many texels wide, so there only the mapping shows.
    const int mid = a.levels / 2;
    fmt::print("  mirror check, cmft against glint linear (rel RMS difference), cmft looked up at (x, y, -z) | "
               "(x, y, z): level 0 {:.4f} | {:.4f}, level {} {:.4f} | {:.4f}\n",
               level_difference(chains[glint_linear], chains[cmft], 0, true),
               level_difference(chains[glint_linear], chains[cmft], 0, false), mid,
               level_difference(chains[glint_linear], chains[cmft], mid, true),
               level_difference(chains[glint_linear], chains[cmft], mid, false));

    FilterOptions o;
    o.threads = a.threads;
    const LookupTruth truth = lookup_truth(src, make_lookups(src, a.lookups, 1), o);
    Judged j[kTools];
    for (int t : {glint_texel, glint_linear}) {
      FilterOptions fo = o;
      fo.layout = layouts[t];
      const LayoutFloor floor = layout_floor(src, truth, a.size, fo);
      j[t] = judge_against(chains[t], truth, floor);
      if (t != glint_linear) continue;
      // cmft has the linear layout, so the same floor; its cube is ours
      // mirrored in z, so its lookups are too.
      j[cmft] = j[t];
      j[cmft].uniform = judge_chain(chains[cmft], mirrored_z(truth.lookups.uniform), truth.uniform, linear);
      j[cmft].near_peak = judge_chain(chains[cmft], mirrored_z(truth.lookups.near_peak), truth.near_peak, linear);
      // Texel by texel against the exact chain of the linear layout: which
      // levels hold the lobe they should (cmft's texel centres map onto the
      // exact chain's under the mirror, so these are texel differences).
      for (int u : {glint_linear, cmft}) {
        fmt::print("  {:<12} per level, rel RMS difference of its texels from the exact chain's:", kToolNames[u]);
        for (int l = 0; l < a.levels; ++l)
          fmt::print(" {:.4f}", level_difference(floor.chain, chains[u], l, u == cmft));
        fmt::print("\n");
      }
    }

    fmt::print("  end-to-end rel RMSE, result (floor of its layout); glint texel has {} levels\n",
               layouts[glint_texel].levels());
    print_errors(j);
    judged.push_back({j[0], j[1], j[2]});
  }

  fmt::print("\nsummary, {}², {} levels, {} threads: median wall s and cmft/glint ratios (same run)\n", a.size,
             a.levels, a.threads);
  fmt::print("  {:<28} {:>8} {:>8} {:>8}   {:>11} {:>12}   {:>10} {:>11}\n", "map", "texel", "linear", "cmft",
             "time/texel", "time/linear", "RSS/texel", "RSS/linear");
  double log_ratio[4] = {};
  for (const Summary& s : summaries) {
    const double r[4] = {s.seconds[cmft] / s.seconds[glint_texel], s.seconds[cmft] / s.seconds[glint_linear],
                         s.rss_mib[cmft] / s.rss_mib[glint_texel], s.rss_mib[cmft] / s.rss_mib[glint_linear]};
    for (int k = 0; k < 4; ++k) log_ratio[k] += std::log(r[k]);
    fmt::print("  {:<28} {:8.3f} {:8.3f} {:8.3f}   {:10.2f}x {:11.2f}x   {:9.2f}x {:10.2f}x\n",
               fs::path(s.map).filename().string(), s.seconds[glint_texel], s.seconds[glint_linear], s.seconds[cmft],
               r[0], r[1], r[2], r[3]);
  }
  const double n = double(summaries.size());
  fmt::print("  {:<28} {:>8} {:>8} {:>8}   {:10.2f}x {:11.2f}x   {:9.2f}x {:10.2f}x\n", "geometric mean", "", "", "",
             std::exp(log_ratio[0] / n), std::exp(log_ratio[1] / n), std::exp(log_ratio[2] / n),
             std::exp(log_ratio[3] / n));

  // Each band's rel RMSE on the worst map for that tool and band (the issue
  // asks for the worst map, not the mean), and per map whether glint's
  // default is no worse than cmft in every band.
  Judged worst[kTools];
  auto take_max = [](BandErrors& into, const BandErrors& e) {
    for (size_t b = 0; b < kGlossBands; ++b) into[b].rel_rmse = std::max(into[b].rel_rmse, e[b].rel_rmse);
  };
  for (size_t m = 0; m < judged.size(); ++m) {
    int worse = 0;
    for (int t = 0; t < kTools; ++t) {
      take_max(worst[t].uniform, judged[m][t].uniform);
      take_max(worst[t].near_peak, judged[m][t].near_peak);
      take_max(worst[t].floor_uniform, judged[m][t].floor_uniform);
      take_max(worst[t].floor_near_peak, judged[m][t].floor_near_peak);
    }
    for (size_t b = 0; b < kGlossBands; ++b)
      worse += int(judged[m][glint_texel].uniform[b].rel_rmse > judged[m][cmft].uniform[b].rel_rmse) +
               int(judged[m][glint_texel].near_peak[b].rel_rmse > judged[m][cmft].near_peak[b].rel_rmse);
    fmt::print("{}: glint texel worse than cmft in {} of {} band×set cells\n", fs::path(summaries[m].map).filename().string(),
               worse, 2 * kGlossBands);
  }
  fmt::print("\nend-to-end rel RMSE, the worst of the {} maps per band, result (floor of its layout)\n", judged.size());
  print_errors(worst);
  return 0;
}
