// rampart.run and rampart.batch (docs/python.md, "Missions"): `rampart run` and `rampart batch`
// through the same library functions (run_mission.hpp), the mission log as a dict.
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

#include "bindings.hpp"
#include "rampart/characterize/template.hpp"
#include "rampart/common/error.hpp"
#include "rampart/planner/mission.hpp"
#include "rampart/sim/scenario.hpp"
#include "rampart/viz/mission_log.hpp"
#include "run_mission.hpp"

namespace rampart::python {

namespace {

/** Thrown by a batch's interrupt_check once the batch is cancelled: the run in flight stops. */
struct Cancelled {};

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

/** One run of a batch. */
struct Outcome {
  std::string category, outcome, reason;
  double t_s = 0;
  std::vector<std::string> faults;
  bool done = false;
};

py::dict Batch(const py::handle& scenario_arg, int runs, std::uint64_t first_seed, int jobs,
               bool recovery, double fault_scale) {
  const std::filesystem::path scenario = PathArgument(scenario_arg, "scenario");
  // the CLI's ranges (--runs, --jobs)
  RAMPART_THROW_IF(runs < 1 || runs > 100000, SourceLocation{"runs"},
                   "must be in [1, 100000], got {}", runs);
  RAMPART_THROW_IF(jobs < 1 || jobs > 64, SourceLocation{"jobs"}, "must be in [1, 64], got {}",
                   jobs);
  cli::RunSettings settings = Settings(recovery, fault_scale, 1);
  std::vector<Outcome> results(static_cast<std::size_t>(runs));
  std::atomic<bool> cancel{false};
  std::atomic<int> next{0};
  std::mutex mu;
  std::condition_variable finished;
  int workers_left = 0;
  settings.interrupt_check = [&cancel] {
    if (cancel) throw Cancelled{};
  };
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    // bad input fails here, before any thread starts (as `rampart batch`)
    sim::Scenario checked = sim::LoadScenario(scenario);
    sim::ScaleFaultRates(checked, settings.fault_scale, "fault_scale");
    auto worker = [&] {
      for (int i = next++; i < runs && !cancel; i = next++) {
        Outcome r;
        try {
          cli::RunOutput o =
              cli::RunScenario(scenario, first_seed + static_cast<std::uint64_t>(i), settings);
          r.category = o.category;
          r.outcome = planner::OutcomeName(o.result.outcome);
          r.reason = o.result.reason;
          r.t_s = o.result.t_s;
          r.faults = o.faults;
        } catch (const Cancelled&) {
          break;
        } catch (const std::exception& e) {
          r.category = "error";
          r.outcome = "error";
          r.reason = e.what();
        }
        r.done = true;
        std::lock_guard<std::mutex> lock(mu);
        results[static_cast<std::size_t>(i)] = std::move(r);
      }
      std::lock_guard<std::mutex> lock(mu);
      --workers_left;
      finished.notify_all();
    };
    const int n = std::max(1, std::min(jobs, runs));
    workers_left = n;
    std::vector<std::thread> pool;
    for (int j = 0; j < n; ++j) pool.emplace_back(worker);
    // wait, asking Python for signals every SignalCheck::kPeriod; on Ctrl-C the runs in flight
    // stop at their next simulated command period and no other run starts
    SignalCheck signals;
    for (;;) {
      std::unique_lock<std::mutex> lock(mu);
      if (finished.wait_for(lock, SignalCheck::kPeriod, [&] { return workers_left == 0; })) break;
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
    for (auto& th : pool) th.join();
  }
  if (interrupted) throw py::error_already_set();

  // the table of `rampart batch`, from the same outcomes
  cli::BatchTable table;
  table.scenario = scenario.filename().string();
  table.runs = runs;
  table.fault_scale = settings.fault_scale;
  py::list outcomes;
  for (int i = 0; i < runs; ++i) {
    const Outcome& r = results[static_cast<std::size_t>(i)];
    const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(i);
    ++table.counts[r.category];
    if (r.category != "success") table.failures.push_back({seed, r.category, r.reason, {}, {}});
    py::dict d;
    d["seed"] = seed;
    d["category"] = r.category;
    d["outcome"] = r.outcome;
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
