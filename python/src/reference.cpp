// rampart._rampart._Reference: the C++ side of python/bench/overhead.py. The work of each Python
// call the benchmark measures, done from C++ with the same inputs and timed the same way (around
// the call and the reading of its result), in the same process as the Python calls, so that both
// see the same library, allocator and machine state. Each call reports its wall time and the CPU
// time of the process (every thread: the searches and missions run worker threads), which a
// loaded machine inflates far less than wall time.
#include <fmt/format.h>
#include <time.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "rampart/characterize/search.hpp"
#include "rampart/characterize/template.hpp"
#include "rampart/common/error.hpp"
#include "rampart/map/convert.hpp"
#include "rampart/synth/parse.hpp"
#include "rampart/synth/synthesis.hpp"
#include "rampart/terrain/regions.hpp"
#include "rampart/viz/mission_log.hpp"
#include "run_mission.hpp"

namespace rampart::python {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

volatile double sink = 0;  // keeps the reads of the results

/** CPU time of the process, all its threads (the clock of Python's time.process_time). */
double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/** The inputs of the benchmark's operations, prepared once, and one timed call of each. */
class Reference {
 public:
  explicit Reference(const fs::path& src)
      : src_(src),
        office_file_(src / "data/real/freiburg1_360.bt"),
        office_(map::LoadMap(office_file_, LoadOptions())),
        regions_(terrain::SegmentRegions(office_)),
        ledge_({characterize::LoadTemplate(src / "tests/characterize/data/ledge-750.yaml")}) {
    settings_.print = false;
    settings_.pictures = false;
  }

  /** One call of @p op (load_map, regions, characterize, synth, synth_unread: the strategy's size
   * only, run): {wall s, process CPU s}. */
  std::pair<double, double> Time(const std::string& op) const {
    const std::function<void()> work = Work(op);
    py::gil_scoped_release release;
    const double c0 = ProcessCpuSeconds();
    const auto t0 = Clock::now();
    work();
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    return {wall, ProcessCpuSeconds() - c0};
  }

 private:
  static map::LoadOptions LoadOptions() {
    map::LoadOptions lo;
    lo.z_max_m = 1.5;
    return lo;
  }

  std::function<void()> Work(const std::string& op) const {
    if (op == "load_map")
      return [this] { sink = map::LoadMap(office_file_, LoadOptions()).heights()[0]; };
    if (op == "regions")
      return
          [this] { sink = static_cast<double>(terrain::SegmentRegions(office_).regions.size()); };
    if (op == "characterize")
      return [this] {
        const characterize::Characterization c =
            characterize::Characterize(office_, regions_, ledge_);
        double s = 0;
        for (const characterize::Feature& f : c.features) s += f.pose.x() + f.score;
        sink = s;
      };
    if (op == "synth")
      return [this] {
        const synth::Specification spec =
            synth::LoadSpecification(src_ / "tests/data/synth/counter.structuredslugs");
        const synth::SynthesisResult r = synth::Synthesize(spec);
        double s = 0;
        for (std::size_t i = 0; i < r.strategy->states.size(); ++i)
          for (std::size_t v = 0; v < spec.variables().size(); ++v)
            s += static_cast<double>(
                r.strategy->Value(spec, static_cast<int>(i), static_cast<int>(v)));
        sink = s;
      };
    if (op == "synth_unread")
      return [this] {
        const synth::Specification spec =
            synth::LoadSpecification(src_ / "tests/data/synth/counter.structuredslugs");
        sink = static_cast<double>(synth::Synthesize(spec).strategy->states.size());
      };
    if (op == "run")
      return [this] {
        const cli::RunOutput o =
            cli::RunScenario(src_ / "data/scenarios/no-build.yaml", 1, settings_);
        sink = static_cast<double>(viz::MissionLogToJson(o.log).size());
      };
    throw InputError(fmt::format(
        "op: unknown operation '{}' (load_map, regions, characterize, synth, synth_unread, run)",
        op));
  }

  fs::path src_, office_file_;
  map::ElevationMap office_;
  terrain::RegionMap regions_;
  std::vector<characterize::Template> ledge_;
  cli::RunSettings settings_;
};

}  // namespace

void AddReference(py::module_& m) {
  py::class_<Reference>(m, "_Reference",
                        "The C++ side of python/bench/overhead.py (for the benchmark only)")
      .def(py::init([](const py::handle& source_dir) {
             const fs::path src = PathArgument(source_dir, "source_dir");
             py::gil_scoped_release release;
             return std::make_unique<Reference>(src);
           }),
           py::arg("source_dir"))
      .def("time", &Reference::Time, py::arg("op"),
           "One call of op from C++: (wall seconds, CPU seconds of the process)");
}

}  // namespace rampart::python
