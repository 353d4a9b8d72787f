// The calibration and recovery benchmark (issue 7, paper Table I): 200 seeded runs of each
// experiment with recovery switched off (the calibration: the outcome table should resemble the
// paper's hardware runs) and with recovery on (the goal: at least 95 % completed), at the same
// fault rates. Prints both tables; counters carry the success shares.
//
//   build/bin/bench_planner                       # 200 runs each (long: about 15 s of CPU a run)
//   RAMPART_BENCH_RUNS=20 build/bin/bench_planner # a quick look
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "run_mission.hpp"

namespace {

int Runs() {
  const char* n = std::getenv("RAMPART_BENCH_RUNS");
  return n ? std::max(1, std::atoi(n)) : 200;
}

void Batch(benchmark::State& state, const char* scenario, bool recovery) {
  rampart::cli::RunSettings settings;
  settings.recovery = recovery;
  settings.print = false;
  settings.pictures = false;
  settings.threads = 1;
  const int runs = Runs();
  for (auto _ : state) {
    const rampart::cli::BatchTable t = rampart::cli::RunBatch(
        std::string(RAMPART_SOURCE_DIR) + "/data/scenarios/" + scenario, runs, 1, 2, settings);
    std::printf("\n%s (recovery %s)\n%s", scenario, recovery ? "on" : "off",
                rampart::cli::FormatBatchTable(t).c_str());
    const auto it = t.counts.find("success");
    state.counters["success_share"] = (it == t.counts.end() ? 0.0 : it->second) / runs;
  }
}

}  // namespace

BENCHMARK_CAPTURE(Batch, experiment2_no_recovery, "experiment2.yaml", false)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(Batch, experiment2_recovery, "experiment2.yaml", true)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(Batch, experiment1_no_recovery, "experiment1.yaml", false)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(Batch, experiment1_recovery, "experiment1.yaml", true)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
