// Simulator and perception: rendering, fusion, tag detection, and a whole paper experiment
// (Experiment II, §V-B) against real time. docs/PERFORMANCE.md, ## Simulation.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <optional>

#include "rampart/common/random.hpp"
#include "rampart/map/elevation_map.hpp"
#include "rampart/perception/color_blobs.hpp"
#include "rampart/perception/elevation_fusion.hpp"
#include "rampart/perception/tag_detector.hpp"
#include "rampart/sim/render.hpp"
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

// The accelerated renderer (Render) against the first, brute-force one (RenderReference, every
// ray against every solid) on the same frames of shipped worlds, from the scenario's start pose:
// Arg(0) the accelerated one, Arg(1) the reference. docs/PERFORMANCE.md, ## Rendering.
struct FrameSetup {
  sim::World world;
  planner::CameraIntrinsics K;
  Eigen::Isometry3d world_from_camera;
  planner::DepthNoiseModel noise;
  double color_noise = 0;
  int supersample = 1;
  bool depth = false;
};

FrameSetup DownFrameOf(const char* scenario, bool half_resolution) {
  const sim::Scenario s = Load(scenario);
  FrameSetup f{sim::World(s.world), {}, {}, {}, s.sensors.down.color_noise, 1, false};
  sim::DownCameraSpec spec = s.sensors.down;
  if (half_resolution) {  // what the simulator's localisation renders
    spec.width /= 2;
    spec.height /= 2;
    spec.supersample = 1;
  }
  f.K = sim::DownIntrinsics(spec);
  f.supersample = spec.supersample;
  f.world_from_camera =
      sim::RobotInWorld(s.robot.pose, f.world.SurfaceHeight(s.robot.pose.translation())) *
      sim::DownCameraInRobot(spec);
  return f;
}

FrameSetup FrontFrameOf(const char* scenario) {
  const sim::Scenario s = Load(scenario);
  FrameSetup f{sim::World(s.world),         {}, {},  s.sensors.front.noise,
               s.sensors.front.color_noise, 1,  true};
  f.K = sim::FrontIntrinsics(s.sensors.front);
  f.world_from_camera =
      sim::RobotInWorld(s.robot.pose, f.world.SurfaceHeight(s.robot.pose.translation())) *
      sim::FrontCameraInRobot(s.sensors.front);
  return f;
}

void RenderFrame(benchmark::State& state, const FrameSetup& f) {
  const bool reference = state.range(0) != 0;
  planner::ColorImage color;
  planner::DepthImage depth;
  Rng rng(7);
  for (auto _ : state) {
    (reference ? sim::RenderReference : sim::Render)(f.world, f.K, f.world_from_camera, f.noise,
                                                     f.color_noise, rng, {}, &color,
                                                     f.depth ? &depth : nullptr, f.supersample);
    benchmark::DoNotOptimize(color.rgb.data());
  }
  state.counters["rays/s"] =
      benchmark::Counter(double(f.K.width) * f.K.height * f.supersample * f.supersample,
                         benchmark::Counter::kIsIterationInvariantRate);
}

void BM_RenderExperiment2Down(benchmark::State& state) {
  RenderFrame(state, DownFrameOf("experiment2.yaml", false));
}
BENCHMARK(BM_RenderExperiment2Down)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_RenderExperiment2DownHalf(benchmark::State& state) {
  RenderFrame(state, DownFrameOf("experiment2.yaml", true));
}
BENCHMARK(BM_RenderExperiment2DownHalf)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_RenderExperiment2Front(benchmark::State& state) {
  RenderFrame(state, FrontFrameOf("experiment2.yaml"));
}
BENCHMARK(BM_RenderExperiment2Front)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_RenderExperiment1Down(benchmark::State& state) {
  RenderFrame(state, DownFrameOf("experiment1.yaml", false));
}
BENCHMARK(BM_RenderExperiment1Down)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_RenderExperiment1Front(benchmark::State& state) {
  RenderFrame(state, FrontFrameOf("experiment1.yaml"));
}
BENCHMARK(BM_RenderExperiment1Front)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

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
