// Baker figures (docs/performance.md), all ratios measured in one run on real
// maps from @pmndrs/assets: the fast method against cone at 256² faces and
// the full chain, its error against exact on a texel subset per level, 2
// threads against 1, and the peak heap of a whole bake (load → convert →
// filter → encode) against the output chain plus the decoded source.
//
//   build/bench/bench_bake [--size 256] [--subset 48] [--quality Q] [--method M --samples N --no-cone]
//                          [map.exr ...]
// GLINT_BENCH_WORST=L also lists the worst texels of level L.
#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glint/baker/baker.hpp"
#include "glint/baker/metrics.hpp"
#include "glint/baker/report.hpp"
#include "glint/base/thread_pool.hpp"
#include "glint/cubemap/ktx2.hpp"

namespace fs = std::filesystem;
using namespace glint;
using namespace glint::bake;

// Heap in use (glibc: every arena plus mmap'ed blocks), polled by a thread
// while a stage runs, so its peak is seen.
namespace {
size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}
class HeapPeak {
 public:
  HeapPeak() : base_(heap_in_use()), peak_(base_), thread_([this] {
    while (!stop_) {
      const size_t now = heap_in_use();
      if (now > peak_) peak_ = now;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }) {}
  // Peak above the heap in use when the measurement started.
  size_t stop() {
    stop_ = true;
    thread_.join();
    return std::max(peak_.load(), heap_in_use()) - base_;
  }

 private:
  size_t base_;
  std::atomic<size_t> peak_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};
}  // namespace

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class F>
double timed(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return seconds_since(t0);
}

struct Subset {
  std::vector<TexelRef> texels;
  std::vector<glm::dvec3> values;
};

// The exact reference is the slow part; it is cached per map, size and subset.
Subset reference(const fs::path& map, const cube::Level& level0, int levels, int per_level, double& seconds) {
  Subset ref;
  ref.texels = reference_subset(level0.size, levels, per_level, 1);
  const fs::path cache = fs::path(GLINT_SOURCE_DIR) / ".cache/bench" /
                         fmt::format("exact-{}-{}-{}.bin", map.stem().string(), level0.size, per_level);
  if (FILE* f = std::fopen(cache.c_str(), "rb")) {
    ref.values.resize(ref.texels.size());
    const size_t got = std::fread(ref.values.data(), sizeof(glm::dvec3), ref.values.size(), f);
    std::fclose(f);
    if (got == ref.values.size()) return seconds = 0, ref;
  }
  FilterOptions o;
  seconds = timed([&] { ref.values = exact_texels(level0, levels, ref.texels, o); });
  fs::create_directories(cache.parent_path());
  if (FILE* f = std::fopen(cache.c_str(), "wb")) {
    std::fwrite(ref.values.data(), sizeof(glm::dvec3), ref.values.size(), f);
    std::fclose(f);
  }
  return ref;
}

}  // namespace

int main(int argc, char** argv) {
  int size = 256, per_level = 48;
  double quality = 0;
  bool with_cone = true;
  Method candidate = Method::fast;
  int samples = 0;
  std::vector<fs::path> maps;
  for (int a = 1; a < argc; ++a) {
    const std::string s = argv[a];
    if (s == "--size" && a + 1 < argc) size = std::atoi(argv[++a]);
    else if (s == "--subset" && a + 1 < argc) per_level = std::atoi(argv[++a]);
    else if (s == "--quality" && a + 1 < argc) quality = std::atof(argv[++a]);
    else if (s == "--no-cone") with_cone = false;
    else if (s == "--method" && a + 1 < argc) candidate = *parse_method(argv[++a]);
    else if (s == "--samples" && a + 1 < argc) samples = std::atoi(argv[++a]);
    else maps.emplace_back(s);
  }
  if (maps.empty())
    for (const char* m : {"venice.exr", "studio.exr"}) maps.push_back(fs::path(GLINT_SOURCE_DIR) / ".cache/assets/decoded" / m);
  const int levels = cube::max_levels(size);
  fmt::print("bench_bake: {}² faces, {} levels, {} hardware threads\n", size, levels, default_thread_count());
  for (const fs::path& map : maps) {
    LatLong src;
    std::string error;
    if (!load_latlong(map, NegativeRule::clamp, src, error)) return fmt::print(stderr, "{}\n", error), 1;
    const cube::Level level0 = latlong_to_cube(src, size);
    double t_ref = 0;
    const Subset ref = reference(map, level0, levels, per_level, t_ref);
    fmt::print("\n{} ({}x{}): exact on {} texels took {:.1f} s{}\n", map.filename().string(), src.width, src.height,
               ref.texels.size(), t_ref, t_ref == 0 ? " (cached)" : "");
    auto run = [&](Method m, double q, int threads, cube::Chain* keep = nullptr) {
      FilterOptions fo;
      fo.method = m;
      fo.quality = q;
      fo.samples = samples;
      fo.threads = threads;
      cube::Chain c;
      const double t = timed([&] { c = filter_chain(level0, levels, fo).chain; });
      double worst = 0;
      std::string per;
      for (int l = 1; l < levels; ++l) {
        const double e = compare_texels(c, ref.texels, ref.values, l).rel_rmse;
        worst = std::max(worst, e);
        per += fmt::format(" {:.2f}", 100 * e);
      }
      fmt::print("  {:<10} {:<6} threads={} {:8.3f} s  worst level rel RMSE {:6.3f} %  per level %:{}\n", method_name(m),
                 quality_label(m, q, samples), threads, t, 100 * worst, per);
      if (std::getenv("GLINT_BENCH_WORST")) {
        std::vector<std::pair<double, size_t>> errs;
        for (size_t k = 0; k < ref.texels.size(); ++k) {
          const TexelRef& at = ref.texels[k];
          if (at.level != std::atoi(std::getenv("GLINT_BENCH_WORST"))) continue;
          const glm::dvec3 g(c.levels[size_t(at.level)].at(at.face, at.i, at.j));
          errs.push_back({glm::length(g - ref.values[k]), k});
        }
        std::sort(errs.rbegin(), errs.rend());
        for (size_t e = 0; e < std::min<size_t>(6, errs.size()); ++e) {
          const TexelRef& at = ref.texels[errs[e].second];
          fmt::print("    face {} ({}, {}): |err| {:.4g}, |ref| {:.4g}\n", at.face, at.i, at.j, errs[e].first,
                     glm::length(ref.values[errs[e].second]));
        }
      }
      if (keep) *keep = std::move(c);
      return t;
    };
    if (!with_cone) {
      run(candidate, quality, 2);
      continue;
    }
    const double t_cone = run(Method::cone, 0, 2);
    const double t_fast = run(Method::fast, quality, 2);
    const double t_fast1 = run(Method::fast, quality, 1);
    fmt::print("  fast is {:.1f}x faster than cone; 2 threads are {:.2f}x faster than 1\n", t_cone / t_fast,
               t_fast1 / t_fast);
  }
  // Peak heap of one bake of the first map with the default method: the
  // image library's decode on its own (OpenEXR's DWAB decoder has large
  // tables of its own), then conversion → filtering → encoding above the
  // decoded source, against 4× (KTX2 chain + decoded source).
  {
    LatLong src;
    std::string error;
    HeapPeak decode;
    load_latlong(maps[0], NegativeRule::clamp, src, error);
    const size_t decode_peak = decode.stop();
    const size_t source_bytes = src.pixels.size() * sizeof(glm::vec3);
    HeapPeak bake;
    cube::Level level0 = latlong_to_cube(src, size);
    src = LatLong{};
    cube::Chain chain = filter_chain(level0, levels, FilterOptions{}).chain;
    level0 = cube::Level{};
    cube::Ktx2Options k;
    k.format = cube::Ktx2Format::rgba16f;
    const std::string bytes = cube::encode_ktx2(chain, k);
    const size_t peak = bake.stop() + source_bytes;
    const double budget = double(bytes.size() + source_bytes);
    fmt::print("\npeak heap of a {}² bake of {}: {:.1f} MiB (convert, filter, encode, with the decoded source) = "
               "{:.2f}x (KTX2 chain {:.1f} MiB + decoded source {:.1f} MiB); the EXR decode alone peaked at {:.1f} "
               "MiB\n",
               size, maps[0].filename().string(), double(peak) / (1 << 20), double(peak) / budget,
               double(bytes.size()) / (1 << 20), double(source_bytes) / (1 << 20), double(decode_peak) / (1 << 20));
  }
  return 0;
}
