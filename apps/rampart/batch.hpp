// `rampart batch`: many seeds of a scenario, on this machine's threads and, under mpirun or srun,
// over MPI ranks (docs/batch.md); progress on stderr, the table on stdout, every run's outcome in
// --json.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "run_mission.hpp"

namespace rampart::cli {

/** One run of a batch, as the table and --json report it. */
struct BatchRun {
  std::uint64_t seed = 0;
  std::string category;  ///< the Table I category (RunOutput::category), or "error"
  std::string outcome;   ///< completed, cannot_complete, failed; "error" when the run threw
  std::string reason;
  double t_s = 0;                   ///< simulated time at the verdict
  std::vector<std::string> faults;  ///< categories of the faults injected, in order
};

/** Runs @p seeds of @p scenario on @p jobs threads. @p on_done is called once per run as it ends
 * (calls are serialised). @returns the runs in the order of @p seeds. */
std::vector<BatchRun> RunSeeds(const std::filesystem::path& scenario,
                               const std::vector<std::uint64_t>& seeds, int jobs,
                               const RunSettings& settings,
                               const std::function<void(const BatchRun&)>& on_done = {});

/** The outcome table of @p runs (in seed order), as RunBatch makes it. */
BatchTable TableOf(const std::filesystem::path& scenario, const std::vector<BatchRun>& runs,
                   double fault_scale);

/** --json: the table (counts, shares and its text) and every run's outcome, written atomically. */
void WriteBatchJson(const std::filesystem::path& path, const std::filesystem::path& scenario,
                    const BatchTable& table, const std::vector<BatchRun>& runs,
                    const RunSettings& settings, int ranks);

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

/** What `rampart batch` was asked. */
struct BatchRequest {
  std::filesystem::path scenario;
  int runs = 20;
  std::uint64_t first_seed = 1;
  int jobs = 2;
  RunSettings settings;
  std::optional<std::filesystem::path> json_out;
};

/** The body of `rampart batch`: runs the seeds (split over MPI ranks when launched by mpirun or
 * srun), shows progress, prints the table on rank 0 and writes --json. @returns the exit status. */
int RunBatchCommand(const BatchRequest& request);

// ---- MPI (batch_mpi.cpp when rampart is built with MPI, else batch_no_mpi.cpp) -----------------

/** True when this process was started by an MPI launcher (mpirun, mpiexec, srun) with more than
 * one rank, as its environment says. */
bool LaunchedAsMpiJob();

/** Whether this build of rampart can run a batch over MPI ranks. */
bool BuiltWithMpi();

/**
 * The batch over the ranks of the MPI job: rank r runs seeds first_seed + i for i ≡ r (mod size)
 * on request.jobs threads, each result sent to rank 0 as it ends; rank 0 shows the progress of the
 * whole job, gathers every run and returns them in seed order. Other ranks return nullopt.
 * A rank that ends before sending all its runs: rank 0 reports the missing seeds and returns
 * nullopt with *exit_status = 1 (never a table with runs missing).
 */
std::optional<std::vector<BatchRun>> RunSeedsOverMpi(const BatchRequest& request, int* exit_status,
                                                     int* ranks);

}  // namespace rampart::cli
