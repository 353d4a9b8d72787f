// The slugs conformance suite, timed: per specification rampart's realizability time (verdict only,
// as slugs was timed) beside slugs' recorded seconds, then totals. Each specification runs in a
// child process that is killed after RAMPART_SYNTH_BENCH_TIMEOUT seconds (default 60, slugs'
// limit); BuDDy cannot be interrupted otherwise. RAMPART_SYNTH_BENCH_FILTER (a substring) selects
// specifications. The peak resident memory of each child is reported beside its time (it includes
// the benchmark process's own pages inherited by fork).
//
//   build/bin/bench_synth                     # the whole suite
//   RAMPART_SYNTH_BENCH_FILTER=moving build/bin/bench_synth
#include <benchmark/benchmark.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rampart/synth/parse.hpp"
#include "rampart/synth/synthesis.hpp"

namespace {

struct Row {
  std::string spec, verdict, slugs_seconds;
};

struct Outcome {
  std::string verdict = "timeout";  // realizable | unrealizable | timeout | error
  double seconds = 0;               // CPU seconds (user + system) of the child process
  double wall_seconds = 0;          // wall-clock seconds
  double peak_mb = 0;               // peak resident memory of the child process (ru_maxrss)
};

std::vector<Row> ReadSuite() {
  std::ifstream in(std::string(RAMPART_SOURCE_DIR) + "/tests/data/slugs/expected.tsv");
  std::vector<Row> rows;
  std::string line;
  std::getline(in, line);
  const char* filter = std::getenv("RAMPART_SYNTH_BENCH_FILTER");
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string f[5];
    for (auto& x : f) std::getline(ls, x, '\t');
    if (filter && f[0].find(filter) == std::string::npos) continue;
    rows.push_back({f[0], f[2], f[4]});
  }
  return rows;
}

double TimeoutSeconds() {
  const char* t = std::getenv("RAMPART_SYNTH_BENCH_TIMEOUT");
  return t ? std::atof(t) : 60.0;
}

// Runs the synthesis in a child process; the wall time includes parsing and encoding (as slugs'
// did).
Outcome RunIsolated(const std::string& path, double timeout_s) {
  int fds[2];
  if (pipe(fds) != 0) return {"error", 0};
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    // the limit is on CPU time, so that other work on the machine does not turn a solve into a
    // timeout
    const rlim_t cpu = static_cast<rlim_t>(timeout_s + 0.999);
    const rlimit limit{cpu, cpu + 1};
    setrlimit(RLIMIT_CPU, &limit);
    char buf[64];
    int n = 0;
    try {
      rampart::synth::SynthesisOptions o;
      o.extract_strategy = false;
      const auto r = rampart::synth::Synthesize(rampart::synth::LoadSpecification(path), o);
      n = std::snprintf(buf, sizeof buf, "%s", r.realizable ? "realizable" : "unrealizable");
    } catch (const std::exception&) {
      n = std::snprintf(buf, sizeof buf, "error");
    }
    if (write(fds[1], buf, static_cast<std::size_t>(n)) < 0) _exit(1);
    _exit(0);
  }
  close(fds[1]);
  Outcome out;
  pollfd p{fds[0], POLLIN, 0};
  const int ready = poll(&p, 1, static_cast<int>(4 * timeout_s * 1000));
  if (ready > 0) {
    char buf[64] = {};
    const ssize_t n = read(fds[0], buf, sizeof buf - 1);
    if (n > 0)
      out.verdict.assign(buf, static_cast<std::size_t>(n));
    else
      out.verdict = "error";
  } else {
    kill(pid, SIGKILL);
  }
  rusage usage{};
  int status = 0;
  wait4(pid, &status, 0, &usage);
  close(fds[0]);
  if (WIFSIGNALED(status)) out.verdict = "timeout";  // SIGXCPU at the CPU limit, or SIGKILL
  out.peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.seconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  if (out.verdict == "timeout" || out.verdict.empty()) {
    out.verdict = "timeout";
    out.seconds = timeout_s;
  }
  return out;
}

std::vector<std::pair<Row, Outcome>>& Results() {
  static std::vector<std::pair<Row, Outcome>> r;
  return r;
}

void BM_SlugsSuite(benchmark::State& state, Row row) {
  Outcome out;
  for (auto _ : state) {
    out = RunIsolated(std::string(RAMPART_SOURCE_DIR) + "/tests/data/slugs/specs/" + row.spec,
                      TimeoutSeconds());
    state.SetIterationTime(out.seconds);
  }
  state.counters["slugs_s"] =
      row.slugs_seconds.rfind(">", 0) == 0 ? -1.0 : std::atof(row.slugs_seconds.c_str());
  state.counters["wall_s"] = out.wall_seconds;
  state.counters["peak_MB"] = out.peak_mb;
  state.counters["solved"] = out.verdict == "realizable" || out.verdict == "unrealizable";
  // a timeout is not a disagreement: it is reported as such
  const bool agrees =
      row.verdict == "unknown" || out.verdict == "timeout" || out.verdict == row.verdict;
  state.counters["agrees"] = agrees;
  state.SetLabel(out.verdict + (agrees ? "" : " MISMATCH (expected " + row.verdict + ")"));
  Results().push_back({row, out});
}

void PrintSummary() {
  double slugs_total = 0, ours_on_slugs = 0;
  int slugs_solved = 0, ours_solved_there = 0, beyond = 0, mismatches = 0, slower = 0;
  double worst_excess = -1e9, peak_mb = 0;
  std::string worst;
  std::printf("\n%-70s %10s %10s %9s  %s\n", "specification", "slugs s", "rampart s", "peak MB",
              "verdict (rampart: CPU s, peak resident memory)");
  for (const auto& [row, out] : Results()) {
    std::printf("%-70s %10s %10.2f %9.0f  %s%s\n", row.spec.c_str(), row.slugs_seconds.c_str(),
                out.seconds, out.peak_mb, out.verdict.c_str(),
                row.verdict != "unknown" && out.verdict != "timeout" && out.verdict != row.verdict
                    ? " MISMATCH"
                    : "");
    const bool solved = out.verdict == "realizable" || out.verdict == "unrealizable";
    peak_mb = std::max(peak_mb, out.peak_mb);
    if (row.verdict != "unknown" && solved && out.verdict != row.verdict) ++mismatches;
    if (row.slugs_seconds.rfind(">", 0) != 0) {
      ++slugs_solved;
      slugs_total += std::atof(row.slugs_seconds.c_str());
      ours_on_slugs += out.seconds;
      ours_solved_there += solved;
      const double excess = out.seconds - std::atof(row.slugs_seconds.c_str());
      if (excess > 0.05) ++slower;
      if (excess > worst_excess) {
        worst_excess = excess;
        worst = row.spec;
      }
    } else if (solved) {
      ++beyond;
    }
  }
  std::printf(
      "\nspecs slugs solved: %d, slugs total %.2f s, rampart total %.2f s (solved %d of them; a "
      "timeout "
      "counts as %.0f s)\n",
      slugs_solved, slugs_total, ours_on_slugs, ours_solved_there, TimeoutSeconds());
  if (slugs_solved > 0) {
    std::printf(
        "ratio rampart / slugs: %.3f; more than 0.05 s slower than slugs on %d of %d (worst "
        "%+.2f s: %s)\n",
        ours_on_slugs / slugs_total, slower, slugs_solved, worst_excess, worst.c_str());
  }
  std::printf("largest peak resident memory: %.0f MB\n", peak_mb);
  std::printf("specs slugs did not finish in 60 s that rampart solved: %d\n", beyond);
  std::printf("verdict mismatches: %d\n", mismatches);
}

}  // namespace

int main(int argc, char** argv) {
  for (const Row& row : ReadSuite()) {
    benchmark::RegisterBenchmark(("SlugsSuite/" + row.spec).c_str(), BM_SlugsSuite, row)
        ->UseManualTime()
        ->Iterations(1)
        ->Repetitions(1)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  PrintSummary();
  return 0;
}
