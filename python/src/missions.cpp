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
#include "rampart/characterize/template.hpp"
#include "rampart/common/error.hpp"
#include "rampart/planner/mission.hpp"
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

py::dict Batch(const py::handle& scenario_arg, int runs, std::uint64_t first_seed, int jobs,
               bool recovery, double fault_scale) {
  const std::filesystem::path scenario = PathArgument(scenario_arg, "scenario");
  // the CLI's ranges (--runs, --jobs)
  RAMPART_THROW_IF(runs < 1 || runs > 100000, SourceLocation{"runs"},
                   "must be in [1, 100000], got {}", runs);
  RAMPART_THROW_IF(jobs < 1 || jobs > 64, SourceLocation{"jobs"}, "must be in [1, 64], got {}",
                   jobs);
  std::atomic<bool> cancel{false};
  cli::RunSettings settings = Settings(recovery, fault_scale, 1);
  settings.interrupt_check = [&cancel] {
    if (cancel) throw cli::BatchCancelled{};
  };
  const cli::BatchPlan plan = cli::ScenarioBatch(scenario, runs, first_seed, jobs, settings);
  std::vector<cli::BatchRun> results;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    // bad input fails here, before any thread starts (as `rampart batch`)
    sim::Scenario checked = sim::LoadScenario(scenario);
    sim::ScaleFaultRates(checked, settings.fault_scale, "fault_scale");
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

  // the table of `rampart batch`, from the same outcomes
  const cli::BatchTable table = cli::TableOf(plan, results);
  py::list outcomes;
  for (const cli::BatchRun& r : results) {
    py::dict d;
    d["seed"] = r.seed;
    d["category"] = r.category;
    // planner::OutcomeName's words ("cannot be completed"), as `rampart run` prints them
    d["outcome"] = r.outcome == "cannot_complete" ? "cannot be completed" : r.outcome;
    d["reason"] = r.reason;
    d["t_s"] = r.t_s;
    d["faults"] = r.faults;
    outcomes.append(d);
  }
  py::dict d;
  d["scenario"] = table.scenario;
  d["runs"] = runs;
  d["first_seed"] = first_seed;
  d["fault_scale"] = table.fault_scale;
  d["counts"] = table.counts;
  py::list failures;
  for (const auto& f : table.failures) {
    py::dict fd;
    fd["seed"] = f.seed;
    fd["category"] = f.category;
    fd["reason"] = f.reason;
    failures.append(fd);
  }
  d["failures"] = failures;
  d["outcomes"] = outcomes;
  d["table"] = cli::FormatBatchTable(table);
  return d;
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
  m.def("batch", &Batch, py::arg("scenario"), py::kw_only(), py::arg("runs") = 20,
        py::arg("seed") = 1, py::arg("jobs") = 2, py::arg("recovery") = true,
        py::arg("fault_scale") = 1.0,
        R"doc(
Runs seeds seed … seed+runs-1 of a scenario on `jobs` threads, as `rampart batch`, and returns
{'table': the text `rampart batch` prints, 'counts': {category: runs}, 'failures': [{'seed',
'category', 'reason'}], 'outcomes': one {'seed', 'category', 'outcome', 'reason', 't_s', 'faults'}
per run, ...}. Ctrl-C stops the runs in flight at their next simulated command period, starts no
other, and raises KeyboardInterrupt.
)doc");
}

}  // namespace rampart::python
