// Running a scenario end to end (sim + planner) and batches of seeds, for `rampart run`/`batch`,
// the integration tests and the recovery benchmark.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rampart/characterize/template.hpp"
#include "rampart/map/png.hpp"
#include "rampart/planner/mission.hpp"
#include "rampart/viz/mission_log.hpp"

namespace rampart::cli {

struct RunSettings {
  bool recovery = true;
  bool print = true;     ///< print the mission as it happens
  bool pictures = true;  ///< render key moments
  int threads = 2;       ///< characterization threads
  /** Every fault probability of the scenario times this (sim::ScaleFaultRates): 0 = no injected
   * faults, 1 = the scenario's rates (`--fault-scale`). */
  double fault_scale = 1.0;
  /** Recoveries and corrections refused whatever their cap (planner::MissionOptions::without,
   * `--without KIND`): to measure what one policy does. */
  std::vector<std::string> without;
  /** When set, called after every command period of simulated motion; it may throw to abandon the
   * run, and the exception leaves RunScenario (the Python bindings stop a run on Ctrl-C so). */
  std::function<void()> interrupt_check;
};

/** One run: the planner's result, the mission log, the pictures, the Table I category. */
struct RunOutput {
  std::uint64_t seed = 0;
  planner::MissionResult result;
  viz::MissionLog log;
  /** success, perception, navigation, hardware, setup (a failed run), or cannot (a verdict). */
  std::string category;
  std::vector<std::string> faults;  ///< categories of the faults injected, in order
  /** The verdict against the world (JudgeVerdict, world_check.hpp): completed, false_completed,
   * confirmed_cannot, false_cannot, cannot_unchecked, expectation_wrong or failed. */
  std::string judgement;
  bool has_expectation = false;  ///< the scenario states its answer (`expect:`)
  std::vector<map::RgbImage> panels;
  std::vector<std::pair<std::string, double>> moments;
};

/** Loads @p scenario, runs the mission in the simulator. @throws InputError on bad input. */
RunOutput RunScenario(const std::filesystem::path& scenario, std::optional<std::uint64_t> seed,
                      const RunSettings& settings);

/** Writes DIR/mission.json (a viewer directory when the viewer is built) and the PNG pictures. */
void WriteRunOutputs(const std::filesystem::path& dir, RunOutput& out,
                     const std::vector<characterize::Template>& templates);

struct BatchTable {
  std::string scenario;
  int runs = 0;
  double fault_scale = 1.0;           ///< RunSettings::fault_scale of the runs
  std::map<std::string, int> counts;  ///< by category
  struct Failure {
    std::uint64_t seed;
    std::string category, reason;
    std::string scenario;  ///< the scenario file, when the runs' worlds differ (--generate)
    std::string judgement;
  };
  std::vector<Failure> failures;
  /** Runs by verdict against the world (RunOutput::judgement), when some scenario states its
   * answer or some "completed" was contradicted; empty otherwise. */
  std::map<std::string, int> judgements;
  /** Runs by why they ended: one row per verdict code (planner::EndReasonName, the mission log's
   * verdict `code`) and outcome that occurred. */
  struct CodeRow {
    std::string code;     ///< "climb_failed", …; "error" for runs that threw before a verdict
    std::string outcome;  ///< the runs' outcome: completed, cannot_complete, failed, error
    int runs = 0;
    std::vector<std::uint64_t> seeds;  ///< the runs' seeds, in the run list's order
  };
  /** Most runs first; equal counts in the order of planner::kEndReasons, "error" last. */
  std::vector<CodeRow> codes;
};

/** Seeds first_seed … first_seed + runs - 1 of @p scenario on @p jobs threads, without progress:
 * the table of the batch loop (batch.hpp, RunBatchItems), its verdicts against the world shown
 * also when a "completed" was contradicted (bench_planner). */
BatchTable RunBatch(const std::filesystem::path& scenario, int runs, std::uint64_t first_seed,
                    int jobs, const RunSettings& settings);
std::string FormatBatchTable(const BatchTable& t);

}  // namespace rampart::cli
