// Map conversion throughput on the real scans: OctoMap -> elevation map, PCD -> elevation map.
// The baselines in the same run are the readers alone (liboctomap's readBinary, PCL's loadPCDFile),
// so the figures say how much the gridding adds on top of just reading the file.
#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>
#include <spdlog/spdlog.h>

#include <fstream>

#include "rampart/common/random.hpp"
#include "rampart/map/convert.hpp"
#include "rampart/map/octomap_adapter.hpp"
#include "rampart/map/pcl_adapter.hpp"
#include "rampart/map/point_cloud.hpp"

namespace {

std::string Real(const char* name) {
  return std::string(RAMPART_SOURCE_DIR) + "/data/real/" + name;
}

void BM_OctoMapReadBinaryOnly(benchmark::State& state) {
  std::size_t leaves = 0;
  for (auto _ : state) {
    octomap::OcTree tree(0.1);
    std::ifstream in(Real("freiburg1_360.bt"), std::ios::binary);
    std::cerr.setstate(std::ios::failbit);  // the library announces the tree type on std::cerr
    tree.readBinary(in);
    std::cerr.clear();
    leaves = tree.getNumLeafNodes();
    benchmark::DoNotOptimize(leaves);
  }
  state.counters["leaves/s"] = benchmark::Counter(static_cast<double>(leaves) * state.iterations(),
                                                  benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OctoMapReadBinaryOnly)->Unit(benchmark::kMillisecond);

void BM_OctoMapToElevationMap(benchmark::State& state) {
  octomap::OcTree tree(0.1);
  {
    std::ifstream in(Real("freiburg1_360.bt"), std::ios::binary);
    std::cerr.setstate(std::ios::failbit);
    tree.readBinary(in);
    std::cerr.clear();
  }
  rampart::map::OctoMapOptions o;
  o.z_max_m = 2.0;
  for (auto _ : state) {
    auto m = rampart::map::ReadOctoMap(Real("freiburg1_360.bt"), o);
    benchmark::DoNotOptimize(m.heights().data());
  }
  state.counters["leaves/s"] =
      benchmark::Counter(static_cast<double>(tree.getNumLeafNodes()) * state.iterations(),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OctoMapToElevationMap)->Unit(benchmark::kMillisecond);

void BM_PcdReadOnly(benchmark::State& state) {
  std::size_t n = 0;
  for (auto _ : state) {
    const auto cloud = rampart::map::ReadPointCloud(Real("room_scan1.pcd"));
    n = cloud.size();
    benchmark::DoNotOptimize(cloud.data());
  }
  state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(n) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PcdReadOnly)->Unit(benchmark::kMillisecond);

void BM_PcdToElevationMap(benchmark::State& state) {
  const std::size_t n = rampart::map::ReadPointCloud(Real("room_scan1.pcd")).size();
  rampart::map::LoadOptions o;
  o.resolution_m = 0.05;
  for (auto _ : state) {
    auto m = rampart::map::LoadMap(Real("room_scan1.pcd"), o);
    benchmark::DoNotOptimize(m.heights().data());
  }
  state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(n) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PcdToElevationMap)->Unit(benchmark::kMillisecond);

void BM_LevelledKinectFrameToElevationMap(benchmark::State& state) {
  const std::size_t n = rampart::map::ReadPointCloud(Real("office1.pcd")).size();
  rampart::map::LoadOptions o;
  o.level_floor = true;
  spdlog::set_level(spdlog::level::warn);
  for (auto _ : state) {
    auto m = rampart::map::LoadMap(Real("office1.pcd"), o);
    benchmark::DoNotOptimize(m.heights().data());
  }
  state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(n) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LevelledKinectFrameToElevationMap)->Unit(benchmark::kMillisecond);

/** Gridding alone, on N synthetic points over 10 m x 10 m at 2 cm (the part rampart wrote itself).
 */
void BM_GridPointCloud(benchmark::State& state) {
  rampart::Rng rng(1);
  rampart::map::PointCloud cloud(static_cast<std::size_t>(state.range(0)));
  for (auto& p : cloud) {
    p = Eigen::Vector3f(static_cast<float>(rng.Uniform(0, 10)),
                        static_cast<float>(rng.Uniform(0, 10)),
                        static_cast<float>(rng.Uniform(0, 1)));
  }
  rampart::map::CloudGridOptions o;
  o.min_points_per_cell = 1;
  for (auto _ : state) {
    auto m = rampart::map::GridPointCloud(cloud, o);
    benchmark::DoNotOptimize(m.heights().data());
  }
  state.counters["points/s"] = benchmark::Counter(
      static_cast<double>(cloud.size()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GridPointCloud)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
