#include "rampart/common/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <unistd.h>

#include <cstdio>

namespace rampart {

void SetupLogging(Verbosity verbosity) {
  auto logger = spdlog::get("rampart");
  if (!logger) logger = spdlog::stderr_color_mt("rampart");
  logger->set_pattern("%^[%l]%$ %v");
  switch (verbosity) {
    case Verbosity::kQuiet:
      logger->set_level(spdlog::level::err);
      break;
    case Verbosity::kNormal:
      logger->set_level(spdlog::level::info);
      break;
    case Verbosity::kVerbose:
      logger->set_level(spdlog::level::debug);
      break;
  }
  spdlog::set_default_logger(logger);
}

Progress::Progress(std::string label, std::uint64_t total)
    : label_(std::move(label)),
      total_(total),
      enabled_(spdlog::default_logger_raw()->should_log(spdlog::level::info)),
      tty_(isatty(fileno(stderr)) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() { Finish(); }

void Progress::MaybeDraw(bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const auto since = now - last_;
  // redraw a terminal line 10 times a second; log a plain line every 5 s; say nothing for short
  // work
  if (!force && since < (tty_ ? std::chrono::milliseconds(100) : std::chrono::seconds(5))) return;
  if (!force && !drawn_ && now - start_ < std::chrono::seconds(1)) return;
  last_ = now;
  drawn_ = true;
  const double pct =
      total_ ? 100.0 * static_cast<double>(done_) / static_cast<double>(total_) : 100.0;
  const double secs = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stderr, "%s%s: %5.1f%% (%llu/%llu) %.1fs%s", tty_ ? "\r" : "", label_.c_str(), pct,
               static_cast<unsigned long long>(done_), static_cast<unsigned long long>(total_),
               secs, tty_ ? "" : "\n");
  std::fflush(stderr);
}

void Progress::Finish() {
  if (finished_) return;
  finished_ = true;
  if (drawn_) {
    done_ = total_;
    MaybeDraw(true);
    if (tty_) std::fputc('\n', stderr);
  }
}

}  // namespace rampart
