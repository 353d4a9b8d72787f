// Environment characterization (paper §III-A) on a 10 m × 10 m office at 1 cm (10^6 cells), every
// shipped template, 36 orientations: the fast search against the paper's loop (the reference), in
// the same run, how the fast search grows with map cells, templates and orientations, and what the
// sub-cell refinement of the features costs against the search.
//
//   build/bin/bench_characterize --benchmark_filter=. --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>

#include "characterize/scenes.hpp"
#include "rampart/characterize/refine.hpp"
#include "rampart/characterize/search.hpp"
#include "rampart/common/log.hpp"
#include "rampart/terrain/regions.hpp"

namespace {

using namespace rampart;

struct Office {
  map::ElevationMap map;
  terrain::RegionMap regions;
};

const Office& OfficeOf(double size_m) {
  static std::map<double, std::unique_ptr<Office>> cache;
  auto& slot = cache[size_m];
  if (!slot) {
    slot = std::make_unique<Office>();
    slot->map = testing::OfficeScene(size_m, 0.01);
    slot->regions = terrain::SegmentRegions(slot->map);
  }
  return *slot;
}

const std::vector<characterize::Template>& Templates() {
  static const std::vector<characterize::Template> t = characterize::LoadShippedTemplates();
  return t;
}

void Report(benchmark::State& state, const characterize::Characterization& c) {
  state.counters["features"] = static_cast<double>(c.features.size());
  state.counters["groups"] = static_cast<double>(c.groups.size());
  state.counters["map_cells"] = static_cast<double>(c.stats.map_cells);
  state.counters["cells_per_s"] = benchmark::Counter(
      static_cast<double>(c.stats.map_cells) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["poses_per_s"] = benchmark::Counter(
      static_cast<double>(c.stats.poses_total) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["cells_per_pose"] =
      static_cast<double>(c.stats.cells_evaluated) / static_cast<double>(c.stats.poses_evaluated);
  state.counters["evaluated_frac"] =
      static_cast<double>(c.stats.poses_evaluated) / static_cast<double>(c.stats.poses_total);
}

// The headline: 10 m × 10 m, every template, 36 orientations, 2 threads.
void BM_Fast(benchmark::State& state) {
  const Office& o = OfficeOf(10.0);
  characterize::SearchOptions opt;
  opt.threads = static_cast<int>(state.range(0));
  characterize::Characterization c;
  for (auto _ : state) {
    c = characterize::Characterize(o.map, o.regions, Templates(), opt);
    benchmark::DoNotOptimize(c.features.data());
  }
  Report(state, c);
}
BENCHMARK(BM_Fast)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The paper's loop on the same map, once; also checks that the results are identical.
void BM_Reference(benchmark::State& state) {
  const Office& o = OfficeOf(10.0);
  characterize::Characterization c;
  for (auto _ : state) {
    c = characterize::CharacterizeReference(o.map, o.regions, Templates());
    benchmark::DoNotOptimize(c.features.data());
  }
  const characterize::Characterization fast =
      characterize::Characterize(o.map, o.regions, Templates());
  bool same = fast.features.size() == c.features.size();
  for (std::size_t i = 0; same && i < c.features.size(); ++i) {
    same = c.features[i].log_likelihood == fast.features[i].log_likelihood &&
           (c.features[i].anchor == fast.features[i].anchor).all() &&
           c.features[i].orientation == fast.features[i].orientation &&
           c.features[i].template_index == fast.features[i].template_index;
  }
  state.counters["identical"] = same ? 1 : 0;
  if (!same) state.SkipWithError("the fast search and the reference differ");
  Report(state, c);
}
BENCHMARK(BM_Reference)
    ->Iterations(1)
    ->Repetitions(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Scaling with map cells: square offices of 2.5, 5 and 10 m (the layout scaled), 2 threads.
void BM_FastMapSize(benchmark::State& state) {
  const Office& o = OfficeOf(state.range(0) / 10.0);
  characterize::Characterization c;
  for (auto _ : state) c = characterize::Characterize(o.map, o.regions, Templates());
  Report(state, c);
}
BENCHMARK(BM_FastMapSize)->Arg(25)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime();

// Scaling with the number of templates (the first n shipped ones, by name).
void BM_FastTemplates(benchmark::State& state) {
  const Office& o = OfficeOf(10.0);
  const std::vector<characterize::Template> some(Templates().begin(),
                                                 Templates().begin() + state.range(0));
  characterize::Characterization c;
  for (auto _ : state) c = characterize::Characterize(o.map, o.regions, some);
  Report(state, c);
}
BENCHMARK(BM_FastTemplates)->DenseRange(1, 7, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Scaling with the number of orientations.
void BM_FastOrientations(benchmark::State& state) {
  const Office& o = OfficeOf(10.0);
  characterize::SearchOptions opt;
  opt.orientations = static_cast<int>(state.range(0));
  characterize::Characterization c;
  for (auto _ : state) c = characterize::Characterize(o.map, o.regions, Templates(), opt);
  Report(state, c);
}
BENCHMARK(BM_FastOrientations)
    ->Arg(9)
    ->Arg(18)
    ->Arg(36)
    ->Arg(72)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same search without the sub-cell refinement (SearchOptions::refine = kOff), 2 threads: with
// BM_Refine, what the refinement adds to the search.
void BM_FastNoRefine(benchmark::State& state) {
  const Office& o = OfficeOf(10.0);
  characterize::SearchOptions opt;
  opt.refine = characterize::RefineMode::kOff;
  characterize::Characterization c;
  for (auto _ : state) {
    c = characterize::Characterize(o.map, o.regions, Templates(), opt);
    benchmark::DoNotOptimize(c.features.data());
  }
  Report(state, c);
}
BENCHMARK(BM_FastNoRefine)->Unit(benchmark::kMillisecond)->UseRealTime();

// The refinement alone (RefineFeatures) of the office's features, 2 threads: arg 1 = kGroups (a
// representative per group, the default), arg 2 = kAll (every feature).
void BM_Refine(benchmark::State& state) {
  const Office& o = OfficeOf(10.0);
  characterize::SearchOptions opt;
  opt.refine = characterize::RefineMode::kOff;
  characterize::Characterization c = characterize::Characterize(o.map, o.regions, Templates(), opt);
  opt.refine =
      state.range(0) == 1 ? characterize::RefineMode::kGroups : characterize::RefineMode::kAll;
  for (auto _ : state) {
    characterize::RefineFeatures(o.map, o.regions, Templates(), opt, c);
    benchmark::DoNotOptimize(c.features.data());
  }
  std::size_t groups_refined = 0;
  for (const characterize::FeatureGroup& g : c.groups) groups_refined += g.refined_member ? 1 : 0;
  state.counters["features"] = static_cast<double>(c.features.size());
  state.counters["groups"] = static_cast<double>(c.groups.size());
  state.counters["groups_refined"] = static_cast<double>(groups_refined);
  state.counters["features_refined"] = static_cast<double>(c.stats.refined);
}
BENCHMARK(BM_Refine)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The preprocessing: traversable regions of the 10 m office.
void BM_SegmentRegions(benchmark::State& state) {
  const Office& o = OfficeOf(10.0);
  for (auto _ : state) {
    terrain::RegionMap r = terrain::SegmentRegions(o.map);
    benchmark::DoNotOptimize(r.cell_region.data());
  }
  state.counters["regions"] = static_cast<double>(o.regions.regions.size());
}
BENCHMARK(BM_SegmentRegions)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  rampart::SetupLogging(rampart::Verbosity::kQuiet);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
