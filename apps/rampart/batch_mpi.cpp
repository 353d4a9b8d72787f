// `rampart batch` over the ranks of an MPI job (Open MPI; docs/batch.md). Built when rampart is
// built with MPI (RAMPART_WITH_MPI and MPI found); batch_no_mpi.cpp stands in otherwise.
//
// Only the main thread calls MPI (MPI_THREAD_FUNNELED): the runs go on on worker threads, their
// results queue up, and the main thread sends them (other ranks) or receives them (rank 0).
#include <fmt/format.h>
// MPI's C interface only (the deprecated C++ bindings would need libmpi_cxx)
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "batch.hpp"
#include "rampart/common/error.hpp"

namespace rampart::cli {

namespace {

constexpr int kTagRun = 1;   // one run's outcome, JSON text
constexpr int kTagDone = 2;  // a rank sent all its runs

volatile std::sig_atomic_t g_terminated = 0;
extern "C" void OnTerminate(int) { g_terminated = 1; }

std::string Encode(const BatchRun& r) {
  return nlohmann::json{{"item", r.item},
                        {"seed", r.seed},
                        {"scenario", r.scenario},
                        {"category", r.category},
                        {"outcome", r.outcome},
                        {"code", r.code},
                        {"reason", r.reason},
                        {"t_s", r.t_s},
                        {"faults", r.faults},
                        {"judgement", r.judgement},
                        {"has_expectation", r.has_expectation}}
      .dump();
}

BatchRun Decode(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text);
  BatchRun r;
  r.item = j.at("item").get<std::size_t>();
  r.seed = j.at("seed").get<std::uint64_t>();
  r.scenario = j.at("scenario").get<std::string>();
  r.category = j.at("category").get<std::string>();
  r.outcome = j.at("outcome").get<std::string>();
  r.code = j.at("code").get<std::string>();
  r.reason = j.at("reason").get<std::string>();
  r.t_s = j.at("t_s").get<double>();
  r.faults = j.at("faults").get<std::vector<std::string>>();
  r.judgement = j.at("judgement").get<std::string>();
  r.has_expectation = j.at("has_expectation").get<bool>();
  return r;
}

/** The outcomes one rank's worker threads produced and the main thread has not handled yet. */
struct Outbox {
  std::mutex mu;
  std::deque<BatchRun> runs;
  bool finished = false;
};

/** Initialises MPI for the batch and finalises it when the batch ends. */
class MpiSession {
 public:
  MpiSession() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace

bool BuiltWithMpi() { return true; }

std::optional<std::vector<BatchRun>> RunPlanOverMpi(const BatchPlan& plan, int* exit_status,
                                                    int* ranks) {
  MpiSession mpi;
  *ranks = mpi.size();
  *exit_status = 0;
  // rank 0: the launcher ends the job with SIGTERM when another rank dies; rank 0 answers it with
  // the seeds it never received (below)
  if (mpi.rank() == 0) std::signal(SIGTERM, OnTerminate);
  // rank r: items i ≡ r (mod size), so that every rank gets a share of each part of the run list
  const std::size_t total = plan.items.size();
  std::vector<std::size_t> mine;
  for (std::size_t i = static_cast<std::size_t>(mpi.rank()); i < total;
       i += static_cast<std::size_t>(mpi.size()))
    mine.push_back(i);

  Outbox outbox;
  std::thread worker([&] {
    RunBatchItems(plan, mine, [&](const BatchRun& r) {
      std::lock_guard<std::mutex> lock(outbox.mu);
      outbox.runs.push_back(r);
    });
    std::lock_guard<std::mutex> lock(outbox.mu);
    outbox.finished = true;
  });
  auto take = [&](std::deque<BatchRun>* out) {
    std::lock_guard<std::mutex> lock(outbox.mu);
    out->swap(outbox.runs);
    return outbox.finished;
  };

  if (mpi.rank() != 0) {
    for (bool finished = false; !finished;) {
      std::deque<BatchRun> ready;
      finished = take(&ready);
      for (const BatchRun& r : ready) {
        const std::string text = Encode(r);
        MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kTagRun, MPI_COMM_WORLD);
      }
      if (!finished) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    worker.join();
    MPI_Send(nullptr, 0, MPI_CHAR, 0, kTagDone, MPI_COMM_WORLD);
    return std::nullopt;
  }

  // rank 0: its own runs and the others' as they arrive
  BatchProgress progress = BatchProgress::OnStderr(
      fmt::format("{} on {} ranks", plan.label, mpi.size()), static_cast<int>(total));
  std::map<std::size_t, BatchRun> received;
  std::set<int> ranks_done;
  bool own_finished = false;
  auto add = [&](BatchRun r) {
    progress.RunDone(r.category == "success");
    received.emplace(r.item, std::move(r));
  };
  while (!own_finished || static_cast<int>(ranks_done.size()) < mpi.size() - 1) {
    if (g_terminated) {
      std::string missing;
      int n = 0;
      for (std::size_t i = 0; i < total; ++i) {
        if (received.count(i)) continue;
        ++n;
        if (n <= 50)
          missing += fmt::format("{}{}", missing.empty() ? "" : ", ", plan.items[i].seed);
      }
      std::fprintf(stderr,
                   "\nrampart: error: the MPI job was ended before every rank sent its runs: %d "
                   "of %d seeds missing (%s%s); no table\n",
                   n, static_cast<int>(total), missing.c_str(), n > 50 ? ", …" : "");
      std::fflush(stderr);
      std::_Exit(1);  // the job is going down: no MPI_Finalize, the worker threads stop with it
    }
    bool idle = true;
    std::deque<BatchRun> ready;
    own_finished = take(&ready);
    for (BatchRun& r : ready) add(std::move(r));
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      idle = false;
      int count = 0;
      MPI_Get_count(&status, MPI_CHAR, &count);
      std::string text(static_cast<std::size_t>(count), '\0');
      MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      if (status.MPI_TAG == kTagDone) {
        ranks_done.insert(status.MPI_SOURCE);
      } else {
        add(Decode(text));
      }
    }
    if (idle && ready.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  worker.join();
  progress.Finish();
  std::signal(SIGTERM, SIG_DFL);

  std::vector<BatchRun> runs;
  for (std::size_t i = 0; i < total; ++i) {
    const auto it = received.find(i);
    RAMPART_DEMAND(it != received.end(), "every rank reported done, yet seed {} is missing",
                   plan.items[i].seed);
    runs.push_back(std::move(it->second));
  }
  return runs;
}

}  // namespace rampart::cli
