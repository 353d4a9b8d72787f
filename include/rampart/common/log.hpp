/** @file
 * Logging (spdlog) to stderr, and a progress line for long work.
 *
 * stdout is for results (a verdict, a table, JSON); everything else — warnings, progress,
 * diagnostics — goes to stderr so that scripts can pipe stdout.
 */
#pragma once

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdint>
#include <string>

namespace rampart {

enum class Verbosity { kQuiet, kNormal, kVerbose };

/** Sets up the process-wide logger on stderr. kQuiet shows errors only, kVerbose shows debug. */
void SetupLogging(Verbosity verbosity);

/**
 * A progress line on stderr, "label: 42% (420/1000)", redrawn in place on a terminal and printed at
 * most every few seconds otherwise. Silent when logging is quiet. Finish() (or the destructor) ends
 * the line.
 */
class Progress {
 public:
  Progress(std::string label, std::uint64_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /** Sets the amount done so far; cheap enough to call in an inner loop. */
  void Update(std::uint64_t done) {
    done_ = done;
    if (++calls_ % 64 == 0) MaybeDraw(false);
  }
  void Finish();

 private:
  void MaybeDraw(bool force);

  std::string label_;
  std::uint64_t total_;
  std::uint64_t done_ = 0;
  std::uint64_t calls_ = 0;
  bool enabled_;
  bool tty_;
  bool finished_ = false;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace rampart
