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

// Runs a behaviour while perceiving as a planner would: a front frame fused every 2 s.
planner::BehaviourStatus RunPerceiving(sim::Simulator& sim, perception::ElevationFusion& fusion,
                                       const planner::BehaviourCommand& cmd, int* frames) {
  sim.Start(cmd);
  int ticks = 0;
  while (sim.Poll().running()) {
    sim.WaitFor(0.05);
    if (++ticks % 40 == 0) {
      fusion.Fuse(sim.CaptureFront());
      ++*frames;
    }
  }
  return sim.Poll();
}

// Experiment II scripted as its controller would run it (§V-B): look around, assemble the bridge
// from two wedges and a block, carry it to the gap, place it, reconfigure, cross, reach the pink
// zone.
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
    const perception::TagDetector tags;
    bool ok = true;
    auto run = [&](const planner::BehaviourCommand& c) {
      if (!ok) return;
      const planner::BehaviourStatus st = RunPerceiving(sim, fusion, c, &frames);
      ok = st.succeeded();
      if (!ok && std::getenv("RAMPART_BENCH_VERBOSE")) {
        std::fprintf(stderr, "run %d: %s failed at t=%.1f s: %s\n", runs, planner::CommandName(c),
                     sim.Now(), st.message.c_str());
      }
    };
    for (int k = 0; k < 12; ++k) {
      run(planner::TurnInPlace{2 * kPi * k / 12});
      fusion.Fuse(sim.CaptureFront());
      ++frames;
    }
    run(planner::TurnInPlace{0.0});
    // the downward camera finds a tag's piece: its estimated pose (visual servoing, as on
    // SMORES-EP)
    const auto find_tag = [&](int id) -> std::optional<Pose2> {
      ++frames;
      for (const auto& d : tags.Detect(sim.CaptureDown())) {
        if (d.id == id) return Pose2(d.world_from_tag.translation().head<2>(), d.yaw_rad());
      }
      return std::nullopt;
    };
    // assemble: wedge up, block, wedge down in a row ending at the table's edge; each piece is set
    // against the one before as the downward camera sees it
    const struct {
      Pose2 approach;
      int tag;
      Pose2 stand;
      int against;  // tag of the piece to set it against, -1: the first
      Pose2 target;
    } steps[] = {
        {Pose2(-0.55, 0.28, 0), 1, Pose2(-0.50, 0.0, 0), -1, Pose2(-0.20, 0.0, 0)},
        {Pose2(-0.37, 0.28, 0), 3, Pose2(-0.42, 0.0, 0), 1, Pose2(0.08, 0.0, 0)},
        {Pose2(-0.55, -0.28, 0), 2, Pose2(-0.34, 0.0, 0), 3, Pose2(0.08, 0.0, kPi)},
    };
    for (const auto& st : steps) {
      run(planner::DriveAlongPath{{st.approach.translation()}, st.approach.yaw()});
      if (ok && !find_tag(st.tag)) ok = false;
      run(planner::PickUp{st.tag});
      run(planner::DriveAlongPath{{st.stand.translation()}, st.stand.yaw()});
      Pose2 target = st.target;
      if (ok && st.against >= 0) {
        const std::optional<Pose2> seen = find_tag(st.against);
        if (seen) {
          target = *seen * st.target;
        } else {
          ok = false;
        }
      }
      run(planner::Place{target});
    }
    // carry the bridge to the gap: grasp it by its block, place the first wedge at the edge
    run(planner::DriveAlongPath{{{-0.45, 0.0}}, 0.0});
    if (ok && !find_tag(3)) ok = false;
    run(planner::PickUp{3});
    run(planner::DriveAlongPath{{{-0.25, 0.0}}, 0.0});
    run(planner::Place{Pose2(0.0, 0.0, 0.0)});
    run(planner::Reconfigure{"Arm"});
    run(planner::CrossBridge{Pose2(-0.35, 0.0, 0.0), 0.9});
    run(planner::DriveAlongPath{{{0.75, 0.0}}, std::nullopt});
    const auto blobs = perception::DetectBlobs(sim.CaptureFront(), {perception::PinkClass()});
    benchmark::DoNotOptimize(blobs);
    ++frames;
    const bool reached = ok && sim.TruePose().x() > 0.55 && std::abs(sim.TrueZ() - 0.74) < 1e-6;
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
