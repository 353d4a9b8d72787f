// rampart._rampart._reference_timings: the C++ side of python/bench/overhead.py. The work of each
// Python call the benchmark measures, done from C++ with the same inputs and timed the same way
// (wall clock around the call and the reading of its result), in the same process as the Python
// calls, so that both see the same library, allocator and machine state.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "rampart/characterize/search.hpp"
#include "rampart/characterize/template.hpp"
#include "rampart/map/convert.hpp"
#include "rampart/synth/parse.hpp"
#include "rampart/synth/synthesis.hpp"
#include "rampart/terrain/regions.hpp"
#include "rampart/viz/mission_log.hpp"
#include "run_mission.hpp"

namespace rampart::python {

namespace {

using Clock = std::chrono::steady_clock;

template <class F>
std::vector<double> Time(int repeats, F work) {
  std::vector<double> s;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = Clock::now();
    work();
    s.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return s;
}

volatile double sink = 0;  // keeps the reads of the results

/** {"operation": [seconds of each repeat], …} for load_map, regions, characterize, synth, run
 * (run: max(1, repeats / 10) repeats). */
nlohmann::json ReferenceTimings(const std::filesystem::path& src, int repeats) {
  namespace fs = std::filesystem;
  nlohmann::json out;
  map::LoadOptions lo;
  lo.z_max_m = 1.5;
  const fs::path office_file = src / "data/real/freiburg1_360.bt";
  out["load_map"] = Time(repeats, [&] { sink = map::LoadMap(office_file, lo).heights()[0]; });
  const map::ElevationMap office = map::LoadMap(office_file, lo);
  out["regions"] = Time(
      repeats, [&] { sink = static_cast<double>(terrain::SegmentRegions(office).regions.size()); });
  const terrain::RegionMap regions = terrain::SegmentRegions(office);
  const std::vector<characterize::Template> ledge = {
      characterize::LoadTemplate(src / "tests/characterize/data/ledge-750.yaml")};
  out["characterize"] = Time(repeats, [&] {
    const characterize::Characterization c = characterize::Characterize(office, regions, ledge);
    double s = 0;
    for (const characterize::Feature& f : c.features) s += f.pose.x() + f.score;
    sink = s;
  });
  out["synth"] = Time(repeats, [&] {
    const synth::Specification spec =
        synth::LoadSpecification(src / "tests/data/synth/counter.structuredslugs");
    const synth::SynthesisResult r = synth::Synthesize(spec);
    double s = 0;
    for (std::size_t i = 0; i < r.strategy->states.size(); ++i)
      for (std::size_t v = 0; v < spec.variables().size(); ++v)
        s += static_cast<double>(r.strategy->Value(spec, static_cast<int>(i), static_cast<int>(v)));
    sink = s;
  });
  cli::RunSettings settings;
  settings.print = false;
  settings.pictures = false;
  out["run"] = Time(std::max(1, repeats / 10), [&] {
    const cli::RunOutput o = cli::RunScenario(src / "data/scenarios/no-build.yaml", 1, settings);
    sink = static_cast<double>(viz::MissionLogToJson(o.log).size());
  });
  return out;
}

}  // namespace

void AddReference(py::module_& m) {
  m.def(
      "_reference_timings",
      [](const std::filesystem::path& source_dir, int repeats) {
        nlohmann::json j;
        {
          py::gil_scoped_release release;
          j = ReferenceTimings(source_dir, repeats);
        }
        return ToPython(j);
      },
      py::arg("source_dir"), py::arg("repeats"),
      "The C++ timings of python/bench/overhead.py (for the benchmark only)");
}

}  // namespace rampart::python
