// rampart.run and rampart.batch (docs/python.md, "Missions"): `rampart run` and `rampart batch`
// through the same library functions (run_mission.hpp, batch.hpp), the mission log as a dict.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "batch.hpp"
#include "bindings.hpp"
#include "generate_commands.hpp"
#include "rampart/characterize/template.hpp"
#include "rampart/common/error.hpp"
#include "rampart/planner/mission.hpp"
#include "rampart/sim/generate.hpp"
#include "rampart/sim/scenario.hpp"
#include "rampart/viz/mission_log.hpp"
#include "run_mission.hpp"

namespace rampart::python {

namespace {

cli::RunSettings Settings(bool recovery, double fault_scale, int threads) {
  RAMPART_THROW_IF(!std::isfinite(fault_scale) || fault_scale < 0, SourceLocation{"fault_scale"},
                   "must be a finite number >= 0, got {}", fault_scale);
  RAMPART_THROW_IF(threads < 1, SourceLocation{"threads"}, "must be >= 1, got {}", threads);
  cli::RunSettings s;
  s.recovery = recovery;
  s.fault_scale = fault_scale;
  s.threads = threads;
  s.print = false;
  s.pictures = false;
  return s;
}

py::object Run(const py::handle& scenario_arg, std::optional<std::uint64_t> seed, bool recovery,
               double fault_scale, int threads, const py::handle& out_arg) {
  const std::filesystem::path scenario = PathArgument(scenario_arg, "scenario");
  std::optional<std::filesystem::path> out;
  if (!out_arg.is_none()) out = PathArgument(out_arg, "out");
  cli::RunSettings settings = Settings(recovery, fault_scale, threads);
  settings.pictures = out.has_value();
  SignalCheck signals;
  settings.interrupt_check = [&signals] { signals.Check(); };
  nlohmann::json log;
  try {
    py::gil_scoped_release release;
    cli::RunOutput o = cli::RunScenario(scenario, seed, settings);
    if (out) cli::WriteRunOutputs(*out, o, characterize::LoadShippedTemplates());
    log = viz::MissionLogToJson(o.log);
  } catch (const SignalCheck::Interrupted&) {
    throw py::error_already_set();  // the KeyboardInterrupt (or the handler's exception)
  }
  return ToPython(log);
}

/** The range flags of `batch --generate` (docs/generated-worlds.md), each None for the default. */
struct GenerateRanges {
  std::optional<double> gap_min, gap_max, ledge_min, ledge_max, surface_max, room;
  std::optional<int> max_pieces;
};

sim::GenerateOptions OptionsOf(const GenerateRanges& r) {
  sim::GenerateOptions o;
  if (r.gap_min) o.gap_min_m = *r.gap_min;
  if (r.gap_max) o.gap_max_m = *r.gap_max;
  if (r.ledge_min) o.ledge_min_m = *r.ledge_min;
  if (r.ledge_max) o.ledge_max_m = *r.ledge_max;
  if (r.surface_max) o.surface_max_m = *r.surface_max;
  if (r.room) o.room_m = *r.room;
  if (r.max_pieces) o.max_pieces_per_kind = *r.max_pieces;
  return o;
}

py::dict Batch(const py::handle& scenario_arg, int runs, std::uint64_t first_seed, int jobs,
               bool recovery, double fault_scale, std::optional<std::string> generate,
               const py::handle& worlds_arg, const GenerateRanges& ranges) {
  // the CLI's ranges (--runs, --jobs)
  RAMPART_THROW_IF(runs < 1 || runs > 100000, SourceLocation{"runs"},
                   "must be in [1, 100000], got {}", runs);
  RAMPART_THROW_IF(jobs < 1 || jobs > 64, SourceLocation{"jobs"}, "must be in [1, 64], got {}",
                   jobs);
  RAMPART_THROW_IF(scenario_arg.is_none() == !generate.has_value(), SourceLocation{"scenario"},
                   "give a scenario or generate=FAMILY (exactly one of them)");
  RAMPART_THROW_IF(!generate && !worlds_arg.is_none(), SourceLocation{"worlds"},
                   "only with generate=FAMILY");
  std::filesystem::path scenario, worlds;
  if (!generate) scenario = PathArgument(scenario_arg, "scenario");
  if (!worlds_arg.is_none()) worlds = PathArgument(worlds_arg, "worlds");
  std::atomic<bool> cancel{false};
  cli::RunSettings settings = Settings(recovery, fault_scale, 1);
  settings.interrupt_check = [&cancel] {
    if (cancel) throw cli::BatchCancelled{};
  };
  std::vector<cli::BatchRun> results;
  cli::BatchPlan plan;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    if (generate) {
      // the worlds drawn and written as by `rampart batch --generate` (bad ranges fail here)
      plan = cli::GeneratedBatchPlan(*generate, runs, first_seed, jobs, settings, worlds,
                                     OptionsOf(ranges));
    } else {
      plan = cli::ScenarioBatch(scenario, runs, first_seed, jobs, settings);
      // bad input fails here, before any thread starts (as `rampart batch`)
      sim::Scenario checked = sim::LoadScenario(scenario);
      sim::ScaleFaultRates(checked, settings.fault_scale, "fault_scale");
    }
    // the batch's own loop (cli::RunBatchItems) on a thread of its own, while this thread, which
    // alone may ask Python for signals, polls them every SignalCheck::kPeriod: on Ctrl-C the runs
    // in flight stop at their next simulated command period and no other run starts
    std::mutex mu;
    std::condition_variable finished;
    bool done = false;
    std::exception_ptr error;
    std::thread runner([&] {
      try {
        results = cli::RunBatchItems(plan, cli::AllItems(plan), {}, &cancel);
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mu);
      done = true;
      finished.notify_all();
    });
    SignalCheck signals;
    for (;;) {
      std::unique_lock<std::mutex> lock(mu);
      if (finished.wait_for(lock, SignalCheck::kPeriod, [&] { return done; })) break;
      lock.unlock();
      if (!interrupted) {
        try {
          signals.Check();
        } catch (const SignalCheck::Interrupted&) {
          interrupted = true;
          cancel = true;
        }
      }
    }
    runner.join();
    if (error && !interrupted) std::rethrow_exception(error);
  }
  if (interrupted) throw py::error_already_set();

  // the document of `rampart batch --json` from the same outcomes (one process: "ranks": 1), with
  // the counts as {category: runs} (the shares follow from 'runs') and the table's failure lines
  const cli::BatchTable table = cli::TableOf(plan, results);
  nlohmann::ordered_json j = cli::BatchJson(plan, table, results, 1);
  for (const char* key : {"counts", "judgements"}) {
    if (!j.contains(key)) continue;
    for (auto& [name, value] : j[key].items()) value = value["runs"];
  }
  nlohmann::ordered_json failures = nlohmann::ordered_json::array();
  for (const auto& f : table.failures) {
    nlohmann::ordered_json fd = {{"seed", f.seed}, {"category", f.category}, {"reason", f.reason}};
    if (plan.generated) fd["scenario"] = f.scenario;
    if (!table.judgements.empty()) fd["judgement"] = f.judgement;
    failures.push_back(std::move(fd));
  }
  j["failures"] = std::move(failures);
  return ToPython(j).cast<py::dict>();
}

}  // namespace

void AddMissions(py::module_& m) {
  m.def("run", &Run, py::arg("scenario"), py::arg("seed") = py::none(), py::kw_only(),
        py::arg("recovery") = true, py::arg("fault_scale") = 1.0, py::arg("threads") = 2,
        py::arg("out") = py::none(),
        R"doc(
Runs a scenario end to end in the simulator, as `rampart run SCENARIO --seed SEED`, and returns
the mission log as a dict: the JSON of mission.json (docs/mission-log.md); the verdict is
log['verdict']['outcome'] ('completed', 'cannot_complete', 'failed'). seed None: the scenario's.
recovery=False is --no-recovery, fault_scale --fault-scale, threads the characterization threads;
out=DIR also writes DIR/mission.json, the viewer and the pictures, as --out. Ctrl-C stops the
mission at its next simulated command period (KeyboardInterrupt).
)doc");
  m.def(
      "batch",
      [](const py::handle& scenario, std::optional<std::string> generate, const py::handle& worlds,
         int runs, std::uint64_t seed, int jobs, bool recovery, double fault_scale,
         std::optional<double> gap_min, std::optional<double> gap_max,
         std::optional<double> ledge_min, std::optional<double> ledge_max,
         std::optional<double> surface_max, std::optional<double> room,
         std::optional<int> max_pieces) {
        return Batch(scenario, runs, seed, jobs, recovery, fault_scale, std::move(generate), worlds,
                     {gap_min, gap_max, ledge_min, ledge_max, surface_max, room, max_pieces});
      },
      py::arg("scenario") = py::none(), py::kw_only(), py::arg("generate") = py::none(),
      py::arg("worlds") = py::none(), py::arg("runs") = 20, py::arg("seed") = 1,
      py::arg("jobs") = 2, py::arg("recovery") = true, py::arg("fault_scale") = 1.0,
      py::arg("gap_min") = py::none(), py::arg("gap_max") = py::none(),
      py::arg("ledge_min") = py::none(), py::arg("ledge_max") = py::none(),
      py::arg("surface_max") = py::none(), py::arg("room") = py::none(),
      py::arg("max_pieces") = py::none(),
      R"doc(
Runs seeds seed … seed+runs-1 of a scenario on `jobs` threads, as `rampart batch`, or with
generate=FAMILY (gap, ledge, drawer, two-structures, none) `runs` fresh worlds drawn from seed,
written to `worlds` (default worlds-FAMILY-SEED) and run each at its own seed, as `rampart batch
--generate FAMILY`; the range keywords are the CLI's range flags (gap_min is --gap-min, ...).
Returns the document of `rampart batch --json` as a dict ('table': the text the CLI prints,
'outcomes': one {'seed', 'category', 'outcome', 'code', 'reason', 't_s', 'faults'} per run,
with 'scenario', 'expect' and 'judgement' for generated worlds; 'codes': the runs grouped by
ending code, {'code', 'outcome', 'runs', 'share', 'seeds'} each; ...), its 'counts' and
'judgements' as {name: runs}, plus 'failures': the table's failure lines. Ctrl-C stops the runs in flight at their
next simulated command period, starts no other, and raises KeyboardInterrupt.
)doc");
}

}  // namespace rampart::python
