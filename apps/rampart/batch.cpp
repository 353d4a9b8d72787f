// `rampart batch`: the seeds on threads (and MPI ranks), progress, the table and --json.
#include "batch.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/log.hpp"

namespace rampart::cli {

namespace {

const char* OutcomeKey(planner::Outcome o) {
  switch (o) {
    case planner::Outcome::kCompleted:
      return "completed";
    case planner::Outcome::kCannotComplete:
      return "cannot_complete";
    case planner::Outcome::kFailed:
      return "failed";
  }
  return "failed";
}

/** "42s", "3m07s", "1h02m" */
std::string Duration(double s) {
  const long t = std::lround(std::max(0.0, s));
  if (t < 60) return fmt::format("{}s", t);
  if (t < 3600) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}h{:02}m", t / 3600, (t % 3600) / 60);
}

}  // namespace

std::vector<BatchRun> RunSeeds(const std::filesystem::path& scenario,
                               const std::vector<std::uint64_t>& seeds, int jobs,
                               const RunSettings& settings,
                               const std::function<void(const BatchRun&)>& on_done) {
  const int n = static_cast<int>(seeds.size());
  std::vector<BatchRun> runs(seeds.size());
  std::mutex mu;
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next++; i < n; i = next++) {
      BatchRun r;
      r.seed = seeds[static_cast<std::size_t>(i)];
      try {
        const RunOutput o = RunScenario(scenario, r.seed, settings);
        r.category = o.category;
        r.outcome = OutcomeKey(o.result.outcome);
        r.reason = o.result.reason;
        r.t_s = o.result.t_s;
        r.faults = o.faults;
      } catch (const std::exception& e) {
        r.category = r.outcome = "error";
        r.reason = e.what();
      }
      std::lock_guard<std::mutex> lock(mu);
      runs[static_cast<std::size_t>(i)] = r;
      if (on_done) on_done(runs[static_cast<std::size_t>(i)]);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, std::min(jobs, n)); ++j) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  return runs;
}

BatchTable TableOf(const std::filesystem::path& scenario, const std::vector<BatchRun>& runs,
                   double fault_scale) {
  BatchTable t;
  t.scenario = scenario.filename().string();
  t.runs = static_cast<int>(runs.size());
  t.fault_scale = fault_scale;
  for (const BatchRun& r : runs) {
    ++t.counts[r.category];
    if (r.category != "success") t.failures.push_back({r.seed, r.category, r.reason, {}, {}});
  }
  return t;
}

void WriteBatchJson(const std::filesystem::path& path, const std::filesystem::path& scenario,
                    const BatchTable& table, const std::vector<BatchRun>& runs,
                    const RunSettings& settings, int ranks) {
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  for (const char* k :
       {"success", "perception", "navigation", "hardware", "setup", "cannot", "error"}) {
    const auto it = table.counts.find(k);
    const int n = it == table.counts.end() ? 0 : it->second;
    counts[k] = {{"runs", n}, {"share", static_cast<double>(n) / std::max(1, table.runs)}};
  }
  nlohmann::ordered_json outcomes = nlohmann::ordered_json::array();
  for (const BatchRun& r : runs) {
    outcomes.push_back({{"seed", r.seed},
                        {"category", r.category},
                        {"outcome", r.outcome},
                        {"reason", r.reason},
                        {"t_s", r.t_s},
                        {"faults", r.faults}});
  }
  const nlohmann::ordered_json j = {{"scenario", scenario.string()},
                                    {"runs", table.runs},
                                    {"first_seed", runs.empty() ? 0 : runs.front().seed},
                                    {"fault_scale", settings.fault_scale},
                                    {"recovery", settings.recovery},
                                    {"ranks", ranks},
                                    {"counts", counts},
                                    {"table", FormatBatchTable(table)},
                                    {"outcomes", outcomes}};
  WriteFileAtomically(path, j.dump(2) + "\n");
}

BatchProgress::BatchProgress(std::string label, int total, std::FILE* out, bool tty, bool enabled)
    : label_(std::move(label)),
      total_(total),
      out_(out),
      tty_(tty),
      enabled_(enabled),
      start_(Clock::now()),
      last_draw_(start_) {}

BatchProgress BatchProgress::OnStderr(std::string label, int total) {
  return BatchProgress(std::move(label), total, stderr, isatty(fileno(stderr)) != 0,
                       spdlog::default_logger_raw()->should_log(spdlog::level::info));
}

std::string BatchProgress::Line(Clock::time_point now) const {
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::string s = fmt::format("{}: {}/{} runs, {} success{}, {} elapsed", label_, done_, total_,
                              successes_, successes_ == 1 ? "" : "es", Duration(elapsed));
  if (done_ > 0 && done_ < total_)
    s += fmt::format(", about {} left", Duration(elapsed / done_ * (total_ - done_)));
  return s;
}

void BatchProgress::Draw(Clock::time_point now) {
  last_draw_ = now;
  drawn_ = true;
  // on a terminal: back to the line's start, the line, and the rest of any longer previous line
  // cleared (ESC[K)
  if (tty_) {
    std::fprintf(out_, "\r%s\x1b[K", Line(now).c_str());
  } else {
    std::fprintf(out_, "%s\n", Line(now).c_str());
  }
  std::fflush(out_);
}

void BatchProgress::RunDone(bool success, Clock::time_point now) {
  ++done_;
  if (success) ++successes_;
  if (!enabled_ || finished_) return;
  if (tty_) {
    if (now - last_draw_ >= std::chrono::milliseconds(100) || !drawn_ || done_ == total_) Draw(now);
    return;
  }
  // plain lines: one per tenth of the batch, and one a minute when runs are slow
  const int tenth = total_ > 0 ? 10 * done_ / total_ : 10;
  if (tenth > last_tenth_ || now - last_draw_ >= std::chrono::minutes(1)) {
    last_tenth_ = tenth;
    Draw(now);
  }
}

void BatchProgress::Finish(Clock::time_point now) {
  if (finished_) return;
  finished_ = true;
  if (!enabled_) return;
  if (tty_) {
    Draw(now);
    std::fputc('\n', out_);
    std::fflush(out_);
  } else if (!drawn_ || last_tenth_ < 10) {
    Draw(now);
  }
}

bool LaunchedAsMpiJob() {
  // the world size each launcher exports: Open MPI's mpirun, PMI (MPICH, srun --mpi=pmi2), and
  // srun --mpi=pmix (a PMIx rank, the task count from Slurm)
  auto number = [](const char* name) -> long {
    const char* v = std::getenv(name);
    return v && *v ? std::strtol(v, nullptr, 10) : 0;
  };
  long size = number("OMPI_COMM_WORLD_SIZE");
  if (size == 0) size = number("PMI_SIZE");
  if (size == 0 && std::getenv("PMIX_RANK")) size = number("SLURM_NTASKS");
  return size > 1;
}

int RunBatchCommand(const BatchRequest& request) {
  if (request.json_out) {
    // a --json that cannot be written fails now, not after the whole batch
    const std::filesystem::path dir = request.json_out->parent_path();
    RAMPART_THROW_IF(!dir.empty() && !std::filesystem::is_directory(dir),
                     SourceLocation{request.json_out->string()},
                     "--json: the directory {} does not exist", dir.string());
  }
  std::vector<BatchRun> runs;
  int ranks = 1;
  if (LaunchedAsMpiJob()) {
    RAMPART_THROW_IF(!BuiltWithMpi(), SourceLocation{"rampart batch"},
                     "started by an MPI launcher with several ranks, but this build of rampart has "
                     "no MPI (RAMPART_WITH_MPI, docs/batch.md): every rank would run every seed");
    int status = 0;
    std::optional<std::vector<BatchRun>> all = RunSeedsOverMpi(request, &status, &ranks);
    if (!all) return status;  // not rank 0, or runs missing (reported)
    runs = std::move(*all);
  } else {
    std::vector<std::uint64_t> seeds;
    for (int i = 0; i < request.runs; ++i)
      seeds.push_back(request.first_seed + static_cast<std::uint64_t>(i));
    BatchProgress progress =
        BatchProgress::OnStderr(request.scenario.filename().string(), request.runs);
    runs = RunSeeds(request.scenario, seeds, request.jobs, request.settings,
                    [&](const BatchRun& r) { progress.RunDone(r.category == "success"); });
    progress.Finish();
  }
  const BatchTable table = TableOf(request.scenario, runs, request.settings.fault_scale);
  if (request.json_out)
    WriteBatchJson(*request.json_out, request.scenario, table, runs, request.settings, ranks);
  std::printf("%s", FormatBatchTable(table).c_str());
  return 0;
}

}  // namespace rampart::cli
