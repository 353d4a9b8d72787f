// `rampart batch`: a run list (many seeds of a scenario, or generated worlds) on this machine's
// threads and, under mpirun or srun, over MPI ranks (docs/batch.md); progress on stderr, the table
// on stdout, every run's outcome and judgement in --json.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "run_mission.hpp"

namespace rampart::cli {

/** One item of a batch's run list: a scenario file (shipped, or a generated world written to a
 * file) and the seed it runs at. */
struct BatchItem {
  std::filesystem::path scenario;
  std::uint64_t seed = 0;  ///< the run's seed, as the table and --json report it
  /** Run at the seed the file states (`seed:`, equal to @ref seed): a generated world. */
  bool file_seed = false;
  /** The answer the world states (`expect:` complete: true, cannot: false), when known before the
   * run (a generated world); the batch's closing line counts the worlds by it. */
  std::optional<bool> feasible;
};

/** Where a generated batch's worlds come from (`batch --generate`). */
struct GeneratedSource {
  std::string family;
  std::filesystem::path dir;  ///< where the worlds were written (--worlds)
  std::uint64_t first_seed = 1;
  int redraws = 0;  ///< draws redrawn, over all the worlds
};

/** A batch: the run list, the settings every run uses, and what the table and --json name. */
struct BatchPlan {
  std::string title;     ///< the table's first word(s): "experiment2.yaml", or the worlds'
  std::string label;     ///< the progress line's label
  std::string scenario;  ///< --json "scenario": SCENARIO as given (empty when generated)
  std::optional<GeneratedSource> generated;
  std::vector<BatchItem> items;
  RunSettings settings;
  int jobs = 2;  ///< threads of this process
  /** Show the verdicts against the world also when no scenario states its answer but some
   * "completed" was contradicted (bench_planner's table). Off, such a run is a perception failure
   * of the Table I rows alone, as `rampart batch SCENARIO` reports it. */
  bool judge_contradicted = false;
};

/** Seeds first_seed … first_seed + runs - 1 of @p scenario: `rampart batch SCENARIO`. */
BatchPlan ScenarioBatch(const std::filesystem::path& scenario, int runs, std::uint64_t first_seed,
                        int jobs, const RunSettings& settings);

/** One run of a batch, as the table and --json report it. */
struct BatchRun {
  std::size_t item = 0;  ///< its index in BatchPlan::items
  std::uint64_t seed = 0;
  std::string scenario;  ///< the item's scenario file
  std::string category;  ///< the Table I category (RunOutput::category), or "error"
  std::string outcome;   ///< completed, cannot_complete, failed; "error" when the run threw
  /** Why it ended: the verdict's code (planner::EndReasonName); "error" when the run threw. */
  std::string code;
  std::string reason;
  double t_s = 0;                   ///< simulated time at the verdict
  std::vector<std::string> faults;  ///< categories of the faults injected, in order
  /** The verdict against the world (RunOutput::judgement); "failed" when the run threw. */
  std::string judgement;
  bool has_expectation = false;  ///< the scenario states its answer
};

/** Thrown by a RunSettings::interrupt_check to abandon a batch: the run in flight stops, no other
 * starts (RunBatchItems's @p cancel). */
struct BatchCancelled {};

/**
 * The one loop of every batch (`rampart batch`, `batch --generate`, each MPI rank, the Python
 * `batch`, bench_planner): runs the items @p which of @p plan on plan.jobs threads. @p on_done is
 * called once per run as it ends (calls are serialised). Once @p cancel is set no run starts, and
 * a run whose interrupt_check throws BatchCancelled is left out. @returns the runs that ended, in
 * the order of @p which.
 */
std::vector<BatchRun> RunBatchItems(const BatchPlan& plan, const std::vector<std::size_t>& which,
                                    const std::function<void(const BatchRun&)>& on_done = {},
                                    const std::atomic<bool>* cancel = nullptr);
/** Every item of @p plan, in order. */
std::vector<std::size_t> AllItems(const BatchPlan& plan);

/** The outcome table of @p runs (one per item, in item order): the Table I counts, the verdicts
 * against the world (when some scenario states its answer, or plan.judge_contradicted and some
 * "completed" was contradicted), the runs by ending code (CodeRowsOf), and every run that did not
 * end right (completed and confirmed, or "cannot" confirmed), with its false verdict when the
 * verdicts are shown and its scenario file when the batch is generated. */
BatchTable TableOf(const BatchPlan& plan, const std::vector<BatchRun>& runs);

/** The rows of BatchTable::codes for @p runs (in the run list's order): one per code and outcome
 * that occurred, with its runs and their seeds; most runs first, equal counts in the order of
 * planner::kEndReasons, then "error", then any other code by name. */
std::vector<BatchTable::CodeRow> CodeRowsOf(const std::vector<BatchRun>& runs);

/** The table's "ending code" rows (empty when t.codes is): code, runs, outcome and the first
 * seeds (kShownSeeds of them, then "…"). */
std::string FormatCodes(const BatchTable& t);
/** How many seeds a row of FormatCodes lists before "…" (--json lists them all). */
inline constexpr std::size_t kShownSeeds = 6;

/** What stdout shows: the table and, for generated worlds, the line of worlds completed and
 * "cannot"s confirmed. */
std::string FormatBatchOutput(const BatchPlan& plan, const BatchTable& table,
                              const std::vector<BatchRun>& runs);

/** The document of --json: the table (counts, shares and its text) and every run's outcome
 * (docs/batch.md). */
nlohmann::ordered_json BatchJson(const BatchPlan& plan, const BatchTable& table,
                                 const std::vector<BatchRun>& runs, int ranks);
/** --json: BatchJson written atomically. */
void WriteBatchJson(const std::filesystem::path& path, const BatchPlan& plan,
                    const BatchTable& table, const std::vector<BatchRun>& runs, int ranks);

/** A --json OUT whose directory does not exist: InputError, before any world is drawn or run. */
void CheckJsonTarget(const std::optional<std::filesystem::path>& json_out);

/**
 * A batch's progress on a stream (stderr): runs done out of the total, successes so far, time
 * elapsed and an estimate of the time left (the mean time per finished run so far, times the runs
 * left). On a terminal one line redrawn in place (at most 10 times a second); otherwise a line at
 * every tenth of the batch and at least once a minute, so that a log stays short. Disabled: prints
 * nothing.
 */
class BatchProgress {
 public:
  using Clock = std::chrono::steady_clock;
  BatchProgress(std::string label, int total, std::FILE* out, bool tty, bool enabled);
  /** The process's stderr, enabled unless logging is quiet (the global --quiet). */
  static BatchProgress OnStderr(std::string label, int total);

  /** One more run ended; @p success whether its category is success. */
  void RunDone(bool success, Clock::time_point now = Clock::now());
  /** Ends the line (a terminal) with the final counts. */
  void Finish(Clock::time_point now = Clock::now());

  /** "12/200 runs, 11 successes, 1m05s elapsed, about 17m20s left" */
  std::string Line(Clock::time_point now) const;

 private:
  void Draw(Clock::time_point now);

  std::string label_;
  int total_, done_ = 0, successes_ = 0;
  std::FILE* out_;
  bool tty_, enabled_, drawn_ = false, finished_ = false;
  int last_tenth_ = 0;
  Clock::time_point start_, last_draw_;
};

/** The body of `rampart batch` (SCENARIO or --generate): runs the plan (split over MPI ranks when
 * launched by mpirun or srun), shows progress, prints the table on rank 0 and writes --json.
 * @returns the exit status. */
int RunBatchPlan(const BatchPlan& plan, const std::optional<std::filesystem::path>& json_out);

// ---- MPI (batch_mpi.cpp when rampart is built with MPI, else batch_no_mpi.cpp) -----------------

/** True when this process was started by an MPI launcher (mpirun, mpiexec, srun) with more than
 * one rank, as its environment says. */
bool LaunchedAsMpiJob();

/** Whether this build of rampart can run a batch over MPI ranks. */
bool BuiltWithMpi();

/**
 * The batch over the ranks of the MPI job: rank r runs items i ≡ r (mod size) of @p plan on
 * plan.jobs threads, each result sent to rank 0 as it ends; rank 0 shows the progress of the whole
 * job, gathers every run and returns them in item order. Other ranks return nullopt. A rank that
 * ends before sending all its runs: rank 0 reports the missing seeds and ends the process with
 * status 1 (never a table with runs missing).
 */
std::optional<std::vector<BatchRun>> RunPlanOverMpi(const BatchPlan& plan, int* exit_status,
                                                    int* ranks);

}  // namespace rampart::cli
