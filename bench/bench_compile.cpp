// Compile throughput of the sample library (docs/performance.md):
//   cold in-process (1 and 2 threads), the same work as a CLI process chain
//   per variant, and a warm-cache rebuild. After the run, every time is
//   printed as a ratio against the cold 1-thread baseline of the same run.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "ratio_reporter.hpp"

#include "glint/compiler/emit_glsl.hpp"
#include "glint/compiler/loader.hpp"
#include "glint/compiler/sema.hpp"
#include "glint/compiler/variant_compiler.hpp"

namespace fs = std::filesystem;
using namespace glint;

namespace {

const Plan& sample_plan() {
  static Library lib;
  static Plan plan = [] {
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(fs::path(GLINT_SOURCE_DIR) / "materials"))
      if (e.path().extension() == ".glint") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    DiagnosticSink sink;
    LoadOptions load;
    lib = analyze(load_sources(files, load, sink), sink);
    if (sink.has_errors()) std::abort();
    Plan p = plan_variants(lib.buildable(), {});
    // glslang builds its built-in symbol tables on first use per stage;
    // pay that once here, outside every timed loop.
    BuildStats warmup_stats;
    std::string log;
    compile_variant(p.variants.front(), CompileOptions{}, warmup_stats, log);
    return p;
  }();
  return plan;
}

void set_rate(benchmark::State& state, size_t variants_per_iteration) {
  state.counters["variants_per_s"] =
      benchmark::Counter(double(variants_per_iteration), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ColdInProcess(benchmark::State& state) {
  const Plan& plan = sample_plan();
  BuildOptions opts;  // no cache
  opts.threads = int(state.range(0));
  for (auto _ : state) {
    DiagnosticSink sink;
    BuildStats stats;
    auto out = build_variants(plan, opts, stats, sink);
    benchmark::DoNotOptimize(out.data());
  }
  set_rate(state, plan.variants.size());
}
BENCHMARK(BM_ColdInProcess)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_WarmCache(benchmark::State& state) {
  const Plan& plan = sample_plan();
  fs::path dir = fs::temp_directory_path() / "glint-bench-cache";
  fs::remove_all(dir);
  BuildOptions opts;
  opts.cache = dir;
  opts.threads = 1;
  {
    DiagnosticSink sink;
    BuildStats stats;
    build_variants(plan, opts, stats, sink);
  }
  for (auto _ : state) {
    DiagnosticSink sink;
    BuildStats stats;
    auto out = build_variants(plan, opts, stats, sink);
    if (stats.glslang_runs != 0) state.SkipWithError("warm build ran glslang");
    benchmark::DoNotOptimize(out.data());
  }
  set_rate(state, plan.variants.size());
  fs::remove_all(dir);
}
BENCHMARK(BM_WarmCache)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

// The pipeline a user would script without glint: one process chain per
// variant and stage (glslangValidator, spirv-val, spirv-opt, then spirv-cross
// for each of the five cross targets). Runs a fixed subset of the variants.
void BM_CliPipeline(benchmark::State& state) {
  const Plan& plan = sample_plan();
  const size_t n = std::min<size_t>(8, plan.variants.size());
  fs::path dir = fs::temp_directory_path() / "glint-bench-cli";
  fs::create_directories(dir);
  for (auto _ : state) {
    for (size_t i = 0; i < n; ++i) {
      GlslSource src = emit_glsl(plan.variants[i].features);
      for (auto [stage, text] : {std::pair{"vert", &src.vertex}, std::pair{"frag", &src.fragment}}) {
        fs::path base = dir / fmt::format("v{}.{}", i, stage);
        std::ofstream(base.string() + ".glsl") << *text;
        std::string b = base.string();
        std::string cmd = fmt::format(
            "glslangValidator -V -S {s} {b}.glsl -o {b}.spv >/dev/null && spirv-val {b}.spv && "
            "spirv-opt -O {b}.spv -o {b}.o.spv && "
            "spirv-cross {b}.o.spv --version 330 --no-es --output {b}.330 && "
            "spirv-cross {b}.o.spv --version 300 --es --output {b}.300 && "
            "spirv-cross {b}.o.spv --hlsl --shader-model 50 --output {b}.h50 && "
            "spirv-cross {b}.o.spv --hlsl --shader-model 60 --output {b}.h60 && "
            "spirv-cross {b}.o.spv --msl --msl-version 20100 --output {b}.msl",
            fmt::arg("s", stage), fmt::arg("b", b));
        if (std::system(cmd.c_str()) != 0) state.SkipWithError("CLI pipeline failed");
      }
    }
  }
  set_rate(state, n);
  fs::remove_all(dir);
}
BENCHMARK(BM_CliPipeline)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);


}  // namespace

int main(int argc, char** argv) {
  // Variants/s, relative to cold in-process with 1 thread.
  return glint::bench::run_with_ratios(argc, argv, {"variants_per_s", "BM_ColdInProcess/1", "variants/s"});
}
