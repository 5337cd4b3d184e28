// Benchmarks record their figures as ratios to a baseline measured in the
// same run (docs/performance.md: these machines are shared and noisy). This
// console reporter keeps one value per benchmark, "NAME" or "NAME/ARGS" (the
// median under --benchmark_repetitions), and ends with every value against
// the baseline's; `epilogue` may print more from the same values.
#pragma once

#include <benchmark/benchmark.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace glint::bench {

struct RatioSpec {
  std::string counter;   // a user counter's name; empty: the adjusted real time
  std::string baseline;  // the benchmark every value is divided by
  std::string unit;      // printed after each value
  std::function<void(const std::map<std::string, double>&)> epilogue = {};
};

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  explicit RatioReporter(RatioSpec spec) : spec_(std::move(spec)) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      if (r.error_occurred || (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median")) continue;
      const std::string name = r.run_name.function_name + (r.run_name.args.empty() ? "" : "/" + r.run_name.args);
      if (spec_.counter.empty()) {
        values_[name] = r.GetAdjustedRealTime();
      } else if (auto it = r.counters.find(spec_.counter); it != r.counters.end()) {
        values_[name] = it->second.value;
      }
    }
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    if (spec_.epilogue) spec_.epilogue(values_);
    auto base = values_.find(spec_.baseline);
    if (base == values_.end() || base->second == 0.0) return;
    fmt::print("\n{}, relative to {} ({:.4g} {}):\n", spec_.counter.empty() ? "time" : spec_.counter, spec_.baseline,
               base->second, spec_.unit);
    for (const auto& [name, v] : values_)
      fmt::print("  {:<40} {:>12.4g} {:<10} {:>8.2f}x\n", name, v, spec_.unit, v / base->second);
  }

 private:
  RatioSpec spec_;
  std::map<std::string, double> values_;
};

// main() of a benchmark executable with a RatioReporter.
inline int run_with_ratios(int argc, char** argv, RatioSpec spec) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter(std::move(spec));
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}

}  // namespace glint::bench
