// Simulator and perception: rendering, fusion, tag detection, and a whole paper experiment
// (Experiment II, §V-B) against real time. docs/PERFORMANCE.md, ## Simulation.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <optional>

#include "rampart/map/elevation_map.hpp"
#include "rampart/perception/color_blobs.hpp"
#include "rampart/perception/elevation_fusion.hpp"
#include "rampart/perception/tag_detector.hpp"
#include "rampart/sim/scenario.hpp"
#include "rampart/sim/simulator.hpp"
#include "sim/experiment_two.hpp"

namespace rampart {
namespace {

sim::Scenario Load(const char* name) {
  return sim::LoadScenario(std::string(RAMPART_SOURCE_DIR) + "/data/scenarios/" + name);
}

void BM_RenderFront(benchmark::State& state) {
  sim::Scenario s = Load("experiment1.yaml");
  s.sensors.front.width = static_cast<int>(state.range(0));
  s.sensors.front.height = s.sensors.front.width * 3 / 4;
  sim::Simulator sim(s);
  for (auto _ : state) benchmark::DoNotOptimize(sim.CaptureFront());
  state.counters["rays/s"] =
      benchmark::Counter(double(s.sensors.front.width) * s.sensors.front.height,
                         benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RenderFront)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);

void BM_RenderDown(benchmark::State& state) {
  sim::Simulator sim(Load("experiment2.yaml"));
  for (auto _ : state) benchmark::DoNotOptimize(sim.CaptureDown());
}
BENCHMARK(BM_RenderDown)->Unit(benchmark::kMillisecond);

void BM_FuseFrame(benchmark::State& state) {
  sim::Simulator sim(Load("experiment1.yaml"));
  const planner::RgbdFrame frame = sim.CaptureFront();
  map::ElevationMap m = map::ElevationMap::Covering({-2.4, -3}, {3.6, 3}, 0.02);
  perception::ElevationFusion fusion(&m);
  for (auto _ : state) benchmark::DoNotOptimize(fusion.Fuse(frame));
}
BENCHMARK(BM_FuseFrame)->Unit(benchmark::kMillisecond);

// The baseline for rendering + fusing: fusion alone is above; this is both, per frame.
void BM_RenderAndFuseFrame(benchmark::State& state) {
  sim::Simulator sim(Load("experiment1.yaml"));
  map::ElevationMap m = map::ElevationMap::Covering({-2.4, -3}, {3.6, 3}, 0.02);
  perception::ElevationFusion fusion(&m);
  for (auto _ : state) benchmark::DoNotOptimize(fusion.Fuse(sim.CaptureFront()));
}
BENCHMARK(BM_RenderAndFuseFrame)->Unit(benchmark::kMillisecond);

void BM_DetectTags(benchmark::State& state) {
  sim::Simulator sim(Load("experiment2.yaml"));
  const planner::DownFrame frame = sim.CaptureDown();
  const perception::TagDetector detector;
  for (auto _ : state) benchmark::DoNotOptimize(detector.Detect(frame));
}
BENCHMARK(BM_DetectTags)->Unit(benchmark::kMillisecond);

void BM_DetectBlobs(benchmark::State& state) {
  sim::Simulator sim(Load("experiment1.yaml"));
  const planner::RgbdFrame frame = sim.CaptureFront();
  for (auto _ : state)
    benchmark::DoNotOptimize(perception::DetectBlobs(frame, {perception::PinkClass()}));
}
BENCHMARK(BM_DetectBlobs)->Unit(benchmark::kMillisecond);

void BM_ExperimentTwo(benchmark::State& state) {
  const sim::Scenario s = Load("experiment2.yaml");
  const bool localise = state.range(0) != 0;
  double sim_s = 0, wall_s = 0, cpu_s = 0;
  int succeeded = 0, runs = 0, frames = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    sim::Simulator sim(s, 1000 + runs);
    sim.set_localisation(localise);
    map::ElevationMap m = map::ElevationMap::Covering({-2, -2}, {2.5, 2}, 0.02);
    perception::ElevationFusion fusion(&m);
    const sim::testing::ScriptResult r = sim::testing::RunExperimentTwo(sim, fusion);
    if (!r.ok && std::getenv("RAMPART_BENCH_VERBOSE")) {
      std::fprintf(stderr, "run %d failed at t=%.1f s: %s\n", runs, sim.Now(), r.failure.c_str());
    }
    frames += r.frames;
    const bool reached = r.ok && sim.TruePose().x() > 0.55 && std::abs(sim.TrueZ() - 0.74) < 1e-6;
    succeeded += reached ? 1 : 0;
    ++runs;
    sim_s += sim.Now();
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu_s += double(std::clock() - c0) / CLOCKS_PER_SEC;
  }
  state.counters["sim_s"] = sim_s / runs;
  state.counters["faster_than_real_time"] = sim_s / wall_s;
  // on a shared machine wall time includes waiting for the CPU; the run is single-threaded, so CPU
  // time is what it takes on an idle core
  state.counters["faster_than_real_time_cpu"] = sim_s / cpu_s;
  state.counters["frames"] = double(frames) / runs;
  state.counters["success"] = double(succeeded) / runs;
}
BENCHMARK(BM_ExperimentTwo)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace rampart

BENCHMARK_MAIN();
