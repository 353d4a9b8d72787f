// `rampart batch`: a run list on threads (and MPI ranks), progress, the table and --json.
#include "batch.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
#include <tuple>

#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/log.hpp"
#include "verdicts.hpp"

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

BatchPlan ScenarioBatch(const std::filesystem::path& scenario, int runs, std::uint64_t first_seed,
                        int jobs, const RunSettings& settings) {
  BatchPlan plan;
  plan.title = plan.label = scenario.filename().string();
  plan.scenario = scenario.string();
  plan.settings = settings;
  plan.jobs = jobs;
  for (int i = 0; i < runs; ++i)
    plan.items.push_back({scenario, first_seed + static_cast<std::uint64_t>(i), false, {}});
  return plan;
}

std::vector<std::size_t> AllItems(const BatchPlan& plan) {
  std::vector<std::size_t> all(plan.items.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

std::vector<BatchRun> RunBatchItems(const BatchPlan& plan, const std::vector<std::size_t>& which,
                                    const std::function<void(const BatchRun&)>& on_done,
                                    const std::atomic<bool>* cancel) {
  const std::size_t n = which.size();
  std::vector<BatchRun> runs(n);
  std::vector<char> ended(n, 0);
  std::mutex mu;
  std::atomic<std::size_t> next{0};
  auto cancelled = [&] { return cancel && cancel->load(); };
  auto worker = [&] {
    for (std::size_t i = next++; i < n && !cancelled(); i = next++) {
      const BatchItem& item = plan.items[which[i]];
      BatchRun r;
      r.item = which[i];
      r.seed = item.seed;
      r.scenario = item.scenario.string();
      r.has_expectation = item.feasible.has_value();
      try {
        const RunOutput o = RunScenario(
            item.scenario, item.file_seed ? std::nullopt : std::optional<std::uint64_t>(item.seed),
            plan.settings);
        r.category = o.category;
        r.outcome = OutcomeKey(o.result.outcome);
        r.code = planner::EndReasonName(o.result.end_reason);
        r.reason = o.result.reason;
        r.t_s = o.result.t_s;
        r.faults = o.faults;
        r.judgement = o.judgement;
        r.has_expectation = o.has_expectation;
      } catch (const BatchCancelled&) {
        return;
      } catch (const std::exception& e) {
        r.category = r.outcome = r.code = "error";
        r.reason = e.what();
        r.judgement = "failed";
      }
      std::lock_guard<std::mutex> lock(mu);
      runs[i] = std::move(r);
      ended[i] = 1;
      if (on_done) on_done(runs[i]);
    }
  };
  std::vector<std::thread> pool;
  const std::size_t threads =
      std::clamp<std::size_t>(static_cast<std::size_t>(plan.jobs), 1, std::max<std::size_t>(1, n));
  for (std::size_t j = 0; j < threads; ++j) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  std::vector<BatchRun> done;
  for (std::size_t i = 0; i < n; ++i)
    if (ended[i]) done.push_back(std::move(runs[i]));
  return done;
}

BatchTable TableOf(const BatchPlan& plan, const std::vector<BatchRun>& runs) {
  BatchTable t;
  t.scenario = plan.title;
  t.runs = static_cast<int>(runs.size());
  t.fault_scale = plan.settings.fault_scale;
  std::vector<std::string> judged;
  std::vector<char> expected;
  bool stated = false, contradicted = false;
  for (const BatchRun& r : runs) {
    judged.push_back(r.judgement);
    expected.push_back(r.has_expectation);
    stated = stated || r.has_expectation;
    contradicted = contradicted || r.judgement == "false_completed";
  }
  const bool shown = stated || (plan.judge_contradicted && contradicted);
  for (const BatchRun& r : runs) {
    ++t.counts[r.category];
    // the right end is "completed" (confirmed) for a feasible world, a confirmed "cannot" for an
    // infeasible one; a scenario without an answer is only ever confirmed completed
    if (r.judgement != "completed" && r.judgement != "confirmed_cannot")
      t.failures.push_back({r.seed, r.category, r.reason, plan.generated ? r.scenario : "",
                            shown ? r.judgement : ""});
  }
  if (shown) CountJudgements(t, judged, expected);
  t.codes = CodeRowsOf(runs);
  return t;
}

std::vector<BatchTable::CodeRow> CodeRowsOf(const std::vector<BatchRun>& runs) {
  std::vector<BatchTable::CodeRow> rows;
  for (const BatchRun& r : runs) {
    auto it = std::find_if(rows.begin(), rows.end(), [&](const BatchTable::CodeRow& row) {
      return row.code == r.code && row.outcome == r.outcome;
    });
    if (it == rows.end()) {
      BatchTable::CodeRow row;
      row.code = r.code;
      row.outcome = r.outcome;
      it = rows.insert(rows.end(), std::move(row));
    }
    ++it->runs;
    it->seeds.push_back(r.seed);
  }
  // a code's rank: its place among the EndReasons, then "error", then codes of no EndReason
  auto rank = [](const std::string& code) {
    std::size_t i = 0;
    for (const planner::EndReason e : planner::kEndReasons) {
      if (code == planner::EndReasonName(e)) return i;
      ++i;
    }
    return code == "error" ? i : i + 1;
  };
  std::stable_sort(rows.begin(), rows.end(),
                   [&](const BatchTable::CodeRow& a, const BatchTable::CodeRow& b) {
                     if (a.runs != b.runs) return a.runs > b.runs;
                     const std::size_t ra = rank(a.code), rb = rank(b.code);
                     if (ra != rb) return ra < rb;
                     return std::tie(a.code, a.outcome) < std::tie(b.code, b.outcome);
                   });
  return rows;
}

std::string FormatCodes(const BatchTable& t) {
  if (t.codes.empty()) return "";
  std::size_t width = std::string("ending code").size();
  for (const auto& row : t.codes) width = std::max(width, row.code.size());
  std::string s =
      fmt::format("{:<{}} {:>6}  {:<15}  {}\n", "ending code", width, "runs", "outcome", "seeds");
  for (const auto& row : t.codes) {
    std::string seeds;
    for (std::size_t i = 0; i < row.seeds.size() && i < kShownSeeds; ++i)
      seeds += fmt::format("{}{}", i ? ", " : "", row.seeds[i]);
    if (row.seeds.size() > kShownSeeds) seeds += ", …";
    s += fmt::format("{:<{}} {:>6}  {:<15}  {}\n", row.code, width, row.runs, row.outcome, seeds);
  }
  return s;
}

namespace {

/** The closing line of a generated batch: worlds completed and "cannot"s confirmed by answer. */
struct WorldSummary {
  int feasible = 0, completed = 0, infeasible = 0, confirmed = 0;
};

WorldSummary SummaryOf(const BatchPlan& plan, const std::vector<BatchRun>& runs) {
  WorldSummary w;
  for (const BatchRun& r : runs) {
    const std::optional<bool>& f = plan.items[r.item].feasible;
    if (!f) continue;
    if (*f) {
      ++w.feasible;
      w.completed += r.judgement == "completed";
    } else {
      ++w.infeasible;
      w.confirmed += r.judgement == "confirmed_cannot";
    }
  }
  return w;
}

}  // namespace

std::string FormatBatchOutput(const BatchPlan& plan, const BatchTable& table,
                              const std::vector<BatchRun>& runs) {
  std::string s = FormatBatchTable(table);
  if (plan.generated) {
    const WorldSummary w = SummaryOf(plan, runs);
    s += fmt::format(
        "feasible worlds completed: {} of {}; infeasible worlds ending \"cannot\", confirmed: {} "
        "of {}; draws redrawn: {}\n",
        w.completed, w.feasible, w.confirmed, w.infeasible, plan.generated->redraws);
  }
  return s;
}

nlohmann::ordered_json BatchJson(const BatchPlan& plan, const BatchTable& table,
                                 const std::vector<BatchRun>& runs, int ranks) {
  auto share = [&](int n) { return static_cast<double>(n) / std::max(1, table.runs); };
  auto count = [](const std::map<std::string, int>& m, const std::string& k) {
    const auto it = m.find(k);
    return it == m.end() ? 0 : it->second;
  };
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  for (const char* k :
       {"success", "perception", "navigation", "hardware", "setup", "cannot", "error"}) {
    const int n = count(table.counts, k);
    counts[k] = {{"runs", n}, {"share", share(n)}};
  }
  // the verdicts against the world: when the table shows them
  const bool judged = !table.judgements.empty();
  nlohmann::ordered_json judgements = nlohmann::ordered_json::object();
  for (const char* k : {"completed", "confirmed_cannot", "false_cannot", "false_completed",
                        "expectation_wrong", "cannot_unchecked", "failed"}) {
    const int n = count(table.judgements, k);
    judgements[k] = {{"runs", n}, {"share", share(n)}};
  }
  nlohmann::ordered_json outcomes = nlohmann::ordered_json::array();
  for (const BatchRun& r : runs) {
    nlohmann::ordered_json o = {{"seed", r.seed}};
    if (plan.generated) {
      o["scenario"] = r.scenario;
      const std::optional<bool>& f = plan.items[r.item].feasible;
      o["expect"] =
          !f ? nlohmann::ordered_json() : nlohmann::ordered_json(*f ? "complete" : "cannot");
    }
    o["category"] = r.category;
    o["outcome"] = r.outcome;
    o["code"] = r.code;
    if (judged) o["judgement"] = r.judgement;
    o["reason"] = r.reason;
    o["t_s"] = r.t_s;
    o["faults"] = r.faults;
    outcomes.push_back(std::move(o));
  }
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  if (plan.generated) {
    j["generate"] = plan.generated->family;
    j["worlds"] = plan.generated->dir.string();
  } else {
    j["scenario"] = plan.scenario;
  }
  j["runs"] = table.runs;
  j["first_seed"] = plan.generated ? plan.generated->first_seed
                    : runs.empty() ? 0
                                   : runs.front().seed;
  j["fault_scale"] = plan.settings.fault_scale;
  j["recovery"] = plan.settings.recovery;
  j["ranks"] = ranks;
  j["counts"] = counts;
  if (judged) j["judgements"] = judgements;
  nlohmann::ordered_json codes = nlohmann::ordered_json::array();
  for (const auto& row : table.codes)
    codes.push_back({{"code", row.code},
                     {"outcome", row.outcome},
                     {"runs", row.runs},
                     {"share", share(row.runs)},
                     {"seeds", row.seeds}});
  j["codes"] = codes;
  if (plan.generated) {
    const WorldSummary w = SummaryOf(plan, runs);
    j["worlds_summary"] = {{"feasible", w.feasible},
                           {"feasible_completed", w.completed},
                           {"infeasible", w.infeasible},
                           {"infeasible_confirmed", w.confirmed},
                           {"redraws", plan.generated->redraws}};
  }
  j["table"] = FormatBatchOutput(plan, table, runs);
  j["outcomes"] = outcomes;
  return j;
}

void WriteBatchJson(const std::filesystem::path& path, const BatchPlan& plan,
                    const BatchTable& table, const std::vector<BatchRun>& runs, int ranks) {
  WriteFileAtomically(path, BatchJson(plan, table, runs, ranks).dump(2) + "\n");
}

void CheckJsonTarget(const std::optional<std::filesystem::path>& json_out) {
  if (!json_out) return;
  const std::filesystem::path dir = json_out->parent_path();
  RAMPART_THROW_IF(!dir.empty() && !std::filesystem::is_directory(dir),
                   SourceLocation{json_out->string()}, "--json: the directory {} does not exist",
                   dir.string());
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

int RunBatchPlan(const BatchPlan& plan, const std::optional<std::filesystem::path>& json_out) {
  CheckJsonTarget(json_out);  // a --json that cannot be written fails now, not after the batch
  std::vector<BatchRun> runs;
  int ranks = 1;
  if (LaunchedAsMpiJob()) {
    RAMPART_THROW_IF(!BuiltWithMpi(), SourceLocation{"rampart batch"},
                     "started by an MPI launcher with several ranks, but this build of rampart has "
                     "no MPI (RAMPART_WITH_MPI, docs/batch.md): every rank would run every seed");
    int status = 0;
    std::optional<std::vector<BatchRun>> all = RunPlanOverMpi(plan, &status, &ranks);
    if (!all) return status;  // not rank 0
    runs = std::move(*all);
  } else {
    BatchProgress progress =
        BatchProgress::OnStderr(plan.label, static_cast<int>(plan.items.size()));
    runs = RunBatchItems(plan, AllItems(plan),
                         [&](const BatchRun& r) { progress.RunDone(r.category == "success"); });
    progress.Finish();
  }
  const BatchTable table = TableOf(plan, runs);
  if (json_out) WriteBatchJson(*json_out, plan, table, runs, ranks);
  std::printf("%s", FormatBatchOutput(plan, table, runs).c_str());
  return 0;
}

BatchTable RunBatch(const std::filesystem::path& scenario, int runs, std::uint64_t first_seed,
                    int jobs, const RunSettings& settings) {
  BatchPlan plan = ScenarioBatch(scenario, runs, first_seed, jobs, settings);
  plan.judge_contradicted = true;
  return TableOf(plan, RunBatchItems(plan, AllItems(plan)));
}

}  // namespace rampart::cli
